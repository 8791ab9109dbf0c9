// Delaunay tetrahedralisation of a point set (paper section 3 in 3D): Bowyer-Watson insertion in BRIO
// order with Hilbert-sorted rounds (delaunay/spatial_sort.hpp).
//
// Vertex i of the result is input point i. A point equal to an earlier one is reported in
// `duplicates` as (its id, the id of the point it repeats) and left isolated (in no tetrahedron). If
// all points are coplanar (or fewer than four are affinely independent) there is no tetrahedron; the
// result then has `dimension` < 3 and no tetrahedra at all.
#pragma once

#include <utility>
#include <vector>

#include "tet/tetrahedralisation.hpp"

namespace rebay {

struct TetDelaunayResult {
  Tetrahedralisation tet;
  std::vector<std::pair<Index, Index>> duplicates;  // (duplicate id, id of the point it repeats)
  int dimension = 3;                               // 3, or 2 / 1 / 0 for degenerate input
};

TetDelaunayResult delaunay_tetrahedralise(std::vector<Vec3> points);

// The first tetrahedron (a, b, c, d must not be coplanar) and its four ghosts, in an empty `tet`.
void make_initial_tet(Tetrahedralisation& tet, Index a, Index b, Index c, Index d);

}  // namespace rebay
