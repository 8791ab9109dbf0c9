#pragma once
// The coordinate range the meshers accept. Their constructions (squared lengths, areas and volumes,
// circumradii, quality measures) must stay inside the double range, so a domain is checked before any
// work: coordinates of at most kMaxCoordinate in magnitude, an extent of at least kMinExtent. The
// Delaunay kernels alone have no such limit (their predicates are exact for every finite double).

#include <cmath>

#include "core/error.hpp"

namespace rebay {

inline constexpr double kMaxCoordinate = 1e60;
inline constexpr double kMinExtent = 1e-60;

// `extent`: the largest side of the domain's bounding box; `magnitude`: its largest |coordinate|.
// An extent of 0 passes: the caller reports a degenerate domain in its own words.
inline void check_domain_scale(double extent, double magnitude) {
  REBAY_CHECK(magnitude <= kMaxCoordinate && (extent == 0 || extent >= kMinExtent),
              "the domain spans " << extent << " with coordinates up to " << magnitude
                                  << " in magnitude; rebay meshes domains with coordinates of at most "
                                  << kMaxCoordinate << " and an extent of at least " << kMinExtent
                                  << " (beyond that, squared lengths and volumes leave the double range): "
                                     "rescale the geometry and the size field, e.g. to units where the "
                                     "domain is of order 1");
}

}  // namespace rebay
