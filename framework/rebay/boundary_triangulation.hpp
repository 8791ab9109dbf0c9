// Paper section 4: the initial triangulation of the boundary points.
//   1. Bowyer-Watson triangulation of all boundary points;
//   2. recovery of missing boundary edges by inserting points on them (the midpoint, or for an edge
//      at a sharp corner the point at a power-of-two distance from the corner - Ruppert's
//      "concentric shells" - so that recovery terminates at small input angles);
//   3. the boundary edges become constrained edges;
//   4. classification of every triangle as internal or external (flood fill that toggles at
//      boundary edges), stored as kExteriorFlag.
#pragma once

#include <vector>

#include "mesh/boundary_mesh.hpp"
#include "mesh/triangulation.hpp"

namespace rebay {

// The mesh the generators work on: the triangulation (flags on, vert2tri maintained), the boundary
// (edges updated by recovery splits) and which vertices lie on the boundary.
struct PlanarMesh {
  Triangulation tri;
  BoundaryMesh boundary;
  std::vector<std::uint8_t> vert_on_boundary;  // 1 for boundary vertices
  Index recovery_points = 0;                   // points inserted to recover boundary edges
};

PlanarMesh triangulate_boundary(BoundaryMesh boundary);

// Marks the boundary edges as constrained and classifies triangles (steps 3 and 4); exposed for
// the adaptive loop, which rebuilds flags after changing the boundary.
void mark_boundary_and_classify(PlanarMesh& mesh);

}  // namespace rebay
