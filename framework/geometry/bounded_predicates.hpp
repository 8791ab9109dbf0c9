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

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// Two incircle_tame tests against the same d at once, (a1, b1, c1) in the low SIMD lane and
// (a2, b2, c2) in the high one: each lane performs exactly the operations of incircle_tame in the
// same order (IEEE double, no contraction), so it decides the same signs; a lane the filter leaves
// undecided goes to the exact evaluation. Writes the two signs.
inline void incircle_tame_pair(const double* a1, const double* b1, const double* c1, const double* a2,
                               const double* b2, const double* c2, const double* d, int sign[2]) {
#if defined(__SSE2__)
  const __m128d dx = _mm_set1_pd(d[0]), dy = _mm_set1_pd(d[1]);
  const __m128d pa1 = _mm_loadu_pd(a1), pa2 = _mm_loadu_pd(a2);
  const __m128d pb1 = _mm_loadu_pd(b1), pb2 = _mm_loadu_pd(b2);
  const __m128d pc1 = _mm_loadu_pd(c1), pc2 = _mm_loadu_pd(c2);
  const __m128d adx = _mm_sub_pd(_mm_unpacklo_pd(pa1, pa2), dx), ady = _mm_sub_pd(_mm_unpackhi_pd(pa1, pa2), dy);
  const __m128d bdx = _mm_sub_pd(_mm_unpacklo_pd(pb1, pb2), dx), bdy = _mm_sub_pd(_mm_unpackhi_pd(pb1, pb2), dy);
  const __m128d cdx = _mm_sub_pd(_mm_unpacklo_pd(pc1, pc2), dx), cdy = _mm_sub_pd(_mm_unpackhi_pd(pc1, pc2), dy);
  const __m128d alift = _mm_add_pd(_mm_mul_pd(adx, adx), _mm_mul_pd(ady, ady));
  const __m128d blift = _mm_add_pd(_mm_mul_pd(bdx, bdx), _mm_mul_pd(bdy, bdy));
  const __m128d clift = _mm_add_pd(_mm_mul_pd(cdx, cdx), _mm_mul_pd(cdy, cdy));
  const __m128d ta = _mm_mul_pd(alift, _mm_sub_pd(_mm_mul_pd(bdx, cdy), _mm_mul_pd(cdx, bdy)));
  const __m128d tb = _mm_mul_pd(blift, _mm_sub_pd(_mm_mul_pd(cdx, ady), _mm_mul_pd(adx, cdy)));
  const __m128d tc = _mm_mul_pd(clift, _mm_sub_pd(_mm_mul_pd(adx, bdy), _mm_mul_pd(bdx, ady)));
  const __m128d det = _mm_add_pd(_mm_add_pd(ta, tb), tc);
  const __m128d abs_mask = _mm_castsi128_pd(_mm_set1_epi64x(0x7FFFFFFFFFFFFFFF));
  const __m128d mx = _mm_max_pd(_mm_max_pd(_mm_and_pd(adx, abs_mask), _mm_and_pd(bdx, abs_mask)),
                                _mm_and_pd(cdx, abs_mask));
  const __m128d my = _mm_max_pd(_mm_max_pd(_mm_and_pd(ady, abs_mask), _mm_and_pd(bdy, abs_mask)),
                                _mm_and_pd(cdy, abs_mask));
  const __m128d bound = _mm_mul_pd(_mm_mul_pd(_mm_set1_pd(bounded_detail::kIncircleSemiStatic), _mm_mul_pd(mx, my)),
                                   _mm_add_pd(_mm_mul_pd(mx, mx), _mm_mul_pd(my, my)));
  const int decided = _mm_movemask_pd(_mm_cmpgt_pd(_mm_and_pd(det, abs_mask), bound));
  const int positive = _mm_movemask_pd(_mm_cmpgt_pd(det, _mm_setzero_pd()));
  const int negative = _mm_movemask_pd(_mm_cmplt_pd(det, _mm_setzero_pd()));
  if (decided == 3) [[likely]] {
    sign[0] = (positive & 1) - (negative & 1);
    sign[1] = (positive >> 1) - (negative >> 1);
    return;
  }
  sign[0] = (decided & 1) ? (positive & 1) - (negative & 1) : predicates_detail::incircle_exact(a1, b1, c1, d);
  sign[1] = (decided & 2) ? (positive >> 1) - (negative >> 1) : predicates_detail::incircle_exact(a2, b2, c2, d);
#else
  sign[0] = incircle_tame(a1, b1, c1, d);
  sign[1] = incircle_tame(a2, b2, c2, d);
#endif
}

}  // namespace rebay
