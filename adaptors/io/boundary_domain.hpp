// A boundary mesh read from a file (closed curves with a marker per edge, e.g. gmsh -1 output) as
// the Domain the mesher takes (paper section 4: the boundary is the start).
//
// Each loop becomes a BoundaryLoop of polyline pieces: a piece ends where the marker changes and at
// corners (a turn sharper than corner_angle_deg), so sharp corners stay mesh vertices while smooth
// runs are re-sampled by the size field along the file's polyline. With keep_all_vertices every edge
// is a straight piece and every file vertex is kept (the boundary exactly as the file gives it; the
// size field can then only refine it). loops[0] is the loop with the largest bounding box (the outer
// boundary of a valid domain); the mesher orients the loops.
#pragma once

#include "io/gmsh_reader.hpp"
#include "mesh/domain.hpp"

namespace rebay {

struct BoundaryToDomainOptions {
  double corner_angle_deg = 30.0;
  bool keep_all_vertices = false;
};

Domain boundary_to_domain(const BoundaryCurves2& curves, const BoundaryToDomainOptions& options = {});

}  // namespace rebay
