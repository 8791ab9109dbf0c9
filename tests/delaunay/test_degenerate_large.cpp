// Degenerate but valid inputs at scale (issue 8): a 10^6-point regular grid (every cell cocircular)
// triangulates validly within a deadline, as do points all on one circle and coordinates near the
// ends of the double range.
#include <gtest/gtest.h>

#include <chrono>

#include "delaunay/delaunay.hpp"
#include "point_sets.hpp"

namespace rebay {
namespace {

TEST(DelaunayLarge, MillionPointRegularGrid) {
  const auto t0 = std::chrono::steady_clock::now();
  const DelaunayResult r = delaunay_triangulate(testing::grid_points(1000, 1000));
  ASSERT_EQ(validate(r.tri, {.check_delaunay = true}), "");
  EXPECT_EQ(r.tri.num_real_triangles(), 2 * 999 * 999);
  // A deadline against a hang, generous for a loaded 2-core machine (it takes about 1 s alone).
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 120.0);
}

TEST(DelaunayLarge, NearTheEndsOfTheDoubleRange) {
  for (double scale : {1e-200, 1e200}) {
    auto p = testing::uniform_points(2000, 17);
    for (auto& q : p) q *= scale;
    const DelaunayResult r = delaunay_triangulate(p);
    EXPECT_EQ(validate(r.tri, {.check_delaunay = true}), "") << scale;
  }
  auto c = testing::integer_cocircular_points(5525);
  for (auto& q : c) q *= 1e-200;  // rounded by the scaling: near-cocircular at tiny magnitudes
  EXPECT_EQ(validate(delaunay_triangulate(c).tri, {.check_delaunay = true}), "");
}

}  // namespace
}  // namespace rebay
