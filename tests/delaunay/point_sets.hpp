// Deterministic point sets for the Delaunay property tests: random, grids, circles, collinear
// runs, duplicates, clustered.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "core/types.hpp"

namespace rebay::testing {

inline std::vector<Vec2> uniform_points(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> p(static_cast<std::size_t>(n));
  for (auto& q : p) q = Vec2(u(rng), u(rng));
  return p;
}

inline std::vector<Vec2> grid_points(int nx, int ny, double spacing = 1.0) {
  std::vector<Vec2> p;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) p.emplace_back(i * spacing, j * spacing);
  return p;
}

// Points exactly on one circle: the integer solutions of x^2 + y^2 = r^2 for r = 5^k-type radii
// are exactly cocircular, unlike cos/sin samples.
inline std::vector<Vec2> integer_cocircular_points(long r) {
  std::vector<Vec2> p;
  for (long x = -r; x <= r; ++x) {
    const long y2 = r * r - x * x;
    const long y = std::lround(std::sqrt(static_cast<double>(y2)));
    for (long yy = y - 1; yy <= y + 1; ++yy) {
      if (yy >= 0 && yy * yy == y2) {
        p.emplace_back(static_cast<double>(x), static_cast<double>(yy));
        if (yy != 0) p.emplace_back(static_cast<double>(x), static_cast<double>(-yy));
      }
    }
  }
  return p;
}

inline std::vector<Vec2> circle_points(int n, double radius = 1.0) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    p.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return p;
}

inline std::vector<Vec2> gaussian_clusters(int n, int clusters, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec2> centres(static_cast<std::size_t>(clusters));
  for (auto& c : centres) c = Vec2(u(rng), u(rng));
  std::vector<Vec2> p(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& c = centres[i % centres.size()];
    p[i] = c + 1e-3 * Vec2(g(rng), g(rng));
  }
  return p;
}

}  // namespace rebay::testing
