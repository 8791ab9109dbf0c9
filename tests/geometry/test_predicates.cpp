// The robust predicates against an independent exact evaluation in rational arithmetic
// (boost::multiprecision::cpp_rational; predicates.cpp uses expansions and GMP). The reference
// translates to the first point (predicates.cpp uses the last one) and expands by rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <boost/multiprecision/cpp_int.hpp>

#include "core/error.hpp"
#include "geometry/predicates.hpp"

namespace rebay {
namespace {

using Rational = boost::multiprecision::cpp_rational;
using Integer = boost::multiprecision::cpp_int;
using P2 = std::array<double, 2>;
using P3 = std::array<double, 3>;
namespace pd = predicates_detail;

// ---- the reference --------------------------------------------------------------------------
Rational exact(double x) {  // x = m 2^e with an integer m of at most 53 bits
  if (x == 0.0) return Rational(0);
  int e = 0;
  const double m = std::frexp(x, &e);
  const auto mi = static_cast<std::int64_t>(std::ldexp(m, 53));
  e -= 53;
  Rational r{Integer(mi)};
  if (e > 0) r *= Rational(Integer(1) << e);
  if (e < 0) r /= Rational(Integer(1) << -e);
  return r;
}

int sign_of(const Rational& r) { return r > 0 ? 1 : (r < 0 ? -1 : 0); }

template <std::size_t D>
std::array<Rational, D> minus(const std::array<double, D>& p, const std::array<double, D>& q) {
  std::array<Rational, D> r;
  for (std::size_t i = 0; i < D; ++i) r[i] = exact(p[i]) - exact(q[i]);
  return r;
}

Rational det3(const Rational (&m)[3][3]) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// Laplace expansion by the 2x2 minors of the first two rows and of the last two rows.
Rational det4(const Rational (&m)[4][4]) {
  const auto minor = [&](int r, int j, int k) { return m[r][j] * m[r + 1][k] - m[r][k] * m[r + 1][j]; };
  return minor(0, 0, 1) * minor(2, 2, 3) - minor(0, 0, 2) * minor(2, 1, 3) +
         minor(0, 0, 3) * minor(2, 1, 2) + minor(0, 1, 2) * minor(2, 0, 3) -
         minor(0, 1, 3) * minor(2, 0, 2) + minor(0, 2, 3) * minor(2, 0, 1);
}

int ref_orient2d(const P2& a, const P2& b, const P2& c) {
  const auto u = minus(b, a), v = minus(c, a);
  return sign_of(u[0] * v[1] - u[1] * v[0]);
}

// The lifted 4x4 determinant [x, y, x^2 + y^2, 1] of a, b, c, d equals minus the 3x3 determinant
// of the rows (p - a, |p - a|^2), p = b, c, d; it is positive when d is inside the CCW circle abc.
int ref_incircle(const P2& a, const P2& b, const P2& c, const P2& d) {
  Rational m[3][3];
  const P2* p[3] = {&b, &c, &d};
  for (int r = 0; r < 3; ++r) {
    const auto u = minus(*p[r], a);
    m[r][0] = u[0];
    m[r][1] = u[1];
    m[r][2] = u[0] * u[0] + u[1] * u[1];
  }
  return -sign_of(det3(m));
}

int ref_orient3d(const P3& a, const P3& b, const P3& c, const P3& d) {
  Rational m[3][3];
  const P3* p[3] = {&b, &c, &d};
  for (int r = 0; r < 3; ++r) {
    const auto u = minus(*p[r], a);
    for (int k = 0; k < 3; ++k) m[r][k] = u[k];
  }
  return sign_of(det3(m));
}

// Likewise minus the 4x4 determinant of the rows (p - a, |p - a|^2), p = b, c, d, e.
int ref_insphere(const P3& a, const P3& b, const P3& c, const P3& d, const P3& e) {
  Rational m[4][4];
  const P3* p[4] = {&b, &c, &d, &e};
  for (int r = 0; r < 4; ++r) {
    const auto u = minus(*p[r], a);
    for (int k = 0; k < 3; ++k) m[r][k] = u[k];
    m[r][3] = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  }
  return -sign_of(det4(m));
}

// ---- the predicates under test, on arrays ---------------------------------------------------
int o2(const P2& a, const P2& b, const P2& c) { return orient2d(a.data(), b.data(), c.data()); }
int ic(const P2& a, const P2& b, const P2& c, const P2& d) {
  return incircle(a.data(), b.data(), c.data(), d.data());
}
int o3(const P3& a, const P3& b, const P3& c, const P3& d) {
  return orient3d(a.data(), b.data(), c.data(), d.data());
}
int is(const P3& a, const P3& b, const P3& c, const P3& d, const P3& e) {
  return insphere(a.data(), b.data(), c.data(), d.data(), e.data());
}

template <std::size_t D>
std::string hex(const std::array<double, D>& p) {
  std::string s = "(";
  for (std::size_t i = 0; i < D; ++i) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%a", p[i]);
    s += (i ? ", " : "") + std::string(buf);
  }
  return s + ")";
}

template <class... Ps>
std::string describe(const char* name, const Ps&... ps) {
  std::string s = name;
  s += "[";
  ((s += hex(ps) + " "), ...);
  return s + "]";
}

// Compares every predicate call with the reference; reports the first few mismatches.
class Checker {
 public:
  int checked = 0, failures = 0, zeros = 0;

  void check(const char* what, int got, int want, const std::string& args) {
    ++checked;
    zeros += want == 0;
    if (got == want) return;
    if (failures++ < 8) ADD_FAILURE() << what << " " << args << ": got " << got << ", exact " << want;
  }
  void orient2d_case(const P2& a, const P2& b, const P2& c) {
    check("orient2d", o2(a, b, c), ref_orient2d(a, b, c), describe("", a, b, c));
  }
  void incircle_case(const P2& a, const P2& b, const P2& c, const P2& d) {
    check("incircle", ic(a, b, c, d), ref_incircle(a, b, c, d), describe("", a, b, c, d));
  }
  void orient3d_case(const P3& a, const P3& b, const P3& c, const P3& d) {
    check("orient3d", o3(a, b, c, d), ref_orient3d(a, b, c, d), describe("", a, b, c, d));
  }
  void insphere_case(const P3& a, const P3& b, const P3& c, const P3& d, const P3& e) {
    check("insphere", is(a, b, c, d, e), ref_insphere(a, b, c, d, e), describe("", a, b, c, d, e));
  }
};

// ---- input generators ------------------------------------------------------------------------
class Random {
 public:
  explicit Random(std::uint64_t seed) : gen_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen_); }
  // +-(1 + u) 2^k, k in [kmin, kmax]: many different exponents
  double wide(int kmin, int kmax) {
    const double v = std::ldexp(1.0 + uniform(0.0, 1.0), integer(kmin, kmax));
    return integer(0, 1) ? v : -v;
  }
  P2 p2(double lo = -1.0, double hi = 1.0) { return {uniform(lo, hi), uniform(lo, hi)}; }
  P3 p3(double lo = -1.0, double hi = 1.0) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
  std::mt19937_64& gen() { return gen_; }

 private:
  std::mt19937_64 gen_;
};

double ulps(double x, int k) {  // x moved by k ulps
  for (; k > 0; --k) x = std::nextafter(x, HUGE_VAL);
  for (; k < 0; ++k) x = std::nextafter(x, -HUGE_VAL);
  return x;
}

template <std::size_t D>
std::array<double, D> scaled(const std::array<double, D>& p, double s) {
  std::array<double, D> q;
  for (std::size_t i = 0; i < D; ++i) q[i] = p[i] * s;
  return q;
}

// Near-degenerate configurations: the last point is put on the line / circle / plane / sphere of
// the others in floating point, so the exact determinant is tiny, zero or of either sign.
struct Near2 {
  P2 a, b, c;
};
Near2 near_collinear(Random& rng) {
  const P2 a = rng.p2(), b = rng.p2();
  const double t = rng.uniform(-2.0, 3.0);
  return {a, b, {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])}};
}
P2 on_circle(Random& rng, const P2& center, double r) {
  const double phi = rng.uniform(0.0, 6.283185307179586);
  return {center[0] + r * std::cos(phi), center[1] + r * std::sin(phi)};
}
P3 on_sphere(Random& rng, const P3& center, double r) {
  P3 u;
  double n2 = 0.0;
  do {
    u = rng.p3();
    n2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  } while (n2 < 0.01 || n2 > 1.0);
  const double s = r / std::sqrt(n2);
  return {center[0] + s * u[0], center[1] + s * u[1], center[2] + s * u[2]};
}

std::vector<P2> lattice_circle(int r2) {  // integer points with x^2 + y^2 = r2
  std::vector<P2> pts;
  for (int x = -r2; x <= r2; ++x)
    for (int y = -r2; y <= r2; ++y)
      if (x * x + y * y == r2) pts.push_back({double(x), double(y)});
  return pts;
}

std::vector<P3> lattice_sphere(int r2) {
  std::vector<P3> pts;
  const int r = static_cast<int>(std::sqrt(double(r2))) + 1;
  for (int x = -r; x <= r; ++x)
    for (int y = -r; y <= r; ++y)
      for (int z = -r; z <= r; ++z)
        if (x * x + y * y + z * z == r2) pts.push_back({double(x), double(y), double(z)});
  return pts;
}

template <class T>
std::array<T, 5> pick(Random& rng, const std::vector<T>& pts, int count) {  // distinct points
  std::array<T, 5> out{};
  std::vector<int> idx(pts.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  for (int k = 0; k < count; ++k) {
    std::swap(idx[k], idx[rng.integer(k, static_cast<int>(idx.size()) - 1)]);
    out[k] = pts[idx[k]];
  }
  return out;
}

// ---- tests -----------------------------------------------------------------------------------

TEST(Predicates, Conventions) {
  const Vec2 o(0, 0), x(1, 0), y(0, 1);
  EXPECT_EQ(orient2d(o, x, y), 1);
  EXPECT_EQ(orient2d(o, y, x), -1);
  EXPECT_EQ(orient2d(o, x, Vec2(2, 0)), 0);
  EXPECT_EQ(incircle(o, x, y, Vec2(0.25, 0.25)), 1);  // inside the CCW circle
  EXPECT_EQ(incircle(o, x, y, Vec2(2, 2)), -1);
  EXPECT_EQ(incircle(o, x, y, Vec2(1, 1)), 0);  // the fourth corner of the square
  EXPECT_EQ(incircle(o, y, x, Vec2(0.25, 0.25)), -1);  // clockwise: flipped
  const Vec3 O(0, 0, 0), X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
  EXPECT_EQ(orient3d(O, X, Y, Z), 1);  // det[X - O, Y - O, Z - O] = 1
  EXPECT_EQ(orient3d(O, Y, X, Z), -1);
  EXPECT_EQ(orient3d(O, X, Y, Vec3(3, -2, 0)), 0);
  EXPECT_EQ(insphere(O, X, Y, Z, Vec3(0.25, 0.25, 0.25)), 1);
  EXPECT_EQ(insphere(O, X, Y, Z, Vec3(2, 2, 2)), -1);
  EXPECT_EQ(insphere(O, X, Y, Z, Vec3(1, 1, 1)), 0);  // a corner of the cube: on the sphere
  EXPECT_EQ(insphere(O, Y, X, Z, Vec3(0.25, 0.25, 0.25)), -1);  // negative tetrahedron: flipped
  // The reference encodes the same conventions.
  EXPECT_EQ(ref_incircle({0, 0}, {1, 0}, {0, 1}, {0.25, 0.25}), 1);
  EXPECT_EQ(ref_orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}), 1);
  EXPECT_EQ(ref_insphere({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.25, 0.25, 0.25}), 1);
  // All points equal, and all at the origin.
  EXPECT_EQ(orient2d(x, x, x), 0);
  EXPECT_EQ(incircle(o, o, o, o), 0);
  EXPECT_EQ(orient3d(O, O, O, O), 0);
  EXPECT_EQ(insphere(Z, Z, Z, Z, Z), 0);
}

TEST(Predicates, NonFiniteInputThrows) {
  const double inf = HUGE_VAL, nan = std::nan("");
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0}, d[3] = {0, 0, 1};
  const double bad[3] = {inf, 0, 0}, worse[3] = {0, nan, 0};
  EXPECT_THROW(orient2d(a, b, bad), Error);
  EXPECT_THROW(orient2d(a, worse, c), Error);
  EXPECT_THROW(incircle(a, b, c, worse), Error);
  EXPECT_THROW(orient3d(bad, b, c, d), Error);
  EXPECT_THROW(insphere(a, b, c, d, worse), Error);
}

TEST(Predicates, RandomInputsMatchReference) {
  Random rng(1);
  Checker check;
  for (int i = 0; i < 1500; ++i) {
    check.orient2d_case(rng.p2(), rng.p2(), rng.p2());
    check.incircle_case(rng.p2(), rng.p2(), rng.p2(), rng.p2());
    check.orient3d_case(rng.p3(), rng.p3(), rng.p3(), rng.p3());
    check.insphere_case(rng.p3(), rng.p3(), rng.p3(), rng.p3(), rng.p3());
  }
  // Coordinates with many different exponents.
  const auto w2 = [&] { return P2{rng.wide(-60, 60), rng.wide(-60, 60)}; };
  const auto w3 = [&] { return P3{rng.wide(-60, 60), rng.wide(-60, 60), rng.wide(-60, 60)}; };
  for (int i = 0; i < 1000; ++i) {
    check.orient2d_case(w2(), w2(), w2());
    check.incircle_case(w2(), w2(), w2(), w2());
    check.orient3d_case(w3(), w3(), w3(), w3());
    check.insphere_case(w3(), w3(), w3(), w3(), w3());
  }
  // Small integers: many exact zeros and repeated points.
  const auto i2 = [&] { return P2{double(rng.integer(-3, 3)), double(rng.integer(-3, 3))}; };
  const auto i3 = [&] {
    return P3{double(rng.integer(-2, 2)), double(rng.integer(-2, 2)), double(rng.integer(-2, 2))};
  };
  for (int i = 0; i < 1000; ++i) {
    check.orient2d_case(i2(), i2(), i2());
    check.incircle_case(i2(), i2(), i2(), i2());
    check.orient3d_case(i3(), i3(), i3(), i3());
    check.insphere_case(i3(), i3(), i3(), i3(), i3());
  }
  EXPECT_EQ(check.failures, 0) << "of " << check.checked;
  EXPECT_GT(check.zeros, 300);  // the integer cases hit the degenerate answers
}

TEST(Predicates, InlineFilterAgreesWithExactPath) {
  Random rng(2);
  int mismatches = 0;
  for (int i = 0; i < 100000; ++i) {
    const P3 a = rng.p3(), b = rng.p3(), c = rng.p3(), d = rng.p3(), e = rng.p3();
    mismatches += orient2d(a.data(), b.data(), c.data()) != pd::orient2d_exact(a.data(), b.data(), c.data());
    mismatches += incircle(a.data(), b.data(), c.data(), d.data()) !=
                  pd::incircle_exact(a.data(), b.data(), c.data(), d.data());
    mismatches += orient3d(a.data(), b.data(), c.data(), d.data()) !=
                  pd::orient3d_exact(a.data(), b.data(), c.data(), d.data());
    mismatches += insphere(a.data(), b.data(), c.data(), d.data(), e.data()) !=
                  pd::insphere_exact(a.data(), b.data(), c.data(), d.data(), e.data());
    if (i % 20 == 0) {  // and the multiprecision path alone
      mismatches += orient2d(a.data(), b.data(), c.data()) !=
                    pd::orient2d_multiprecision(a.data(), b.data(), c.data());
      mismatches += incircle(a.data(), b.data(), c.data(), d.data()) !=
                    pd::incircle_multiprecision(a.data(), b.data(), c.data(), d.data());
      mismatches += orient3d(a.data(), b.data(), c.data(), d.data()) !=
                    pd::orient3d_multiprecision(a.data(), b.data(), c.data(), d.data());
      mismatches += insphere(a.data(), b.data(), c.data(), d.data(), e.data()) !=
                    pd::insphere_multiprecision(a.data(), b.data(), c.data(), d.data(), e.data());
    }
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(Predicates, CollinearAndCoplanarPointsPerturbedByUlps) {
  Random rng(3);
  Checker check;
  for (int i = 0; i < 300; ++i) {
    const Near2 n = near_collinear(rng);
    for (int dx = -2; dx <= 2; ++dx)
      for (int dy = -2; dy <= 2; ++dy) check.orient2d_case(n.a, n.b, {ulps(n.c[0], dx), ulps(n.c[1], dy)});
  }
  // Exactly collinear points (multiples of one vector), one ulp off in each direction.
  for (int i = 0; i < 200; ++i) {
    const double u = rng.uniform(0.1, 1.0), v = rng.uniform(0.1, 1.0);
    const P2 a{0.0, 0.0}, b{u, v}, c{4 * u, 4 * v};  // exact
    EXPECT_EQ(o2(a, b, c), 0);
    for (int k : {-1, 1}) {
      check.orient2d_case(a, b, {ulps(c[0], k), c[1]});
      check.orient2d_case(a, b, {c[0], ulps(c[1], k)});
      EXPECT_EQ(o2(a, b, {c[0], ulps(c[1], k)}), k);  // above the line is counter-clockwise
    }
  }
  for (int i = 0; i < 150; ++i) {
    const P3 a = rng.p3(), b = rng.p3(), c = rng.p3();
    const double s = rng.uniform(-1.0, 2.0), t = rng.uniform(-1.0, 2.0);
    P3 d;
    for (int k = 0; k < 3; ++k) d[k] = a[k] + s * (b[k] - a[k]) + t * (c[k] - a[k]);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          check.orient3d_case(a, b, c, {ulps(d[0], dx), ulps(d[1], dy), ulps(d[2], dz)});
  }
  EXPECT_EQ(check.failures, 0) << "of " << check.checked;
}

TEST(Predicates, CocircularAndCosphericalPointsPerturbedByUlps) {
  Random rng(4);
  Checker check;
  for (int i = 0; i < 300; ++i) {
    const P2 center = rng.p2(), a = on_circle(rng, center, 0.5), b = on_circle(rng, center, 0.5);
    const P2 c = on_circle(rng, center, 0.5), d = on_circle(rng, center, 0.5);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) check.incircle_case(a, b, c, {ulps(d[0], dx), ulps(d[1], dy)});
  }
  for (int i = 0; i < 100; ++i) {
    const P3 center = rng.p3();
    const double r = rng.uniform(0.1, 2.0);
    const P3 a = on_sphere(rng, center, r), b = on_sphere(rng, center, r), c = on_sphere(rng, center, r);
    const P3 d = on_sphere(rng, center, r), e = on_sphere(rng, center, r);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          check.insphere_case(a, b, c, d, {ulps(e[0], dx), ulps(e[1], dy), ulps(e[2], dz)});
  }
  EXPECT_EQ(check.failures, 0) << "of " << check.checked;
}

TEST(Predicates, LatticePointsOnCirclesAndSpheresAreExactlyDegenerate) {
  Random rng(5);
  Checker check;
  int zeros = 0, calls = 0;
  // Integer points on circles (5525 = 5^2 * 13 * 17 has 48 of them) and spheres (radius 5, 13).
  for (int r2 : {25, 65, 5525}) {
    const auto pts = lattice_circle(r2);
    ASSERT_GE(pts.size(), 12u);
    for (int i = 0; i < 400; ++i) {
      auto p = pick(rng, pts, 4);
      for (double scale : {1.0, 0x1p-1000, 0x1p-520, 0x1p-60, 0x1p+200, 0x1p+900}) {
        for (const P2 shift : {P2{0.0, 0.0}, P2{1048576.5, -3.0e5}}) {
          std::array<P2, 4> q;
          for (int k = 0; k < 4; ++k) q[k] = scaled(P2{p[k][0] + shift[0], p[k][1] + shift[1]}, scale);
          zeros += ic(q[0], q[1], q[2], q[3]) == 0;
          ++calls;
        }
      }
      check.incircle_case(p[0], p[1], p[2], p[3]);
    }
  }
  for (int r2 : {25, 169}) {
    const auto pts = lattice_sphere(r2);
    ASSERT_GE(pts.size(), 30u);
    for (int i = 0; i < 300; ++i) {
      auto p = pick(rng, pts, 5);
      for (double scale : {1.0, 0x1p-1000, 0x1p-60, 0x1p+150, 0x1p+900}) {
        for (const P3 shift : {P3{0.0, 0.0, 0.0}, P3{-7.25, 1048576.0, 3.0}}) {
          std::array<P3, 5> q;
          for (int k = 0; k < 5; ++k)
            q[k] = scaled(P3{p[k][0] + shift[0], p[k][1] + shift[1], p[k][2] + shift[2]}, scale);
          zeros += is(q[0], q[1], q[2], q[3], q[4]) == 0;
          ++calls;
        }
      }
      check.insphere_case(p[0], p[1], p[2], p[3], p[4]);
    }
  }
  // Regular grids: every rectangle's corners are cocircular; points of a lattice plane coplanar.
  for (int i = 0; i < 500; ++i) {
    const double x0 = rng.integer(-50, 50), x1 = rng.integer(-50, 50);
    const double y0 = rng.integer(-50, 50), y1 = rng.integer(-50, 50);
    zeros += ic({x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}) == 0;
    zeros += ic({x0 * 0.125, y0 * 0.125}, {x1 * 0.125, y0 * 0.125}, {x1 * 0.125, y1 * 0.125},
                {x0 * 0.125, y1 * 0.125}) == 0;
    P3 q[4];
    for (P3& p : q) {  // x + 2y - 3z = 7
      const double y = rng.integer(-40, 40), z = rng.integer(-40, 40);
      p = {7 - 2 * y + 3 * z, y, z};
    }
    zeros += o3(q[0], q[1], q[2], q[3]) == 0;
    zeros += o2({x0, y0}, {x0 + 3 * x1, y0 + 3 * y1}, {x0 - 5 * x1, y0 - 5 * y1}) == 0;
    calls += 4;
  }
  EXPECT_EQ(zeros, calls);
  EXPECT_EQ(check.failures, 0) << "of " << check.checked;
  EXPECT_EQ(check.zeros, check.checked);  // the reference agrees that they are degenerate
}

// Scaling by powers of ten rounds every coordinate: degenerate inputs become near-degenerate.
TEST(Predicates, PowersOfTenScaling) {
  Random rng(6);
  Checker check;
  const auto circle = lattice_circle(65);
  const auto sphere = lattice_sphere(25);
  for (int e = -150; e <= 150; e += 5) {
    const double s = std::pow(10.0, e);
    for (int i = 0; i < 6; ++i) {
      const Near2 n = near_collinear(rng);
      check.orient2d_case(scaled(n.a, s), scaled(n.b, s), scaled(n.c, s));
      const auto c = pick(rng, circle, 4);
      check.incircle_case(scaled(c[0], s), scaled(c[1], s), scaled(c[2], s), scaled(c[3], s));
      check.incircle_case(scaled(rng.p2(), s), scaled(rng.p2(), s), scaled(rng.p2(), s), scaled(rng.p2(), s));
      const auto p = pick(rng, sphere, 5);
      check.orient3d_case(scaled(p[0], s), scaled(p[1], s), scaled(p[2], s), scaled(p[3], s));
      check.insphere_case(scaled(p[0], s), scaled(p[1], s), scaled(p[2], s), scaled(p[3], s),
                          scaled(p[4], s));
      check.insphere_case(scaled(rng.p3(), s), scaled(rng.p3(), s), scaled(rng.p3(), s),
                          scaled(rng.p3(), s), scaled(rng.p3(), s));
    }
  }
  EXPECT_EQ(check.failures, 0) << "of " << check.checked;
}

TEST(Predicates, ExtremeAndMixedMagnitudes) {
  Random rng(7);
  Checker check;
  const auto circle = lattice_circle(25);
  const auto sphere = lattice_sphere(169);
  // Near 1e-300 and 1e300 (and beyond, into the subnormals), exactly and inexactly scaled.
  for (double s : {1e-300, 0x1p-1000, 1e-310, 0x1p-1060, 1e300, 0x1p+1000, 1.7e308 / 16}) {
    for (int i = 0; i < 10; ++i) {
      const Near2 n = near_collinear(rng);
      check.orient2d_case(scaled(n.a, s), scaled(n.b, s), scaled(n.c, s));
      const auto c = pick(rng, circle, 4);
      check.incircle_case(scaled(c[0], s), scaled(c[1], s), scaled(c[2], s), scaled(c[3], s));
      const auto p = pick(rng, sphere, 5);
      check.orient3d_case(scaled(p[0], s), scaled(p[1], s), scaled(p[2], s), scaled(p[3], s));
      check.insphere_case(scaled(p[0], s), scaled(p[1], s), scaled(p[2], s), scaled(p[3], s),
                          scaled(p[4], s));
      check.insphere_case(scaled(rng.p3(), s), scaled(rng.p3(), s), scaled(rng.p3(), s),
                          scaled(rng.p3(), s), scaled(rng.p3(), s));
    }
  }
  // Each coordinate of its own magnitude, 1e-300 to 1e300 (and zeros).
  const double mags[] = {0.0, 1e-300, 1e-200, 1e-150, 1e-50, 1.0, 1e50, 1e150, 1e200, 1e300};
  const auto m = [&] { return mags[rng.integer(0, 9)] * rng.uniform(-1.0, 1.0); };
  for (int i = 0; i < 80; ++i) {
    check.orient2d_case({m(), m()}, {m(), m()}, {m(), m()});
    check.incircle_case({m(), m()}, {m(), m()}, {m(), m()}, {m(), m()});
    check.orient3d_case({m(), m(), m()}, {m(), m(), m()}, {m(), m(), m()}, {m(), m(), m()});
    check.insphere_case({m(), m(), m()}, {m(), m(), m()}, {m(), m(), m()}, {m(), m(), m()},
                        {m(), m(), m()});
  }
  // Exactly degenerate with mixed magnitudes: collinear, rectangle corners, a box's corners.
  const double t = 1e-300, u = 1e300;
  EXPECT_EQ(o2({0, 0}, {t, t}, {u, u}), 0);
  EXPECT_EQ(o2({t, 0}, {u, 0}, {3, 0}), 0);
  EXPECT_EQ(ic({t, -1e-200}, {u, -1e-200}, {u, 3}, {t, 3}), 0);
  EXPECT_EQ(o3({t, 0, 0}, {0, u, 0}, {5, 7, 0}, {-1e-200, 1e100, 0}), 0);
  EXPECT_EQ(is({t, 0, 0}, {u, 0, 0}, {t, 1, 0}, {t, 0, 1e-150}, {u, 1, 1e-150}), 0);
  check.orient2d_case({0, 0}, {t, t}, {u, std::nextafter(u, 0.0)});
  check.incircle_case({t, -1e-200}, {u, -1e-200}, {u, 3}, {t, std::nextafter(3.0, 4.0)});
  check.insphere_case({t, 0, 0}, {u, 0, 0}, {t, 1, 0}, {t, 0, 1e-150}, {u, 1, 2e-150});
  EXPECT_EQ(check.failures, 0) << "of " << check.checked;
}

// A perturbation t of a point on the line / circle / plane / sphere through points of size B,
// swept over exponents so that both the expansion window and its multiprecision fallback are hit.
// The expected sign is known in closed form.
TEST(Predicates, TinyPerturbationsOfHugeConfigurations) {
  Checker check;
  int tested = 0;
  for (int i : {-1060, -900, -640, -400, -200, -30, 0, 30, 200, 400, 640, 900, 1010}) {
    for (double mult : {1.0, 3.0}) {
      const double B = std::ldexp(mult, i);
      for (int j = -1074; j <= i; j += 7) {
        for (double sgn : {1.0, -1.0}) {
          const double t = sgn * std::ldexp(j > -1022 ? 1.0 + 0x1p-30 : 1.0, j);
          // (-B, 0), (B, 0), (0, t): det = 2 B t.
          EXPECT_EQ(o2({-B, 0}, {B, 0}, {0, t}), sgn) << B << " " << t;
          // Circle with centre (B, 0) through the origin; (t, 0) is inside iff t > 0.
          EXPECT_EQ(ic({2 * B, 0}, {B, B}, {B, -B}, {t, 0}), sgn) << B << " " << t;
          // Plane z = 0 and a point at height t.
          EXPECT_EQ(o3({B, 0, 0}, {0, B, 0}, {-B, -B, 0}, {0, 0, t}), sgn) << B << " " << t;
          // Sphere with centre (B, 0, 0) through the origin, positive tetrahedron.
          EXPECT_EQ(is({2 * B, 0, 0}, {B, B, 0}, {B, -B, 0}, {B, 0, B}, {t, 0, 0}), sgn) << B << " " << t;
          ++tested;
          if (tested % 16 == 0) {  // the closed form agrees with the reference
            check.orient2d_case({-B, 0}, {B, 0}, {0, t});
            check.incircle_case({2 * B, 0}, {B, B}, {B, -B}, {t, 0});
            check.orient3d_case({B, 0, 0}, {0, B, 0}, {-B, -B, 0}, {0, 0, t});
            check.insphere_case({2 * B, 0, 0}, {B, B, 0}, {B, -B, 0}, {B, 0, B}, {t, 0, 0});
          }
        }
      }
    }
  }
  EXPECT_GT(tested, 2000);
  EXPECT_EQ(check.failures, 0) << "of " << check.checked;
}

TEST(Predicates, SwappingTwoPointsFlipsTheSign) {
  Random rng(8);
  int violations = 0, nonzero = 0, total = 0;
  for (int i = 0; i < 3000; ++i) {
    const Near2 n = near_collinear(rng);
    const P2 center = rng.p2();
    std::array<P2, 4> p2 = {on_circle(rng, center, 1.0), on_circle(rng, center, 1.0),
                            on_circle(rng, center, 1.0), on_circle(rng, center, 1.0)};
    if (i % 3 == 0) p2 = {P2{1, 2}, P2{-3, 4}, P2{3, -4}, P2{double(rng.integer(-5, 5)), 5}};
    const P3 c3 = rng.p3();
    std::array<P3, 5> p3;
    for (P3& p : p3) p = on_sphere(rng, c3, 1.0);
    if (i % 3 == 0) p3[3] = {p3[0][0] + p3[1][0] - p3[2][0], p3[0][1] + p3[1][1] - p3[2][1], p3[0][2]};
    std::array<P2, 3> t2 = {n.a, n.b, n.c};
    const int s2 = o2(t2[0], t2[1], t2[2]), si = ic(p2[0], p2[1], p2[2], p2[3]);
    const int s3 = o3(p3[0], p3[1], p3[2], p3[3]), ss = is(p3[0], p3[1], p3[2], p3[3], p3[4]);
    nonzero += (s2 != 0) + (si != 0) + (s3 != 0) + (ss != 0);
    for (int x = 0; x < 5; ++x)
      for (int y = x + 1; y < 5; ++y) {
        if (y < 3) {
          auto t = t2;
          std::swap(t[x], t[y]);
          violations += o2(t[0], t[1], t[2]) != -s2, ++total;
        }
        if (y < 4) {
          auto t = p2;
          std::swap(t[x], t[y]);
          violations += ic(t[0], t[1], t[2], t[3]) != -si, ++total;
          auto u = p3;
          std::swap(u[x], u[y]);
          violations += o3(u[0], u[1], u[2], u[3]) != -s3, ++total;
        }
        auto u = p3;
        std::swap(u[x], u[y]);
        violations += is(u[0], u[1], u[2], u[3], u[4]) != -ss, ++total;
      }
    // Even permutations (cyclic shifts of three) keep the sign.
    violations += o2(t2[1], t2[2], t2[0]) != s2;
    violations += ic(p2[1], p2[2], p2[0], p2[3]) != si;
  }
  EXPECT_EQ(violations, 0) << "of " << total;
  EXPECT_GT(nonzero, 5000);
}

// Tens of thousands of near-degenerate cases, all checked against the reference.
TEST(Predicates, ManyNearCollinearPoints) {
  Random rng(9);
  Checker check;
  for (int i = 0; i < 20000; ++i) {
    const Near2 n = near_collinear(rng);
    check.orient2d_case(n.a, n.b, {ulps(n.c[0], rng.integer(-1, 1)), n.c[1]});
  }
  // Exactly collinear points on y = x and y = -2x whose differences are not exact doubles.
  int zeros = 0;
  for (int i = 0; i < 2000; ++i) {
    const double x[3] = {rng.wide(-20, 20), rng.wide(-20, 20), rng.wide(-20, 20)};
    const double m = i % 2 ? 1.0 : -2.0;
    zeros += o2({x[0], m * x[0]}, {x[1], m * x[1]}, {x[2], m * x[2]}) == 0;
    check.orient2d_case({x[0], m * x[0]}, {x[1], m * x[1]}, {x[2], ulps(m * x[2], 1)});
  }
  EXPECT_EQ(zeros, 2000);
  EXPECT_EQ(check.failures, 0) << "of " << check.checked;
}

TEST(Predicates, ManyNearCocircularPoints) {
  Random rng(10);
  Checker check;
  for (int i = 0; i < 10000; ++i) {
    const P2 center = rng.p2();
    const double r = rng.uniform(0.01, 1.0);
    check.incircle_case(on_circle(rng, center, r), on_circle(rng, center, r), on_circle(rng, center, r),
                        on_circle(rng, center, r));
  }
  // Grids with spacing 0.1 (inexact): rectangles are cocircular only up to rounding.
  for (int i = 0; i < 5000; ++i) {
    const double x0 = 0.1 * rng.integer(-100, 100), x1 = 0.1 * rng.integer(-100, 100);
    const double y0 = 0.1 * rng.integer(-100, 100), y1 = 0.1 * rng.integer(-100, 100);
    check.incircle_case({x0, y0}, {x1, y0}, {x1, y1}, {x0, y1});
  }
  EXPECT_EQ(check.failures, 0) << "of " << check.checked;
}

TEST(Predicates, ManyNearCoplanarPoints) {
  Random rng(11);
  Checker check;
  for (int i = 0; i < 10000; ++i) {
    const P3 a = rng.p3(), b = rng.p3(), c = rng.p3();
    const double s = rng.uniform(-1.0, 2.0), t = rng.uniform(-1.0, 2.0);
    P3 d;
    for (int k = 0; k < 3; ++k) d[k] = a[k] + s * (b[k] - a[k]) + t * (c[k] - a[k]);
    check.orient3d_case(a, b, c, d);
  }
  // Exactly coplanar points on z = x and z = 2y whose differences are not exact doubles.
  int zeros = 0;
  for (int i = 0; i < 2000; ++i) {
    P3 p[4];
    for (P3& q : p) {
      q = {rng.wide(-20, 20), rng.wide(-20, 20), 0.0};
      q[2] = i % 2 ? q[0] : 2.0 * q[1];
    }
    zeros += o3(p[0], p[1], p[2], p[3]) == 0;
    p[3][2] = ulps(p[3][2], 1);
    check.orient3d_case(p[0], p[1], p[2], p[3]);
  }
  EXPECT_EQ(zeros, 2000);
  EXPECT_EQ(check.failures, 0) << "of " << check.checked;
}

TEST(Predicates, ManyNearCosphericalPoints) {
  Random rng(12);
  Checker check;
  for (int i = 0; i < 10000; ++i) {
    const P3 center = rng.p3();
    const double r = rng.uniform(0.01, 1.0);
    check.insphere_case(on_sphere(rng, center, r), on_sphere(rng, center, r), on_sphere(rng, center, r),
                        on_sphere(rng, center, r), on_sphere(rng, center, r));
  }
  // The corners of a box are cospherical; with arbitrary coordinates the differences are inexact.
  int zeros = 0;
  for (int i = 0; i < 1000; ++i) {
    const double x[2] = {rng.wide(-20, 20), rng.wide(-20, 20)}, y[2] = {rng.uniform(-1, 1), rng.wide(-9, 9)};
    const double z[2] = {rng.wide(-20, 20), rng.uniform(-1, 1)};
    std::vector<P3> corners;
    for (int k = 0; k < 8; ++k) corners.push_back({x[k & 1], y[(k >> 1) & 1], z[k >> 2]});
    const auto p = pick(rng, corners, 5);
    zeros += is(p[0], p[1], p[2], p[3], p[4]) == 0;
    check.insphere_case(p[0], p[1], p[2], p[3], {p[4][0], p[4][1], ulps(p[4][2], -1)});
  }
  EXPECT_EQ(zeros, 1000);
  EXPECT_EQ(check.failures, 0) << "of " << check.checked;
}

}  // namespace
}  // namespace rebay
