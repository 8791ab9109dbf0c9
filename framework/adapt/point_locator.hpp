// Point location in a Mesh2 and barycentric (P1) interpolation of nodal values: what the solution
// transfer and the estimated size fields evaluate.
//
// Triangles are binned by their bounding boxes on a uniform grid (about one triangle per cell on
// average). A query tests the triangles of its cell with exact orientation predicates; a point in no
// triangle (outside the old mesh, e.g. a new boundary point on a curved wall, or inside a hole) takes
// the nearest triangle, found by searching rings of cells, and the barycentric coordinates of its
// nearest point on it. const and thread-safe.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "core/types.hpp"
#include "mesh/mesh2.hpp"

namespace rebay {

struct PointLocation {
  Index triangle = kNone;
  std::array<double, 3> weights{};  // barycentric weights of the triangle's vertices, >= 0, sum 1
  bool inside = false;              // x lies in the triangle (closed), exactly
  double distance = 0.0;            // from x to the triangle (0 inside)
};

class PointLocator {
 public:
  explicit PointLocator(const Mesh2& mesh);  // keeps a reference: the mesh must outlive the locator

  PointLocation locate(const Vec2& x) const;

  // sum_k w_k values[v_k] for a nodal array with `components` values per vertex.
  void interpolate(const PointLocation& at, std::span<const double> values, int components,
                   std::span<double> out) const;
  double interpolate(const PointLocation& at, std::span<const double> values) const;

  const Mesh2& mesh() const { return mesh_; }

 private:
  void test_cell(std::size_t cell, const Vec2& x, PointLocation& best) const;
  std::size_t cell_of(int i, int j) const { return static_cast<std::size_t>(j) * nx_ + static_cast<std::size_t>(i); }

  const Mesh2& mesh_;
  Vec2 lo_ = Vec2::Zero();
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<Index> offsets_;    // per cell, into cell2tri_
  std::vector<Index> cell2tri_;
};

}  // namespace rebay
