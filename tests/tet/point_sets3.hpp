// Deterministic 3D point sets for the tetrahedral tests: random, cubic grids (massively cospherical),
// exactly cospherical integer points, duplicates.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "core/types.hpp"

namespace rebay::testing {

inline std::vector<Vec3> uniform_points3(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> p(static_cast<std::size_t>(n));
  for (auto& q : p) q = Vec3(u(rng), u(rng), u(rng));
  return p;
}

inline std::vector<Vec3> grid_points3(int nx, int ny, int nz, double spacing = 1.0) {
  std::vector<Vec3> p;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) p.emplace_back(i * spacing, j * spacing, k * spacing);
  return p;
}

// Every integer point with x^2 + y^2 + z^2 = r2: exactly cospherical.
inline std::vector<Vec3> integer_cospherical_points(long r2) {
  std::vector<Vec3> p;
  const long r = static_cast<long>(std::sqrt(static_cast<double>(r2))) + 1;
  for (long x = -r; x <= r; ++x)
    for (long y = -r; y <= r; ++y) {
      const long z2 = r2 - x * x - y * y;
      if (z2 < 0) continue;
      const long z = std::lround(std::sqrt(static_cast<double>(z2)));
      for (long zz = z - 1; zz <= z + 1; ++zz)
        if (zz >= 0 && zz * zz == z2) {
          p.emplace_back(static_cast<double>(x), static_cast<double>(y), static_cast<double>(zz));
          if (zz != 0) p.emplace_back(static_cast<double>(x), static_cast<double>(y), static_cast<double>(-zz));
        }
    }
  return p;
}

}  // namespace rebay::testing
