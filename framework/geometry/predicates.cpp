// Exact evaluation behind the inline filters of predicates.hpp.
//
// Every determinant is a homogeneous polynomial of degree k in the coordinate differences
// (orient2d k = 2, orient3d k = 3, incircle k = 4, insphere k = 5). Its sign is decided by
//
// Stage 2, expansion arithmetic (Shewchuk 1997, sections 2 and 4), on the stack, no allocation.
//   Let H be the largest exponent of the most significant bit and L the smallest exponent of the
//   least significant bit over the nonzero input coordinates. All inputs are first multiplied by an
//   exact power of two 2^s (s = 0 when possible) so that H + s <= top_k and L + s >= bottom_k:
//       orient2d  top 480, bottom -537   (window H - L <= 1017 bits)
//       orient3d  top 320, bottom -358   (window H - L <=  678 bits)
//       incircle  top 240, bottom -268   (window H - L <=  508 bits)
//       insphere  top 190, bottom -214   (window H - L <=  404 bits)
//   (a double's own bits span at most 52 of these, so e.g. incircle takes any inputs whose nonzero
//   magnitudes lie within a factor of about 2^456 = 1e137 of each other, at any absolute scale).
//   Why this is exact: then every input is an integer multiple of 2^bottom_k, so every product of
//   j <= k factors, and every two-sum / two-product error term, is an integer multiple of
//   2^(k bottom_k) >= 2^-1074; such a value is representable whenever it is below 2^-1022, so every
//   operation rounds exactly as it would with an unbounded exponent range (no underflow). top_k keeps
//   every magnitude, including the 2^27 + 1 Dekker splitting products, below 2^1000 (no overflow).
//   Under these two conditions Shewchuk's theorems hold and the expansions are exact.
//   Inside stage 2 (no heap allocation; expansions are compressed after each product):
//     * the differences are computed by two_diff as head + tail, |tail| <= eps |head|;
//     * the determinant of the heads is computed exactly. If all tails are zero (integer grids,
//       nearby points) that is the answer;
//     * stage B: it decides if it exceeds k eps (1 + 2^-40) fl(P), P the permanent of the heads;
//     * stage C: the first-order tail terms, evaluated in floating point, are added to it exactly;
//       the sum decides if it exceeds (k(k-1)/2 + d k) eps^2 (1 + 2^-20) fl(P), d the depth of that
//       floating-point expression (see heads_decide for both bounds);
//     * otherwise the determinant of the full two-component differences is computed exactly.
//     * A stack expansion that could outgrow its array (only possible in insphere, never observed)
//       makes the evaluation fall through to stage 3.
// Stage 3, GMP (outside the window, e.g. 1e-300 mixed with 1e300): every input is an exact integer
//   multiple of 2^L; the determinant of the integers x / 2^L is evaluated in mpz_t arithmetic and has
//   the same sign (homogeneity). Exact for every finite input.
//
// The error-free transformations follow the published algorithms (Two-Sum, Fast-Two-Sum, Two-Diff,
// Dekker's Split and Two-Product; Fast-Expansion-Sum, Scale-Expansion and Compress with zero
// elimination). Dekker splitting is used unless the compiler targets hardware FMA (__FP_FAST_FMA),
// in which case two_product takes its error term from std::fma: GCC contracts a * b - c into an FMA
// on such targets, which would break the splitting.
#include "geometry/predicates.hpp"

#include <gmp.h>

#include <algorithm>
#include <array>
#include <bit>
#include <climits>
#include <cstdint>

#include "core/error.hpp"

#if defined(__FAST_MATH__)
#error "predicates.cpp relies on IEEE round-to-nearest arithmetic: do not compile it with -ffast-math"
#endif

namespace rebay::predicates_detail {
namespace {

// ---------------------------------------------------------------------------------------------
// Error-free transformations. A Pair is hi + lo exactly, with hi the rounded result.
struct Pair {
  double hi, lo;
};

inline Pair two_sum(double a, double b) {
  const double x = a + b;
  const double b_virtual = x - a;
  const double a_virtual = x - b_virtual;
  return {x, (a - a_virtual) + (b - b_virtual)};
}

inline Pair fast_two_sum(double a, double b) {  // requires |a| >= |b|
  const double x = a + b;
  return {x, b - (x - a)};
}

inline Pair two_diff(double a, double b) {
  const double x = a - b;
  const double b_virtual = a - x;
  const double a_virtual = x + b_virtual;
  return {x, (a - a_virtual) + (b_virtual - b)};
}

// Multiplies doubles by one fixed factor exactly: a * factor = hi + lo.
class ExactMultiplier {
 public:
#if defined(__FP_FAST_FMA)
  explicit ExactMultiplier(double factor) : b_(factor) {}
  Pair operator()(double a) const {
    const double x = a * b_;
    return {x, std::fma(a, b_, -x)};
  }

 private:
  double b_;
#else
  explicit ExactMultiplier(double factor) : b_(factor) { split(factor, bhi_, blo_); }
  Pair operator()(double a) const {
    double ahi, alo;
    split(a, ahi, alo);
    const double x = a * b_;
    const double err1 = x - ahi * bhi_;
    const double err2 = err1 - alo * bhi_;
    const double err3 = err2 - ahi * blo_;
    return {x, alo * blo_ - err3};
  }

 private:
  // Dekker: a = hi + lo, each with at most 26 significant bits.
  static void split(double a, double& hi, double& lo) {
    constexpr double kSplitter = 134217729.0;  // 2^27 + 1
    const double c = kSplitter * a;
    const double big = c - a;
    hi = c - big;
    lo = a - hi;
  }
  double b_, bhi_, blo_;
#endif
};

// ---------------------------------------------------------------------------------------------
// Expansions: components in increasing magnitude, nonoverlapping, no zeros; length 0 means zero.

// h = e + fsign * f (fsign = +1 or -1). h holds en + fn components and overlaps neither input.
// Fast-Expansion-Sum: merge by increasing magnitude, then a chain of Two-Sums; zeros are dropped.
int sum_zeroelim(int en, const double* e, int fn, const double* f, double fsign, double* h) {
  if (fn == 0) {
    std::copy(e, e + en, h);
    return en;
  }
  if (en == 0) {
    for (int j = 0; j < fn; ++j) h[j] = fsign * f[j];
    return fn;
  }
  int i = 0, j = 0, n = 0;
  double enow = e[0], fnow = fsign * f[0];
  const auto take_smaller = [&]() {
    double g;
    if (j == fn || (i < en && std::fabs(enow) <= std::fabs(fnow))) {
      g = enow;
      if (++i < en) enow = e[i];
    } else {
      g = fnow;
      if (++j < fn) fnow = fsign * f[j];
    }
    return g;
  };
  double q = take_smaller();
  Pair s = fast_two_sum(take_smaller(), q);
  q = s.hi;
  if (s.lo != 0.0) h[n++] = s.lo;
  while (i < en || j < fn) {
    s = two_sum(q, take_smaller());
    q = s.hi;
    if (s.lo != 0.0) h[n++] = s.lo;
  }
  if (q != 0.0) h[n++] = q;
  return n;
}

// h = b * e. h holds 2 en components and does not overlap e. (Scale-Expansion.)
int scale_zeroelim(int en, const double* e, double b, double* h) {
  if (en == 0 || b == 0.0) return 0;
  const ExactMultiplier times_b(b);
  int n = 0;
  Pair p = times_b(e[0]);
  double q = p.hi;
  if (p.lo != 0.0) h[n++] = p.lo;
  for (int i = 1; i < en; ++i) {
    p = times_b(e[i]);
    const Pair s = two_sum(q, p.lo);
    if (s.lo != 0.0) h[n++] = s.lo;
    const Pair t = fast_two_sum(p.hi, s.hi);
    if (t.lo != 0.0) h[n++] = t.lo;
    q = t.hi;
  }
  if (q != 0.0) h[n++] = q;
  return n;
}

// Shortens e in place (same value, nonadjacent components). Returns the new length.
int compress(int en, double* e) {
  if (en <= 1) return en;
  int bottom = en - 1;
  double q = e[bottom];
  for (int i = en - 2; i >= 0; --i) {
    const Pair s = fast_two_sum(q, e[i]);
    if (s.lo != 0.0) {
      e[bottom--] = s.hi;
      q = s.lo;
    } else {
      q = s.hi;
    }
  }
  e[bottom] = q;
  int top = 0;
  for (int i = bottom + 1; i < en; ++i) {
    const Pair s = fast_two_sum(e[i], q);
    if (s.lo != 0.0) e[top++] = s.lo;
    q = s.hi;
  }
  e[top++] = q;
  return top;
}

// A fixed-capacity expansion (used for the two-component differences).
template <int N>
struct Fixed {
  static constexpr int kCapacity = N;
  int n = 0;
  double c[N];  // the first n are the components
  int size() const { return n; }
  const double* data() const { return c; }
};
using Diff = Fixed<2>;

// An expansion that is built by repeated addition (two ping-pong buffers of N components). A sum
// that could exceed N components is refused and marks the accumulator as overflowed.
template <int N>
class Accumulator {
 public:
  static constexpr int kCapacity = N;
  int size() const { return n_; }
  const double* data() const { return buf_[cur_]; }
  bool overflowed() const { return overflowed_; }
  int sign() const { return n_ == 0 ? 0 : (buf_[cur_][n_ - 1] > 0.0 ? 1 : -1); }

  void add(int fn, const double* f, double fsign) {
    if (fn == 0) return;
    if (n_ + fn > N) {
      overflowed_ = true;
      return;
    }
    if (n_ == 0) {
      for (int j = 0; j < fn; ++j) buf_[cur_][j] = fsign * f[j];
      n_ = fn;
      return;
    }
    n_ = sum_zeroelim(n_, buf_[cur_], fn, f, fsign, buf_[cur_ ^ 1]);
    cur_ ^= 1;
  }
  // this += fsign * e * f, one Scale-Expansion of e per component of f.
  template <class E, class F>
  void add_product(const E& e, const F& f, double fsign) {
    double part[2 * E::kCapacity];
    if (e.size() == 1 && f.size() == 1) {  // the common case of exact differences
      const Pair p = ExactMultiplier(f.data()[0])(e.data()[0]);
      int n = 0;
      if (p.lo != 0.0) part[n++] = p.lo;
      if (p.hi != 0.0) part[n++] = p.hi;
      add(n, part, fsign);
    } else {
      for (int j = 0; j < f.size(); ++j) add(scale_zeroelim(e.size(), e.data(), f.data()[j], part), part, fsign);
    }
    if constexpr (requires { e.overflowed(); }) overflowed_ = overflowed_ || e.overflowed();
    if constexpr (requires { f.overflowed(); }) overflowed_ = overflowed_ || f.overflowed();
  }
  void compress_in_place() {
    if (n_ > 2) n_ = compress(n_, buf_[cur_]);
  }

 private:
  double buf_[2][N];
  int n_ = 0, cur_ = 0;
  bool overflowed_ = false;
};

// Every component is written (unused ones as 0), so copies never read indeterminate values.
inline Diff difference(double a, double b) {
  const Pair p = two_diff(a, b);
  Diff d;
  d.n = p.lo != 0.0 ? 2 : (p.hi != 0.0 ? 1 : 0);
  d.c[0] = p.lo != 0.0 ? p.lo : p.hi;
  d.c[1] = p.lo != 0.0 ? p.hi : 0.0;
  return d;
}

inline Diff head(const Diff& d) {
  Diff h;
  h.n = d.n > 0 ? 1 : 0;
  h.c[0] = d.n > 0 ? d.c[d.n - 1] : 0.0;
  h.c[1] = 0.0;
  return h;
}

inline double head_value(const Diff& d) { return d.n > 0 ? d.c[d.n - 1] : 0.0; }

inline double tail_value(const Diff& d) { return d.n == 2 ? d.c[0] : 0.0; }

// True if the exact value of the expansion e differs from zero by more than bound: a nonoverlapping
// expansion with largest component g has a magnitude above |g| - 2^lsb(g).
bool exceeds(int en, const double* e, double bound) {
  if (en == 0) return false;
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(std::fabs(e[en - 1]));
  if ((bits & ((std::uint64_t{1} << 52) - 1)) == 0) return false;  // a power of two: no bound
  return std::bit_cast<double>(bits & (bits - 1)) > bound;           // |g| - 2^lsb(g), exactly
}

// Stages B and C. The differences are heads h plus tails t with |t| <= eps |h|; P is the exact
// permanent of the heads (the sum of the absolute values of the determinant's monomials of degree k),
// of which fl(P) is within a factor 1 + 2^-40 or so.
//  B: |det(h + t) - det(h)| <= ((1 + eps)^k - 1) P <= k eps (1 + 2^-40) fl(P).
//  C: det(h + t) = det(h) + L + R with L = sum_i t_i d det / d h_i (first order) and the remainder
//     |R| <= ((1 + eps)^k - 1 - k eps) P <= k(k-1)/2 eps^2 (1 + k eps) P. L is evaluated in floating
//     point by an expression of depth at most d, so |fl(L) - L| <= gamma_d * permanent(L) and
//     permanent(L) <= k eps P (every monomial has k factors). The expansion det(h) + fl(L) is exact,
//     and decides when it exceeds (k(k-1)/2 + d k) eps^2 (1 + 2^-20) fl(P).
// Both need fl(P) >= 2^-900 so that bound * fl(P) does not underflow.
template <class Det>
bool heads_decide(const Det& det, double permanent, int degree) {
  return permanent >= 0x1p-900 &&
         exceeds(det.size(), det.data(), degree * kEpsilon * (1.0 + 0x1p-40) * permanent);
}

// On success stores the sign of det(h) + first_order in sign.
template <class Det>
bool first_order_decides(const Det& det, double first_order, double permanent, int degree, int depth,
                         int& sign) {
  if (!(permanent >= 0x1p-900)) return false;
  double sum[Det::kCapacity + 1];
  const int n = sum_zeroelim(det.size(), det.data(), first_order != 0.0 ? 1 : 0, &first_order, 1.0, sum);
  const double bound = (degree * (degree - 1) / 2 + depth * degree) * kEpsilon * kEpsilon *
                       (1.0 + 0x1p-20) * permanent;
  if (!exceeds(n, sum, bound)) return false;
  sign = sum[n - 1] > 0.0 ? 1 : -1;
  return true;
}

// ---------------------------------------------------------------------------------------------
// Input analysis: exponents, finiteness, and the exact power-of-two rescaling of stage 2.
struct Window {
  int top, bottom;  // after rescaling: every msb <= top, every lsb >= bottom
};
constexpr Window kOrient2dWindow{480, -537};
constexpr Window kOrient3dWindow{320, -358};
constexpr Window kIncircleWindow{240, -268};
constexpr Window kInsphereWindow{190, -214};

enum class Route { kAllZero, kExpansion, kMultiprecision };

struct Bits {
  std::uint64_t significand;  // integer, x = +-significand * 2^exponent
  int exponent;
  bool negative;
};

inline Bits decompose(double x) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  std::uint64_t significand = bits & ((std::uint64_t{1} << 52) - 1);
  int exponent = -1074;
  if (biased != 0) {
    significand |= std::uint64_t{1} << 52;
    exponent = biased - 1075;
  }
  return {significand, exponent, (bits >> 63) != 0};
}

// Smallest lsb exponent and largest msb exponent over the nonzero values; throws on inf / NaN.
// Returns false if all values are zero.
bool exponent_range(const double* v, int count, const char* predicate, int& lsb, int& msb) {
  lsb = INT_MAX;
  msb = INT_MIN;
  for (int i = 0; i < count; ++i) {
    REBAY_CHECK(std::isfinite(v[i]), predicate << ": coordinate " << v[i]
                                               << " is not finite; the predicates need finite coordinates");
    const Bits b = decompose(v[i]);
    if (b.significand == 0) continue;
    lsb = std::min(lsb, b.exponent + std::countr_zero(b.significand));
    msb = std::max(msb, b.exponent + 63 - std::countl_zero(b.significand));
  }
  return msb != INT_MIN;
}

// Chooses the route; for the expansion route rescales v in place by an exact power of two.
Route prepare(double* v, int count, Window window, const char* predicate) {
  int lsb, msb;
  if (!exponent_range(v, count, predicate, lsb, msb)) return Route::kAllZero;
  const int smin = window.bottom - lsb, smax = window.top - msb;
  if (smin > smax) return Route::kMultiprecision;
  const int s = std::clamp(0, smin, smax);  // |s| <= 860
  if (s != 0) {
    const double factor = std::bit_cast<double>(static_cast<std::uint64_t>(s + 1023) << 52);
    for (int i = 0; i < count; ++i) v[i] *= factor;
  }
  return Route::kExpansion;
}

// ---------------------------------------------------------------------------------------------
// Stage 3: GMP integers.
class Mpz {
 public:
  Mpz() { mpz_init(v_); }
  ~Mpz() { mpz_clear(v_); }
  Mpz(const Mpz&) = delete;
  Mpz& operator=(const Mpz&) = delete;
  mpz_ptr get() { return v_; }
  operator mpz_ptr() { return v_; }
  operator mpz_srcptr() const { return v_; }

 private:
  mpz_t v_;
};

// out[i] = v[i] / 2^L exactly, L the smallest lsb exponent (zeros stay zero).
template <int kCount>
void to_integers(const double* v, Mpz (&out)[kCount], int lsb) {
  for (int i = 0; i < kCount; ++i) {
    const Bits b = decompose(v[i]);
    if (b.significand == 0) continue;  // mpz_init gives 0
    const int tz = std::countr_zero(b.significand);
    mpz_set_d(out[i], static_cast<double>(b.significand >> tz));  // exact: below 2^53
    mpz_mul_2exp(out[i], out[i], static_cast<mp_bitcnt_t>(b.exponent + tz - lsb));
    if (b.negative) mpz_neg(out[i], out[i]);
  }
}

// r = a * d - b * c
void det2(mpz_ptr r, mpz_srcptr a, mpz_srcptr b, mpz_srcptr c, mpz_srcptr d) {
  mpz_mul(r, a, d);
  mpz_submul(r, b, c);
}

// d[i] = x[i] - x[ref + i % dim] for the points before ref (one point per dim coordinates).
template <int kCount, int kDiffs>
void differences(Mpz (&x)[kCount], Mpz (&d)[kDiffs], int dim) {
  for (int i = 0; i < kDiffs; ++i) mpz_sub(d[i], x[i], x[kDiffs + i % dim]);
}

template <int kCount>
bool integers(const double* v, Mpz (&x)[kCount], const char* predicate) {
  int lsb, msb;
  if (!exponent_range(v, kCount, predicate, lsb, msb)) return false;
  to_integers(v, x, lsb);
  return true;
}

int orient2d_gmp(const double* v) {
  Mpz x[6], d[4], det;
  if (!integers(v, x, "orient2d")) return 0;
  differences(x, d, 2);  // acx acy bcx bcy
  det2(det, d[0], d[1], d[2], d[3]);
  return mpz_sgn(det.get());
}

int incircle_gmp(const double* v) {
  Mpz x[8], d[6], bc, ca, ab, lift, det;
  if (!integers(v, x, "incircle")) return 0;
  differences(x, d, 2);  // adx ady bdx bdy cdx cdy
  det2(bc, d[2], d[3], d[4], d[5]);
  det2(ca, d[4], d[5], d[0], d[1]);
  det2(ab, d[0], d[1], d[2], d[3]);
  const Mpz* minors[3] = {&bc, &ca, &ab};
  for (int p = 0; p < 3; ++p) {
    mpz_mul(lift, d[2 * p], d[2 * p]);
    mpz_addmul(lift, d[2 * p + 1], d[2 * p + 1]);
    mpz_addmul(det, lift, *minors[p]);
  }
  return mpz_sgn(det.get());
}

int orient3d_gmp(const double* v) {
  Mpz x[12], d[9], bc, ca, ab, det;
  if (!integers(v, x, "orient3d")) return 0;
  differences(x, d, 3);  // adx ady adz bdx bdy bdz cdx cdy cdz
  det2(bc, d[3], d[4], d[6], d[7]);
  det2(ca, d[6], d[7], d[0], d[1]);
  det2(ab, d[0], d[1], d[3], d[4]);
  mpz_mul(det, d[2], bc);
  mpz_addmul(det, d[5], ca);
  mpz_addmul(det, d[8], ab);
  return -mpz_sgn(det.get());  // det[b - a, c - a, d - a] = -det[a - d, b - d, c - d]
}

int insphere_gmp(const double* v) {
  Mpz x[15], d[12], ab, bc, cd, da, ac, bd, m[4], lift, det;
  if (!integers(v, x, "insphere")) return 0;
  differences(x, d, 3);  // aex aey aez bex ... dez
  const auto X = [&](int p) -> mpz_srcptr { return d[3 * p]; };
  const auto Y = [&](int p) -> mpz_srcptr { return d[3 * p + 1]; };
  const auto Z = [&](int p) -> mpz_srcptr { return d[3 * p + 2]; };
  det2(ab, X(0), Y(0), X(1), Y(1));
  det2(bc, X(1), Y(1), X(2), Y(2));
  det2(cd, X(2), Y(2), X(3), Y(3));
  det2(da, X(3), Y(3), X(0), Y(0));
  det2(ac, X(0), Y(0), X(2), Y(2));
  det2(bd, X(1), Y(1), X(3), Y(3));
  // m[0] = bcd, m[1] = cda, m[2] = dab, m[3] = abc
  mpz_mul(m[0], Z(1), cd), mpz_submul(m[0], Z(2), bd), mpz_addmul(m[0], Z(3), bc);
  mpz_mul(m[1], Z(2), da), mpz_addmul(m[1], Z(3), ac), mpz_addmul(m[1], Z(0), cd);
  mpz_mul(m[2], Z(3), ab), mpz_addmul(m[2], Z(0), bd), mpz_addmul(m[2], Z(1), da);
  mpz_mul(m[3], Z(0), bc), mpz_submul(m[3], Z(1), ac), mpz_addmul(m[3], Z(2), ab);
  // det = alift bcd - blift cda + clift dab - dlift abc
  for (int p = 0; p < 4; ++p) {
    mpz_mul(lift, X(p), X(p));
    mpz_addmul(lift, Y(p), Y(p));
    mpz_addmul(lift, Z(p), Z(p));
    if (p % 2 == 0)
      mpz_addmul(det, lift, m[p]);
    else
      mpz_submul(det, lift, m[p]);
  }
  return mpz_sgn(det.get());
}

// ---------------------------------------------------------------------------------------------
// Stage 2 evaluators. Each takes the (rescaled) differences and accumulates the determinant.

// out += s * (p * q - r * t)
template <class Out>
void add_cross(Out& out, const Diff& p, const Diff& q, const Diff& r, const Diff& t, double s) {
  out.add_product(p, q, s);
  out.add_product(r, t, -s);
}

template <class Out>
void compressed_cross(Out& out, const Diff& p, const Diff& q, const Diff& r, const Diff& t) {
  add_cross(out, p, q, r, t, 1.0);
  out.compress_in_place();
}

// orient2d: d = {acx, acy, bcx, bcy}; det = acx bcy - acy bcx.
template <int kDet>
void orient2d_eval(const Diff* d, Accumulator<kDet>& det) {
  add_cross(det, d[0], d[3], d[1], d[2], 1.0);
}

// incircle: d = {adx, ady, bdx, bdy, cdx, cdy}; det = alift bc + blift ca + clift ab.
template <int kTwo, int kDet>
void incircle_eval(const Diff* d, Accumulator<kDet>& det) {
  Accumulator<kTwo> minor[3], lift[3];
  compressed_cross(minor[0], d[2], d[5], d[4], d[3]);  // bc
  compressed_cross(minor[1], d[4], d[1], d[0], d[5]);  // ca
  compressed_cross(minor[2], d[0], d[3], d[2], d[1]);  // ab
  for (int p = 0; p < 3; ++p) {
    lift[p].add_product(d[2 * p], d[2 * p], 1.0);
    lift[p].add_product(d[2 * p + 1], d[2 * p + 1], 1.0);
    lift[p].compress_in_place();
    det.add_product(minor[p], lift[p], 1.0);
    det.compress_in_place();
  }
}

// orient3d: d = {adx, ady, adz, bdx, ..., cdz}; Shewchuk's det[a - d, b - d, c - d] =
// adz bc + bdz ca + cdz ab (the caller negates).
template <int kTwo, int kDet>
void orient3d_eval(const Diff* d, Accumulator<kDet>& det) {
  Accumulator<kTwo> minor[3];
  compressed_cross(minor[0], d[3], d[7], d[6], d[4]);  // bc
  compressed_cross(minor[1], d[6], d[1], d[0], d[7]);  // ca
  compressed_cross(minor[2], d[0], d[4], d[3], d[1]);  // ab
  for (int p = 0; p < 3; ++p) det.add_product(minor[p], d[3 * p + 2], 1.0);
}

// insphere: d = {aex, aey, aez, ..., dez}; det = alift bcd - blift cda + clift dab - dlift abc.
template <int kTwo, int kThree, int kLift, int kDet>
void insphere_eval(const Diff* d, Accumulator<kDet>& det) {
  const auto X = [&](int p) -> const Diff& { return d[3 * p]; };
  const auto Y = [&](int p) -> const Diff& { return d[3 * p + 1]; };
  const auto Z = [&](int p) -> const Diff& { return d[3 * p + 2]; };
  Accumulator<kTwo> ab, bc, cd, da, ac, bd;
  compressed_cross(ab, X(0), Y(1), X(1), Y(0));
  compressed_cross(bc, X(1), Y(2), X(2), Y(1));
  compressed_cross(cd, X(2), Y(3), X(3), Y(2));
  compressed_cross(da, X(3), Y(0), X(0), Y(3));
  compressed_cross(ac, X(0), Y(2), X(2), Y(0));
  compressed_cross(bd, X(1), Y(3), X(3), Y(1));
  Accumulator<kThree> m[4];  // bcd, cda, dab, abc
  const Accumulator<kTwo>* minors[4][3] = {{&cd, &bd, &bc}, {&da, &ac, &cd}, {&ab, &bd, &da}, {&bc, &ac, &ab}};
  const int zs[4][3] = {{1, 2, 3}, {2, 3, 0}, {3, 0, 1}, {0, 1, 2}};
  const double signs[4][3] = {{1, -1, 1}, {1, 1, 1}, {1, 1, 1}, {1, -1, 1}};
  for (int p = 0; p < 4; ++p)
    for (int k = 0; k < 3; ++k) m[p].add_product(*minors[p][k], Z(zs[p][k]), signs[p][k]);
  for (int p = 0; p < 4; ++p) {
    m[p].compress_in_place();
    Accumulator<kLift> lift;
    lift.add_product(X(p), X(p), 1.0);
    lift.add_product(Y(p), Y(p), 1.0);
    lift.add_product(Z(p), Z(p), 1.0);
    lift.compress_in_place();
    det.add_product(m[p], lift, p % 2 == 0 ? 1.0 : -1.0);
    det.compress_in_place();
  }
}

template <int kCount>
bool any_tail(const Diff (&d)[kCount]) {
  for (const Diff& x : d)
    if (x.n == 2) return true;
  return false;
}

template <int kCount>
void heads_of(const Diff (&d)[kCount], Diff (&h)[kCount]) {
  for (int i = 0; i < kCount; ++i) h[i] = head(d[i]);
}

// Differences x[i] - x[ref point] for the points before the reference (the last point).
template <int kCount>
void expansion_differences(const double* v, Diff (&d)[kCount], int dim) {
  for (int i = 0; i < kCount; ++i) d[i] = difference(v[i], v[kCount + i % dim]);
}

// --- full evaluations (heads and tails), kept out of line so their stack frames stay separate.
[[gnu::noinline]] int orient2d_full(const Diff (&d)[4]) {
  Accumulator<16> det;
  orient2d_eval(d, det);
  return det.sign();
}
[[gnu::noinline]] int incircle_full(const Diff (&d)[6]) {
  Accumulator<1536> det;
  incircle_eval<16>(d, det);
  return det.sign();
}
[[gnu::noinline]] int orient3d_full(const Diff (&d)[9]) {
  Accumulator<192> det;
  orient3d_eval<16>(d, det);
  return -det.sign();
}
// Structurally insphere could reach 36864 components; a nonoverlapping expansion inside the stage-2
// window has at most about 2040, so 2560 is never exceeded in practice. If it were: stage 3.
[[gnu::noinline]] int insphere_full(const Diff (&d)[12], const double* v) {
  Accumulator<2560> det;
  insphere_eval<16, 192, 24>(d, det);
  if (det.overflowed()) return insphere_gmp(v);
  return det.sign();
}

int orient2d_expansion(const double* v) {
  Diff d[4], h[4];
  expansion_differences(v, d, 2);
  heads_of(d, h);
  Accumulator<4> det;
  orient2d_eval(h, det);
  if (!any_tail(d)) return det.sign();
  const double permanent = std::fabs(head_value(h[0]) * head_value(h[3])) +
                           std::fabs(head_value(h[1]) * head_value(h[2]));
  if (heads_decide(det, permanent, 2)) return det.sign();
  double t[4];
  for (int i = 0; i < 4; ++i) t[i] = tail_value(d[i]);
  const double acx = head_value(h[0]), acy = head_value(h[1]);
  const double bcx = head_value(h[2]), bcy = head_value(h[3]);
  const double first = (t[0] * bcy + acx * t[3]) - (t[1] * bcx + acy * t[2]);  // depth 3
  int sign = 0;
  if (first_order_decides(det, first, permanent, 2, 3, sign)) return sign;
  return orient2d_full(d);
}

int incircle_expansion(const double* v) {
  Diff d[6], h[6];
  expansion_differences(v, d, 2);
  heads_of(d, h);
  Accumulator<96> det;
  incircle_eval<4>(h, det);
  if (!any_tail(d)) return det.sign();
  double x[6];
  for (int i = 0; i < 6; ++i) x[i] = head_value(h[i]);
  const double alift = x[0] * x[0] + x[1] * x[1];
  const double blift = x[2] * x[2] + x[3] * x[3];
  const double clift = x[4] * x[4] + x[5] * x[5];
  const double permanent = (std::fabs(x[2] * x[5]) + std::fabs(x[4] * x[3])) * alift +
                           (std::fabs(x[4] * x[1]) + std::fabs(x[0] * x[5])) * blift +
                           (std::fabs(x[0] * x[3]) + std::fabs(x[2] * x[1])) * clift;
  if (heads_decide(det, permanent, 4)) return det.sign();
  double t[6];
  for (int i = 0; i < 6; ++i) t[i] = tail_value(d[i]);
  // d(lift_p minor_p) = dlift_p minor_p + lift_p dminor_p; depth 7.
  const double bc = x[2] * x[5] - x[4] * x[3], ca = x[4] * x[1] - x[0] * x[5];
  const double ab = x[0] * x[3] - x[2] * x[1];
  const double dbc = (t[2] * x[5] + x[2] * t[5]) - (t[4] * x[3] + x[4] * t[3]);
  const double dca = (t[4] * x[1] + x[4] * t[1]) - (t[0] * x[5] + x[0] * t[5]);
  const double dab = (t[0] * x[3] + x[0] * t[3]) - (t[2] * x[1] + x[2] * t[1]);
  const double dalift = 2.0 * (x[0] * t[0] + x[1] * t[1]);
  const double dblift = 2.0 * (x[2] * t[2] + x[3] * t[3]);
  const double dclift = 2.0 * (x[4] * t[4] + x[5] * t[5]);
  const double first = ((dalift * bc + alift * dbc) + (dblift * ca + blift * dca)) +
                       (dclift * ab + clift * dab);
  int sign = 0;
  if (first_order_decides(det, first, permanent, 4, 8, sign)) return sign;
  return incircle_full(d);
}

int orient3d_expansion(const double* v) {
  Diff d[9], h[9];
  expansion_differences(v, d, 3);
  heads_of(d, h);
  Accumulator<24> det;
  orient3d_eval<4>(h, det);
  if (!any_tail(d)) return -det.sign();
  double x[9];
  for (int i = 0; i < 9; ++i) x[i] = head_value(h[i]);
  const double permanent = (std::fabs(x[3] * x[7]) + std::fabs(x[6] * x[4])) * std::fabs(x[2]) +
                           (std::fabs(x[6] * x[1]) + std::fabs(x[0] * x[7])) * std::fabs(x[5]) +
                           (std::fabs(x[0] * x[4]) + std::fabs(x[3] * x[1])) * std::fabs(x[8]);
  if (heads_decide(det, permanent, 3)) return -det.sign();
  double t[9];
  for (int i = 0; i < 9; ++i) t[i] = tail_value(d[i]);
  // d(z_p minor_p) = dz_p minor_p + z_p dminor_p; depth 7.
  const double bc = x[3] * x[7] - x[6] * x[4], ca = x[6] * x[1] - x[0] * x[7];
  const double ab = x[0] * x[4] - x[3] * x[1];
  const double dbc = (t[3] * x[7] + x[3] * t[7]) - (t[6] * x[4] + x[6] * t[4]);
  const double dca = (t[6] * x[1] + x[6] * t[1]) - (t[0] * x[7] + x[0] * t[7]);
  const double dab = (t[0] * x[4] + x[0] * t[4]) - (t[3] * x[1] + x[3] * t[1]);
  const double first = ((t[2] * bc + x[2] * dbc) + (t[5] * ca + x[5] * dca)) + (t[8] * ab + x[8] * dab);
  int sign = 0;
  if (first_order_decides(det, first, permanent, 3, 8, sign)) return -sign;
  return orient3d_full(d);
}

int insphere_expansion(const double* v) {
  Diff d[12], h[12];
  expansion_differences(v, d, 3);
  heads_of(d, h);
  Accumulator<1152> det;
  insphere_eval<4, 24, 6>(h, det);
  if (!any_tail(d)) return det.sign();
  double x[12];
  for (int i = 0; i < 12; ++i) x[i] = head_value(h[i]);
  // |X_p Y_q| + |X_q Y_p| for the six pairs, and the lifts.
  const auto pair = [&](int p, int q) {
    return std::fabs(x[3 * p] * x[3 * q + 1]) + std::fabs(x[3 * q] * x[3 * p + 1]);
  };
  const auto z = [&](int p) { return std::fabs(x[3 * p + 2]); };
  const auto lift = [&](int p) {
    return x[3 * p] * x[3 * p] + x[3 * p + 1] * x[3 * p + 1] + x[3 * p + 2] * x[3 * p + 2];
  };
  const double ab = pair(0, 1), bc = pair(1, 2), cd = pair(2, 3);
  const double da = pair(3, 0), ac = pair(0, 2), bd = pair(1, 3);
  const double permanent = (cd * z(1) + bd * z(2) + bc * z(3)) * lift(0) +
                           (da * z(2) + ac * z(3) + cd * z(0)) * lift(1) +
                           (ab * z(3) + bd * z(0) + da * z(1)) * lift(2) +
                           (bc * z(0) + ac * z(1) + ab * z(2)) * lift(3);
  if (heads_decide(det, permanent, 5)) return det.sign();
  double t[12];
  for (int i = 0; i < 12; ++i) t[i] = tail_value(d[i]);
  // Heads minors and their first-order variations; the expression has depth 12.
  const auto minor2 = [&](int p, int q) { return x[3 * p] * x[3 * q + 1] - x[3 * q] * x[3 * p + 1]; };
  const auto dminor2 = [&](int p, int q) {
    return (t[3 * p] * x[3 * q + 1] + x[3 * p] * t[3 * q + 1]) -
           (t[3 * q] * x[3 * p + 1] + x[3 * q] * t[3 * p + 1]);
  };
  const double hab = minor2(0, 1), hbc = minor2(1, 2), hcd = minor2(2, 3);
  const double hda = minor2(3, 0), hac = minor2(0, 2), hbd = minor2(1, 3);
  const double tab = dminor2(0, 1), tbc = dminor2(1, 2), tcd = dminor2(2, 3);
  const double tda = dminor2(3, 0), tac = dminor2(0, 2), tbd = dminor2(1, 3);
  const auto zh = [&](int p) { return x[3 * p + 2]; };
  const auto zt = [&](int p) { return t[3 * p + 2]; };
  // bcd, cda, dab, abc with signs +-+, +++, +++, +-+ on their three terms
  const double m[4] = {zh(1) * hcd - zh(2) * hbd + zh(3) * hbc, zh(2) * hda + zh(3) * hac + zh(0) * hcd,
                       zh(3) * hab + zh(0) * hbd + zh(1) * hda, zh(0) * hbc - zh(1) * hac + zh(2) * hab};
  const double dm[4] = {
      ((zt(1) * hcd + zh(1) * tcd) - (zt(2) * hbd + zh(2) * tbd)) + (zt(3) * hbc + zh(3) * tbc),
      ((zt(2) * hda + zh(2) * tda) + (zt(3) * hac + zh(3) * tac)) + (zt(0) * hcd + zh(0) * tcd),
      ((zt(3) * hab + zh(3) * tab) + (zt(0) * hbd + zh(0) * tbd)) + (zt(1) * hda + zh(1) * tda),
      ((zt(0) * hbc + zh(0) * tbc) - (zt(1) * hac + zh(1) * tac)) + (zt(2) * hab + zh(2) * tab)};
  double term[4];
  for (int p = 0; p < 4; ++p) {
    const double dlift = 2.0 * ((x[3 * p] * t[3 * p] + x[3 * p + 1] * t[3 * p + 1]) + x[3 * p + 2] * t[3 * p + 2]);
    term[p] = dlift * m[p] + lift(p) * dm[p];
  }
  const double first = (term[0] - term[1]) + (term[2] - term[3]);
  int sign = 0;
  if (first_order_decides(det, first, permanent, 5, 13, sign)) return sign;
  return insphere_full(d, v);
}

// The coordinates of the points, one after the other.
template <int kDim, int kPoints>
std::array<double, kDim * kPoints> gather(const double* const (&points)[kPoints]) {
  std::array<double, kDim * kPoints> v;
  for (int i = 0; i < kPoints; ++i) std::copy(points[i], points[i] + kDim, v.begin() + kDim * i);
  return v;
}

template <int kDim, int kPoints>
int exact_sign(const double* const (&points)[kPoints], Window window, const char* predicate,
               int (*expansion)(const double*), int (*multiprecision)(const double*)) {
  auto v = gather<kDim>(points);
  switch (prepare(v.data(), kDim * kPoints, window, predicate)) {
    case Route::kAllZero: return 0;
    case Route::kExpansion: return expansion(v.data());
    case Route::kMultiprecision: break;
  }
  return multiprecision(v.data());
}

}  // namespace

// ---------------------------------------------------------------------------------------------
int orient2d_exact(const double* a, const double* b, const double* c) {
  return exact_sign<2>({a, b, c}, kOrient2dWindow, "orient2d", orient2d_expansion, orient2d_gmp);
}
int incircle_exact(const double* a, const double* b, const double* c, const double* d) {
  return exact_sign<2>({a, b, c, d}, kIncircleWindow, "incircle", incircle_expansion, incircle_gmp);
}
int orient3d_exact(const double* a, const double* b, const double* c, const double* d) {
  return exact_sign<3>({a, b, c, d}, kOrient3dWindow, "orient3d", orient3d_expansion, orient3d_gmp);
}
int insphere_exact(const double* a, const double* b, const double* c, const double* d,
                   const double* e) {
  return exact_sign<3>({a, b, c, d, e}, kInsphereWindow, "insphere", insphere_expansion,
                       insphere_gmp);
}

int orient2d_multiprecision(const double* a, const double* b, const double* c) {
  return orient2d_gmp(gather<2>({a, b, c}).data());
}
int incircle_multiprecision(const double* a, const double* b, const double* c, const double* d) {
  return incircle_gmp(gather<2>({a, b, c, d}).data());
}
int orient3d_multiprecision(const double* a, const double* b, const double* c, const double* d) {
  return orient3d_gmp(gather<3>({a, b, c, d}).data());
}
int insphere_multiprecision(const double* a, const double* b, const double* c, const double* d,
                            const double* e) {
  return insphere_gmp(gather<3>({a, b, c, d, e}).data());
}

}  // namespace rebay::predicates_detail
