// Delaunay triangulation of a point set (paper section 3): Bowyer-Watson insertion in a spatially
// coherent (BRIO + Hilbert) order.
//
// Vertex i of the result is input point i. A point equal to an earlier one is reported in
// `duplicates` as (its id, the id of the point it duplicates) and left isolated (in no triangle).
// If all points are collinear (or fewer than three are distinct) there is no triangle; the result
// then has `dimension` < 2 and no triangles at all.
#pragma once

#include <utility>
#include <vector>

#include "mesh/triangulation.hpp"

namespace rebay {

struct DelaunayResult {
  Triangulation tri;
  std::vector<std::pair<Index, Index>> duplicates;  // (duplicate id, id of the point it repeats)
  int dimension = 2;                               // 2, or 1 / 0 for degenerate input
};

DelaunayResult delaunay_triangulate(std::vector<Vec2> points);

}  // namespace rebay
