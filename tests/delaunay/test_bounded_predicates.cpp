// The Delaunay kernel's cheaper filtered predicates (geometry/bounded_predicates.hpp; incircle also
// in its two-lane SIMD form) against the
// multiprecision evaluation of predicates.cpp, on inputs whose filter decision is close: points on a
// circle or a line moved by a few ulps, at scales across the whole tame range, and lattice points
// that are exactly cocircular or collinear.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "geometry/bounded_predicates.hpp"

namespace rebay {
namespace {

namespace pd = predicates_detail;
using P = std::array<double, 2>;

double ulps(double x, int k) {
  for (; k > 0; --k) x = std::nextafter(x, std::numeric_limits<double>::infinity());
  for (; k < 0; ++k) x = std::nextafter(x, -std::numeric_limits<double>::infinity());
  return x;
}

struct Counter {
  int checked = 0, failures = 0, zeros = 0;
  void orient(const P& a, const P& b, const P& c) {
    ASSERT_TRUE(tame_coordinates({a.data(), 2}) && tame_coordinates({b.data(), 2}) && tame_coordinates({c.data(), 2}));
    const int expected = pd::orient2d_multiprecision(a.data(), b.data(), c.data());
    failures += orient2d_tame(a.data(), b.data(), c.data()) != expected;
    zeros += expected == 0;
    ++checked;
  }
  void incircle(const P& a, const P& b, const P& c, const P& d) {
    const int expected = pd::incircle_multiprecision(a.data(), b.data(), c.data(), d.data());
    failures += incircle_tame(a.data(), b.data(), c.data(), d.data()) != expected;
    // The two-lane version, the case in either lane (the other lane: the same circle reversed,
    // which flips the sign).
    int sign[2];
    incircle_tame_pair(a.data(), b.data(), c.data(), b.data(), a.data(), c.data(), d.data(), sign);
    failures += (sign[0] != expected) + (sign[1] != -expected);
    incircle_tame_pair(c.data(), b.data(), a.data(), c.data(), a.data(), b.data(), d.data(), sign);
    failures += (sign[0] != -expected) + (sign[1] != expected);
    zeros += expected == 0;
    ++checked;
  }
};

TEST(BoundedPredicates, TameCoordinates) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  for (const double x : {0.0, -0.0, 1.0, -3.5, 0x1p-100, -0x1p-100, 0x1p+100, 1e-30, 1e30})
    EXPECT_TRUE(tame_coordinates({&x, 1})) << x;
  for (const double x : {0x1p-101, 1e-300, 0x1p+101, -1e300, inf, -inf, nan, 4.9e-324})
    EXPECT_FALSE(tame_coordinates({&x, 1})) << x;
  const std::vector<double> mixed = {0.5, 0.25, 1e-200, 0.75};
  EXPECT_FALSE(tame_coordinates(mixed));
}

TEST(BoundedPredicates, NearDegenerateInputsMatchMultiprecision) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Counter count;
  for (const double scale : {0x1p-60, 1e-9, 1.0, 3e7, 0x1p+60}) {
    for (int i = 0; i < 150; ++i) {
      const P centre = {scale * u(rng), scale * u(rng)};
      const double r = scale * (0.1 + std::fabs(u(rng)));
      auto on_circle = [&] {
        const double phi = 3.14159265358979 * u(rng);
        return P{centre[0] + r * std::cos(phi), centre[1] + r * std::sin(phi)};
      };
      P a = on_circle(), b = on_circle(), c = on_circle();
      if (pd::orient2d_multiprecision(a.data(), b.data(), c.data()) < 0) std::swap(b, c);
      const P d = on_circle();
      for (int dx = -2; dx <= 2; ++dx)
        for (int dy = -2; dy <= 2; ++dy) count.incircle(a, b, c, {ulps(d[0], dx), ulps(d[1], dy)});
      // Near-collinear: the midpoint of a and b moved by ulps.
      const P m = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
      for (int dx = -2; dx <= 2; ++dx)
        for (int dy = -2; dy <= 2; ++dy) count.orient(a, b, {ulps(m[0], dx), ulps(m[1], dy)});
    }
  }
  // Lattice points on the circle x^2 + y^2 = 25 (exactly cocircular) and on a line, scaled by
  // powers of two (exactly).
  const std::vector<P> lattice = {{5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, -3}, {0, -5}, {3, -4}};
  for (const double s : {0x1p-90, 0x1p-20, 1.0, 0x1p+40, 0x1p+90}) {
    for (std::size_t i = 0; i + 3 < lattice.size(); ++i) {
      const auto at = [&](std::size_t k) { return P{s * lattice[k][0], s * lattice[k][1]}; };
      count.incircle(at(i), at(i + 1), at(i + 2), at(i + 3));
      count.orient(P{s, 2 * s}, P{3 * s, 6 * s}, P{-5 * s, -10 * s});
    }
  }
  EXPECT_EQ(count.failures, 0) << "of " << count.checked;
  EXPECT_GT(count.zeros, 20);  // the exact fallback was exercised on true zeros
}

}  // namespace
}  // namespace rebay
