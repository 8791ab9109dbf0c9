// Robust geometric predicates: the only place in rebay where a determinant is compared with zero.
//
// Each predicate returns the exact sign (+1, 0, -1) of its determinant for every finite double input.
// The inline part is a floating-point filter (Shewchuk's stage-A error bounds); when it cannot decide,
// or when the inputs are so large or small that the filter's error analysis does not hold (overflow,
// underflow), the out-of-line exact evaluation in predicates.cpp decides. No global initialisation.
//
// Conventions:
//   orient2d(a, b, c)        > 0  iff a, b, c are in counter-clockwise order.
//   incircle(a, b, c, d)     > 0  iff d lies strictly inside the circle through a, b, c, given that
//                                 a, b, c are counter-clockwise (the sign flips for clockwise a, b, c).
//   orient3d(a, b, c, d)     > 0  iff det[b - a, c - a, d - a] > 0, i.e. d lies on the side of the plane
//                                 a, b, c from which a, b, c appear counter-clockwise (the tetrahedron
//                                 abcd is positively oriented).
//   insphere(a, b, c, d, e)  > 0  iff e lies strictly inside the sphere through a, b, c, d, given that
//                                 orient3d(a, b, c, d) > 0 (the sign flips for a negative tetrahedron).
#pragma once

#include <cmath>

#include "core/types.hpp"

namespace rebay {

namespace predicates_detail {
// Exact evaluation (adaptive expansion arithmetic, multiprecision for extreme exponents).
int orient2d_exact(const double* a, const double* b, const double* c);
int incircle_exact(const double* a, const double* b, const double* c, const double* d);
int orient3d_exact(const double* a, const double* b, const double* c, const double* d);
int insphere_exact(const double* a, const double* b, const double* c, const double* d,
                   const double* e);

inline constexpr double kEpsilon = 0x1p-53;  // half an ulp of 1: the unit round-off
inline constexpr double kOrient2dBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
inline constexpr double kIncircleBound = (10.0 + 96.0 * kEpsilon) * kEpsilon;
inline constexpr double kOrient3dBound = (7.0 + 56.0 * kEpsilon) * kEpsilon;
inline constexpr double kInsphereBound = (16.0 + 224.0 * kEpsilon) * kEpsilon;
// The error bounds assume no underflow or overflow. Products that underflow add at most 2^-1074
// each, which is negligible against bound * permanent when the permanent is above kMinPermanent;
// an overflow makes the permanent infinite. Outside [kMinPermanent, kMaxPermanent] the filter
// therefore defers to the exact evaluation.
inline constexpr double kMinPermanent = 0x1p-900;
inline constexpr double kMaxPermanent = 0x1p+1000;

inline bool filter_decides(double det, double permanent, double bound) {
  return permanent >= kMinPermanent && permanent <= kMaxPermanent &&
         std::fabs(det) > bound * permanent;
}
inline int sign(double v) { return (v > 0.0) - (v < 0.0); }
}  // namespace predicates_detail

inline int orient2d(const double* a, const double* b, const double* c) {
  using namespace predicates_detail;
  const double l = (a[0] - c[0]) * (b[1] - c[1]);
  const double r = (a[1] - c[1]) * (b[0] - c[0]);
  const double det = l - r;
  if (filter_decides(det, std::fabs(l) + std::fabs(r), kOrient2dBound)) return sign(det);
  return orient2d_exact(a, b, c);
}

inline int incircle(const double* a, const double* b, const double* c, const double* d) {
  using namespace predicates_detail;
  const double adx = a[0] - d[0], ady = a[1] - d[1];
  const double bdx = b[0] - d[0], bdy = b[1] - d[1];
  const double cdx = c[0] - d[0], cdy = c[1] - d[1];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  if (filter_decides(det, permanent, kIncircleBound)) return sign(det);
  return incircle_exact(a, b, c, d);
}

int orient3d(const double* a, const double* b, const double* c, const double* d);
int insphere(const double* a, const double* b, const double* c, const double* d, const double* e);

inline int orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  return orient2d(a.data(), b.data(), c.data());
}
inline int incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  return incircle(a.data(), b.data(), c.data(), d.data());
}
inline int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return orient3d(a.data(), b.data(), c.data(), d.data());
}
inline int insphere(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e) {
  return insphere(a.data(), b.data(), c.data(), d.data(), e.data());
}

}  // namespace rebay
