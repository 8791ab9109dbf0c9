// The background-mesh size field (paper section 5): nodal sizes on a Delaunay triangulation of the
// back-points, interpolated piecewise-linearly ("standard triangular linear finite elements").
//
// Point location is a visibility walk from a remembered hint (the triangle of the previous query),
// so queries in the mesher's spatially coherent order take a few steps each. The hint is a relaxed
// std::atomic: threads share it without locks; a stale hint only lengthens a walk.
// Outside the background mesh (its convex hull), h is the value at the nearest point of the hull
// boundary, interpolated along that hull edge; in the corner regions this is the nearest boundary
// back-point's own value. The field is therefore continuous everywhere.
#pragma once

#include <atomic>
#include <filesystem>
#include <vector>

#include "mesh/triangulation.hpp"
#include "size/size_field.hpp"

namespace rebay {

class BackgroundMeshSizeField final : public SizeField {
 public:
  // points[i] carries size h[i] (an edge length). Points that coincide keep the smaller h. Throws
  // rebay::Error for mismatched lengths, a non-positive or non-finite h, or fewer than three
  // non-collinear distinct points.
  BackgroundMeshSizeField(std::vector<Vec2> points, std::vector<double> h);

  double size(const Vec2& x) const override;
  void size_batch(std::span<const Vec2> xs, std::span<double> out) const override;
  std::string name() const override { return "background_mesh"; }
  // The largest gradient of the linear pieces (exact for the interpolant, inside and outside).
  double lipschitz_bound() const override { return max_gradient_; }

  const Triangulation& triangulation() const { return tri_; }
  const std::vector<double>& nodal_sizes() const { return h_; }

 private:
  double evaluate(const Vec2& x, Index& hint) const;
  double outside(const Vec2& x, Index ghost) const;

  Triangulation tri_;
  std::vector<double> h_;     // per vertex
  std::vector<double> coef_;  // 3 per triangle slot: h = c0 + cx (x - ox) + cy (y - oy)
  Vec2 origin_;
  double max_gradient_ = 0.0;
  mutable std::atomic<Index> hint_{0};
};

// Back-points with sizes.
struct BackPoints {
  std::vector<Vec2> points;
  std::vector<double> h;
};

// A text file of back-points: one "x y h" per line (blanks, tabs or commas between the numbers),
// '#' starts a comment, blank lines are skipped. Errors name the file and the line.
BackPoints read_back_points_text(const std::filesystem::path& path);

// A flat list x0, y0, h0, x1, y1, h1, ... (the case file's `points`). Errors name the entry.
BackPoints back_points_from_list(std::span<const double> xyh);

}  // namespace rebay
