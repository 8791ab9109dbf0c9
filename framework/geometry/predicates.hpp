// Robust geometric predicates: the only place in rebay where a determinant is compared with zero.
//
// Each predicate returns the exact sign (+1, 0, -1) of its determinant for every finite double input.
// The inline part is a floating-point filter (Shewchuk's stage-A error bounds); when it cannot decide,
// or when the inputs are so large or small that the filter's error analysis does not hold (overflow,
// underflow), the out-of-line exact evaluation in predicates.cpp decides. No global initialisation.
// A non-finite coordinate (inf, NaN) makes the exact evaluation throw rebay::Error.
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
// Every determinant is antisymmetric: swapping any two arguments flips the sign.
//
// Stages (Shewchuk 1997, "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric
// Predicates"): A = the inline filter below; B and exact = expansion arithmetic on the stack;
// multiprecision (GMP) only for inputs whose exponents span more than the expansion window.
// predicates.cpp documents the exact ranges.
#pragma once

#include <cmath>

#include "core/types.hpp"

#if defined(__FAST_MATH__)
#error "the predicates' error bounds need IEEE arithmetic: do not compile with -ffast-math"
#endif

namespace rebay {

namespace predicates_detail {
// Exact evaluation: expansion arithmetic, multiprecision for extreme exponents (predicates.cpp).
int orient2d_exact(const double* a, const double* b, const double* c);
int incircle_exact(const double* a, const double* b, const double* c, const double* d);
int orient3d_exact(const double* a, const double* b, const double* c, const double* d);
int insphere_exact(const double* a, const double* b, const double* c, const double* d,
                   const double* e);
// The multiprecision evaluation alone (exact for every finite input; slow). For tests.
int orient2d_multiprecision(const double* a, const double* b, const double* c);
int incircle_multiprecision(const double* a, const double* b, const double* c, const double* d);
int orient3d_multiprecision(const double* a, const double* b, const double* c, const double* d);
int insphere_multiprecision(const double* a, const double* b, const double* c, const double* d,
                            const double* e);

// Stage-A error bounds (Shewchuk 1997, section 4.3), relative to the permanent (the sum of the
// absolute values of the determinant's monomials, computed in floating point). Each gets a slack of
// 2^-64 that absorbs the underflow errors allowed by the guards in filter_decides().
inline constexpr double kEpsilon = 0x1p-53;  // half an ulp of 1: the unit round-off
inline constexpr double kSlack = 0x1p-64;
inline constexpr double kOrient2dBound = (3.0 + 16.0 * kEpsilon) * kEpsilon + kSlack;
inline constexpr double kIncircleBound = (10.0 + 96.0 * kEpsilon) * kEpsilon + kSlack;
inline constexpr double kOrient3dBound = (7.0 + 56.0 * kEpsilon) * kEpsilon + kSlack;
inline constexpr double kInsphereBound = (16.0 + 224.0 * kEpsilon) * kEpsilon + kSlack;

// Range guard. Shewchuk's bounds assume no underflow and no overflow.
//  * Overflow makes a product or the permanent infinite (or NaN): permanent <= kMaxPermanent fails.
//  * A product that underflows is off by at most 2^-1075 absolutely, and that error is multiplied by
//    the factors the product is later multiplied with. With S the sum of the squared lengths of the
//    difference vectors (the lifts), the total underflow error is at most 2^-1075 times 2 (orient2d),
//    7 max(1, zsum) (orient3d, zsum = |adz| + |bdz| + |cdz|), 16 max(1, S) (incircle) or
//    128 max(1, S^2) (insphere). Requiring permanent >= kMinPermanent and permanent >= amplifier *
//    kAmplifierScale (amplifier = 0, zsum, S or S^2) bounds it by 2^-68 * permanent, inside the slack.
// NaN inputs fail every comparison, so they reach the exact evaluation too. Contracting these
// expressions into FMAs (e.g. -march=native) only removes roundings, so the bounds still hold.
inline constexpr double kMinPermanent = 0x1p-900;
inline constexpr double kMaxPermanent = 0x1p+1000;
inline constexpr double kAmplifierScale = 0x1p-1000;

inline bool filter_decides(double det, double permanent, double bound, double amplifier) {
  return permanent >= kMinPermanent && permanent <= kMaxPermanent &&
         permanent >= amplifier * kAmplifierScale && std::fabs(det) > bound * permanent;
}
inline int sign(double v) { return (v > 0.0) - (v < 0.0); }
}  // namespace predicates_detail

inline int orient2d(const double* a, const double* b, const double* c) {
  using namespace predicates_detail;
  const double l = (a[0] - c[0]) * (b[1] - c[1]);
  const double r = (a[1] - c[1]) * (b[0] - c[0]);
  const double det = l - r;
  if (filter_decides(det, std::fabs(l) + std::fabs(r), kOrient2dBound, 0.0)) return sign(det);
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
  if (filter_decides(det, permanent, kIncircleBound, alift + blift + clift)) return sign(det);
  return incircle_exact(a, b, c, d);
}

inline int orient3d(const double* a, const double* b, const double* c, const double* d) {
  using namespace predicates_detail;
  const double adx = a[0] - d[0], ady = a[1] - d[1], adz = a[2] - d[2];
  const double bdx = b[0] - d[0], bdy = b[1] - d[1], bdz = b[2] - d[2];
  const double cdx = c[0] - d[0], cdy = c[1] - d[1], cdz = c[2] - d[2];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  // det[b - a, c - a, d - a] = -det[a - d, b - d, c - d]; expanded along the z column.
  const double det = adz * (cdxbdy - bdxcdy) + bdz * (adxcdy - cdxady) + cdz * (bdxady - adxbdy);
  const double adzp = std::fabs(adz), bdzp = std::fabs(bdz), cdzp = std::fabs(cdz);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * adzp +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * bdzp +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * cdzp;
  if (filter_decides(det, permanent, kOrient3dBound, adzp + bdzp + cdzp)) return sign(det);
  return orient3d_exact(a, b, c, d);
}

inline int insphere(const double* a, const double* b, const double* c, const double* d,
                    const double* e) {
  using namespace predicates_detail;
  const double aex = a[0] - e[0], aey = a[1] - e[1], aez = a[2] - e[2];
  const double bex = b[0] - e[0], bey = b[1] - e[1], bez = b[2] - e[2];
  const double cex = c[0] - e[0], cey = c[1] - e[1], cez = c[2] - e[2];
  const double dex = d[0] - e[0], dey = d[1] - e[1], dez = d[2] - e[2];
  const double aexbey = aex * bey, bexaey = bex * aey;
  const double bexcey = bex * cey, cexbey = cex * bey;
  const double cexdey = cex * dey, dexcey = dex * cey;
  const double dexaey = dex * aey, aexdey = aex * dey;
  const double aexcey = aex * cey, cexaey = cex * aey;
  const double bexdey = bex * dey, dexbey = dex * bey;
  const double ab = aexbey - bexaey, bc = bexcey - cexbey, cd = cexdey - dexcey;
  const double da = dexaey - aexdey, ac = aexcey - cexaey, bd = bexdey - dexbey;
  // The 3x3 minors det[b; c; d] etc. of the rows p - e, expanded along the z column.
  const double abc = aez * bc - bez * ac + cez * ab;
  const double bcd = bez * cd - cez * bd + dez * bc;
  const double cda = cez * da + dez * ac + aez * cd;
  const double dab = dez * ab + aez * bd + bez * da;
  const double alift = aex * aex + aey * aey + aez * aez;
  const double blift = bex * bex + bey * bey + bez * bez;
  const double clift = cex * cex + cey * cey + cez * cez;
  const double dlift = dex * dex + dey * dey + dez * dez;
  // -det[a - e, |a - e|^2; b - e, ...; d - e, ...] (4x4), expanded along the lift column.
  const double det = (clift * dab - dlift * abc) + (alift * bcd - blift * cda);
  const double aezp = std::fabs(aez), bezp = std::fabs(bez);
  const double cezp = std::fabs(cez), dezp = std::fabs(dez);
  const double aexbeyp = std::fabs(aexbey), bexaeyp = std::fabs(bexaey);
  const double bexceyp = std::fabs(bexcey), cexbeyp = std::fabs(cexbey);
  const double cexdeyp = std::fabs(cexdey), dexceyp = std::fabs(dexcey);
  const double dexaeyp = std::fabs(dexaey), aexdeyp = std::fabs(aexdey);
  const double aexceyp = std::fabs(aexcey), cexaeyp = std::fabs(cexaey);
  const double bexdeyp = std::fabs(bexdey), dexbeyp = std::fabs(dexbey);
  const double permanent =
      ((cexdeyp + dexceyp) * bezp + (dexbeyp + bexdeyp) * cezp + (bexceyp + cexbeyp) * dezp) * alift +
      ((dexaeyp + aexdeyp) * cezp + (aexceyp + cexaeyp) * dezp + (cexdeyp + dexceyp) * aezp) * blift +
      ((aexbeyp + bexaeyp) * dezp + (bexdeyp + dexbeyp) * aezp + (dexaeyp + aexdeyp) * bezp) * clift +
      ((bexceyp + cexbeyp) * aezp + (cexaeyp + aexceyp) * bezp + (aexbeyp + bexaeyp) * cezp) * dlift;
  const double lifts = alift + blift + clift + dlift;
  if (filter_decides(det, permanent, kInsphereBound, lifts * lifts)) return sign(det);
  return insphere_exact(a, b, c, d, e);
}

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
