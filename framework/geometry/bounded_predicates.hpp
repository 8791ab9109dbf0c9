// orient2d and incircle for point sets whose coordinates are "tame" (tame_coordinates() below):
// exact signs, like predicates.hpp, with a cheaper inline filter. For the Delaunay kernel's inner
// loop, where these run about ten times per inserted point.
//
// Why the filter may drop predicates.hpp's range guards: if every coordinate is 0 or has
// 2^-100 <= |x| <= 2^100, every coordinate is a multiple of 2^-152, so every nonzero computed
// difference has magnitude >= 2^-152 (and <= 2^101), every nonzero product of two of them >= 2^-304,
// every computed product a multiple of 2^-356, every nonzero difference of products >= 2^-356, and
// the lifted terms of incircle >= 2^-660. No operation underflows or overflows, which is all that
// Shewchuk's stage-A error analysis (1997, section 4.3) assumes.
//
// orient2d_tame: Shewchuk's stage-A test as it stands: |det| > (3 + 16 eps) eps (|l| + |r|).
// incircle_tame: a semi-static bound in place of the permanent. With mx, my the largest |x| and |y|
// differences to d, each computed permanent term is at most (1 + eps)^5 * 2 mx my (mx^2 + my^2), the
// computed permanent P at most (1 + eps)^7 * 6 mx my (mx^2 + my^2); the computed bound
// fl(fl(K fl(mx my)) fl(fl(mx^2) + fl(my^2))) is at least (1 - eps)^5 K mx my (mx^2 + my^2). With
// K = 66 eps it exceeds Shewchuk's (10 + 96 eps) eps P, so |det| > bound decides the sign.
// Undecided cases go to the exact evaluation of predicates.cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

#include "geometry/predicates.hpp"

namespace rebay {

namespace bounded_detail {
inline constexpr double kMinTame = 0x1p-100;
inline constexpr double kMaxTame = 0x1p+100;
inline constexpr double kIncircleSemiStatic = 66.0 * predicates_detail::kEpsilon;
inline constexpr double kOrient2dStageA = (3.0 + 16.0 * predicates_detail::kEpsilon) * predicates_detail::kEpsilon;
}  // namespace bounded_detail

// True if every coordinate is 0 or has magnitude in [2^-100, 2^100] (so NaN and inf are not tame).
inline bool tame_coordinates(std::span<const double> coords) {
  using namespace bounded_detail;
  bool tame = true;
  for (const double x : coords) {
    const double a = std::fabs(x);
    tame &= (a == 0.0) | ((a >= kMinTame) & (a <= kMaxTame));
  }
  return tame;
}

// Precondition: a, b, c have tame coordinates.
inline int orient2d_tame(const double* a, const double* b, const double* c) {
  const double l = (a[0] - c[0]) * (b[1] - c[1]);
  const double r = (a[1] - c[1]) * (b[0] - c[0]);
  const double det = l - r;
  const double bound = bounded_detail::kOrient2dStageA * (std::fabs(l) + std::fabs(r));
  // The sign without a branch on it (it is close to random in a walk); the branch on the bound is
  // almost always taken.
  if (std::fabs(det) > bound) [[likely]]
    return (det > 0.0) - (det < 0.0);
  return predicates_detail::orient2d_exact(a, b, c);
}

// Precondition: a, b, c, d have tame coordinates. Same sign convention as incircle().
inline int incircle_tame(const double* a, const double* b, const double* c, const double* d) {
  const double adx = a[0] - d[0], ady = a[1] - d[1];
  const double bdx = b[0] - d[0], bdy = b[1] - d[1];
  const double cdx = c[0] - d[0], cdy = c[1] - d[1];
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det = alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
                     clift * (adx * bdy - bdx * ady);
  const double mx = std::max(std::max(std::fabs(adx), std::fabs(bdx)), std::fabs(cdx));
  const double my = std::max(std::max(std::fabs(ady), std::fabs(bdy)), std::fabs(cdy));
  const double bound = (bounded_detail::kIncircleSemiStatic * (mx * my)) * (mx * mx + my * my);
  if (std::fabs(det) > bound) [[likely]]
    return (det > 0.0) - (det < 0.0);
  return predicates_detail::incircle_exact(a, b, c, d);
}

}  // namespace rebay
