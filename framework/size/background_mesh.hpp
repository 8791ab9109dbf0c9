// The background-mesh size field (paper section 5): nodal sizes on a Delaunay triangulation of the
// back-points, interpolated piecewise-linearly ("standard triangular linear finite elements").
//
// Point location is a visibility walk. It starts from the remembered hint (the triangle of the
// previous query) when the query lies in the same cell of a uniform grid over the back-mesh as the
// previous one, else from that cell's seed triangle (located once at construction; about two
// triangles per cell), so a query takes a step or two whether the caller's order is coherent or not
// (the mesher's front jumps about the domain). The hint is a relaxed std::atomic holding cell and
// triangle: threads share it without locks; a stale hint only lengthens a walk.
// Outside the background mesh (its convex hull), h is the value at the nearest point of the hull
// boundary, interpolated along that hull edge; in the corner regions this is the nearest boundary
// back-point's own value. The field is therefore continuous everywhere.
#pragma once

#include <atomic>
#include <cstdint>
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
  // Packs (grid cell, triangle) into the hint's 64 bits.
  static std::uint64_t pack(Index cell, Index t) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cell)) << 32) |
           static_cast<std::uint32_t>(t);
  }
  Index cell_of(const Vec2& x) const;
  // The walk from triangle `start`; returns h and sets `found` to the (real) triangle it ended in.
  double walk(const Vec2& x, Index start, Index& found) const;
  double evaluate(const Vec2& x, std::uint64_t& hint) const;
  double outside(const Vec2& x, Index ghost) const;

  // What a walk step reads of a triangle, in one cache line: its corners, its neighbours and which
  // of them are ghosts (bit k: neighbour k). The linear piece, read once at the end, is apart.
  struct alignas(64) WalkTriangle {
    double px[3], py[3];
    Index neighbour[3];
    std::uint32_t ghost_mask;
  };

  Triangulation tri_;
  std::vector<double> h_;             // per vertex
  std::vector<WalkTriangle> walk_;    // per triangle slot (ghost and dead slots unused)
  std::vector<double> coef_;          // 3 per triangle slot: h = c0 + cx (x - ox) + cy (y - oy)
  Vec2 origin_;
  double max_gradient_ = 0.0;
  // The seed grid: nx_ x ny_ cells of size cell_ from grid_lo_; cell2seed_ a triangle near each.
  Vec2 grid_lo_;
  double inv_cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<Index> cell2seed_;
  mutable std::atomic<std::uint64_t> hint_{0};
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
