// Sliver removal: Delaunay refinement leaves slivers (four nearly cospherical, nearly coplanar points
// with good edges but dihedral angles near 0 and 180 degrees; paper section 7.4 does not treat them).
// After the generator, smart Laplacian smoothing (each movable vertex to its neighbours' centroid when
// that raises the smallest sigma of its star), then the worst tetrahedra are improved by
//   1. flips: 2-3 (a face replaced by an edge) and 3-2 (an edge with three tetrahedra replaced by a
//      face), taken when they raise the smallest dihedral angle of the tetrahedra involved;
//   2. vertex relocation: each vertex of a bad tetrahedron tries the centroid of its neighbours, moves
//      away from the face opposite it in its worst tetrahedra, and a shrinking pattern search; a move
//      is kept when the smallest dihedral angle of its star rises and no tetrahedron of the star turns
//      (exact orient3d). Surface vertices move only where the surface stays exactly the same: in an
//      axis-aligned plane (one coordinate kept) or along an axis-aligned edge; others stay fixed.
// Constrained (surface) faces are never flipped, so the surface triangles stay faces of the mesh.
// The mesh is no longer Delaunay afterwards (it stays a valid tetrahedralisation).
#pragma once

#include <cstdint>

#include "size/size_field.hpp"
#include "tet/boundary_tetrahedralisation.hpp"

namespace rebay {

struct SliverOptions {
  double target_deg = 20.0;  // work on tetrahedra whose smallest dihedral angle is below this
  int rounds = 6;            // flip + relocation rounds
  bool flips = true;
  bool relocate = true;
  bool move_surface = true;  // let vertices slide in axis-aligned surface planes and edges
  // Smart Laplacian passes over all movable vertices before the sliver rounds: a vertex moves to the
  // centroid of its neighbours when the smallest sigma of its star rises (section 7.1's smoothing,
  // kept from making anything worse). 0 = off. One pass: sigma >= 0.95 from 13% to 15.5% on the cube.
  int smoothing_passes = 1;
};

struct SliverStats {
  double min_dihedral_before = 0, min_dihedral_after = 0;  // degrees, interior tetrahedra
  std::int64_t flips23 = 0, flips32 = 0, moves = 0, smoothing_moves = 0;
  double seconds = 0;
};

SliverStats remove_slivers(VolumeMesh& vm, const SliverOptions& options = {});

// The smallest dihedral angle over the interior tetrahedra (degrees).
double min_dihedral_deg(const Tetrahedralisation& tet);

}  // namespace rebay
