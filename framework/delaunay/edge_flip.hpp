// Edge flips (Lawson): used after smoothing to restore the (constrained) Delaunay property.
#pragma once

#include <vector>

#include "mesh/triangulation.hpp"

namespace rebay {

// Flips edge k of real triangle t with its real neighbour if the quadrilateral is strictly convex;
// returns false (and changes nothing) otherwise. Keeps constraint flags with their edges and
// vert2tri (if built) valid.
bool flip_edge(Triangulation& tri, Index t, int k);

// Flips every non-constrained edge between two interior real triangles that is not locally
// Delaunay (exact incircle), starting from the edges of `seeds` (all triangles if empty), until none
// is left. Returns the number of flips.
std::int64_t restore_delaunay(Triangulation& tri, const std::vector<Index>& seeds = {});

}  // namespace rebay
