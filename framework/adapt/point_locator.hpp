// Point location in a Mesh2 and barycentric (P1) interpolation of nodal values: what the solution
// transfer and the estimated size fields evaluate.
//
// A query walks the triangle adjacency towards x (a visibility walk, exact orientation predicates)
// from a start triangle: the triangle of the previous query (a relaxed atomic hint shared by the
// threads, so spatially coherent queries - the mesher's - take a few steps), else the triangle whose
// centroid is nearest to x (a k-d tree of centroids, so strongly graded meshes cost no more than
// uniform ones). A walk that leaves the mesh through a boundary edge means x is outside it (e.g. a
// new boundary point on a curved wall, or a point in a hole): x then takes the nearest boundary edge's
// triangle and the barycentric coordinates of its nearest point. const and thread-safe.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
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
  PointLocator(const PointLocator&) = delete;
  PointLocator& operator=(const PointLocator&) = delete;

  PointLocation locate(const Vec2& x) const;

  // sum_k w_k values[v_k] for a nodal array with `components` values per vertex.
  void interpolate(const PointLocation& at, std::span<const double> values, int components,
                   std::span<double> out) const;
  double interpolate(const PointLocation& at, std::span<const double> values) const;

  const Mesh2& mesh() const { return mesh_; }

 private:
  // Walks from t towards x for at most max_steps; returns the containing triangle, or kNone with
  // `exit` = the triangle left through a boundary edge (or kNone if the step limit was reached).
  Index walk(Index t, const Vec2& x, int max_steps, Index& exit) const;
  Index nearest_centroid(const Vec2& x) const;
  PointLocation outside(const Vec2& x) const;
  PointLocation inside_location(Index t, const Vec2& x) const;

  const Mesh2& mesh_;
  std::vector<Index> tri2tri_;                 // neighbour across edge k (opposite vertex k), kNone at the boundary
  std::vector<Index> kd_order_;                // triangles in k-d tree order (implicit, median splits)
  std::vector<Vec2> kd_point_;                 // their centroids
  std::vector<std::uint8_t> kd_split_;         // per tree node: the split axis
  std::vector<std::pair<Index, int>> bedges_;  // boundary (triangle, edge slot)
  mutable std::atomic<Index> hint_{kNone};
};

}  // namespace rebay
