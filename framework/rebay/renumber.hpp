// Renumbering of a generated mesh for memory locality (not in the paper). The generators append
// vertices in front order and reuse triangle slots from the free list, so after insertion the
// arrays are only loosely ordered in space; smoothing (section 7.1), the Delaunay restoration and
// the conversion to Mesh2 sweep over all of them. Renumbering the interior vertices along a
// Hilbert curve and the triangle slots by their vertices makes those sweeps read the mesh arrays
// nearly in order (docs/benchmarks.md, "Mesher").
#pragma once

#include "core/types.hpp"
#include "rebay/boundary_triangulation.hpp"

namespace rebay {

// Vertices [first_vertex, n) get new ids in [first_vertex, n) in Hilbert order of their points
// (vertices below first_vertex, e.g. the boundary, keep their ids); live triangle slots are
// compacted (no free slots remain) and ordered by their largest vertex id, stable in the old slot
// order. tri2tri, tri2flags, vert2tri, vert_on_boundary and the boundary edges follow.
// Deterministic: the result depends only on the mesh.
void renumber_for_locality(PlanarMesh& mesh, Index first_vertex);

}  // namespace rebay
