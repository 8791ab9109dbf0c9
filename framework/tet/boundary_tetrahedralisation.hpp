// The initial tetrahedralisation of the surface points (paper section 4, in 3D as section 7.4 says):
//   1. Bowyer-Watson Delaunay tetrahedralisation of all surface points;
//   2. recovery of the surface triangles missing from it: flat parts are re-cut into their own 2D
//      Delaunay triangulation by flips, then points are inserted on what is still missing (the
//      paper's midpoint rule, applied to the edges of a missing triangle), until every surface
//      triangle is a face (the .cpp says why this terminates and what guards it);
//   3. the surface triangles become constrained faces (protected from later cavities);
//   4. classification of every tetrahedron as interior or exterior (flood fill from the ghosts that
//      toggles at constrained faces), stored as kTetExteriorFlag.
#pragma once

#include <cstdint>
#include <vector>

#include "tet/surface_mesh.hpp"
#include "tet/tetrahedralisation.hpp"

namespace rebay {

// The mesh the 3D generators work on.
struct VolumeMesh {
  Tetrahedralisation tet;                     // flags on, vert2tet maintained
  SurfaceMesh surface;                        // the surface as recovered (split where points were added)
  std::vector<std::uint8_t> vert_on_surface;  // 1 for surface vertices (recovery points included)
  Index recovery_points = 0;                  // points inserted to recover surface triangles
};

// `surface` must be closed and oriented (surface_mesh.hpp); points of the tetrahedralisation are its
// points, in order, then the recovery points.
VolumeMesh tetrahedralise_surface(SurfaceMesh surface);

// Steps 3 and 4 (every surface triangle must be a face of vm.tet).
void mark_surface_and_classify(VolumeMesh& vm);

// Every surface triangle is a face of the tetrahedralisation with an interior tetrahedron on its
// inner side and an exterior one on its outer side. Returns an empty string if so, else the first
// triangle that is not (for tests and the final check).
std::string check_surface_conformity(const VolumeMesh& vm);

}  // namespace rebay
