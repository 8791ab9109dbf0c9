// Laplacian smoothing (paper section 7.1: "slightly repositioning all mesh points using a standard
// mesh smoothing"): each interior vertex moves to the mean of its neighbours, unless a triangle of
// its star would turn (exact orient2d), or would get a smaller smallest angle (below 30 degrees)
// and a smaller sigma than before; then it stays. Boundary vertices do not move, so they stay on
// their curves.
#pragma once

#include <cstdint>
#include <vector>

#include "rebay/boundary_triangulation.hpp"

namespace rebay {

struct SmoothingResult {
  std::int64_t moves = 0;
  std::int64_t flips = 0;
};

// `passes` sweeps; with `flip`, the Delaunay property is restored by edge flips afterwards. With
// `movable`, only vertices v with (*movable)[v] != 0 move (the adaptive loop smooths what it changed).
SmoothingResult laplacian_smooth(PlanarMesh& mesh, int passes, bool flip,
                                 const std::vector<std::uint8_t>* movable = nullptr);

}  // namespace rebay
