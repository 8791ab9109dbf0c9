// 3D Bowyer-Watson on degenerate and ordinary inputs, checked by validate() with the exact
// empty-sphere test, the covered volume and the vertex count.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include <Eigen/Geometry>

#include "delaunay/spatial_sort.hpp"
#include "tet/bowyer_watson3.hpp"
#include "tet/delaunay3.hpp"
#include "point_sets3.hpp"

namespace rebay {
namespace {

double signed_volume(const Tetrahedralisation& tet, Index t) {
  const Vec3& a = tet.points[tet.vertex(t, 0)];
  return (tet.points[tet.vertex(t, 1)] - a).dot((tet.points[tet.vertex(t, 2)] - a).cross(tet.points[tet.vertex(t, 3)] - a)) / 6.0;
}

double total_volume(const Tetrahedralisation& tet) {
  double v = 0;
  for (Index t = 0; t < tet.num_tets(); ++t)
    if (tet.is_real(t)) v += signed_volume(tet, t);
  return v;
}

// Every non-duplicate input point is a vertex of a live tetrahedron.
void expect_all_vertices_used(const TetDelaunayResult& r) {
  std::vector<char> used(r.tet.points.size(), 0);
  for (Index t = 0; t < r.tet.num_tets(); ++t)
    if (!r.tet.is_dead(t))
      for (int k = 0; k < 4; ++k)
        if (r.tet.vertex(t, k) >= 0) used[r.tet.vertex(t, k)] = 1;
  std::set<Index> dups;
  for (auto& d : r.duplicates) dups.insert(d.first);
  for (std::size_t i = 0; i < used.size(); ++i)
    EXPECT_EQ(used[i] != 0, dups.count(static_cast<Index>(i)) == 0) << "point " << i;
}

TEST(Delaunay3, SingleTetrahedronAndGhosts) {
  Tetrahedralisation tet;
  tet.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  make_initial_tet(tet, 0, 1, 3, 2);  // negative order on purpose: it is fixed
  EXPECT_EQ(validate(tet, {.check_delaunay = true}), "");
  EXPECT_EQ(tet.num_real_tets(), 1);
  EXPECT_EQ(tet.num_tets(), 5);
}

TEST(Delaunay3, ValidateCatchesBrokenAdjacencyAndOrientation) {
  TetDelaunayResult r = delaunay_tetrahedralise(testing::uniform_points3(50, 3));
  ASSERT_EQ(validate(r.tet), "");
  Tetrahedralisation broken = r.tet;
  Index t = 0;
  while (!broken.is_real(t)) ++t;
  std::swap(broken.tet2vert[4 * t], broken.tet2vert[4 * t + 1]);
  EXPECT_NE(validate(broken), "");
  broken = r.tet;
  broken.tet2tet[4 * t] = broken.tet2tet[4 * t + 1];
  EXPECT_NE(validate(broken), "");
}

TEST(Delaunay3, RandomPoints) {
  TetDelaunayResult r = delaunay_tetrahedralise(testing::uniform_points3(20000, 11));
  EXPECT_EQ(r.dimension, 3);
  EXPECT_TRUE(r.duplicates.empty());
  EXPECT_EQ(validate(r.tet, {.check_delaunay = true}), "");
  expect_all_vertices_used(r);
  // About 6.5 tetrahedra per point for uniform random points.
  EXPECT_GT(r.tet.num_real_tets(), 6 * 20000);
  EXPECT_LT(r.tet.num_real_tets(), 7 * 20000);
}

TEST(Delaunay3, CubicGridIsMassivelyCospherical) {
  for (int n : {2, 3, 7, 12}) {
    TetDelaunayResult r = delaunay_tetrahedralise(testing::grid_points3(n, n, n));
    EXPECT_EQ(validate(r.tet, {.check_delaunay = true}), "") << n;
    EXPECT_NEAR(total_volume(r.tet), std::pow(n - 1.0, 3), 1e-9 * std::pow(n, 3)) << n;
    expect_all_vertices_used(r);
  }
  // A flat box of two layers and a grid with random points added.
  TetDelaunayResult flat = delaunay_tetrahedralise(testing::grid_points3(15, 9, 2, 0.1));
  EXPECT_EQ(validate(flat.tet, {.check_delaunay = true}), "");
  EXPECT_NEAR(total_volume(flat.tet), 1.4 * 0.8 * 0.1, 1e-12);
  std::vector<Vec3> mixed = testing::grid_points3(6, 6, 6);
  for (const Vec3& p : testing::uniform_points3(300, 5)) mixed.push_back(5.0 * p);
  TetDelaunayResult m = delaunay_tetrahedralise(mixed);
  EXPECT_EQ(validate(m.tet, {.check_delaunay = true}), "");
  expect_all_vertices_used(m);
}

TEST(Delaunay3, CosphericalPoints) {
  // 5^2 * 3 = 75 and 25^2: many integer points exactly on one sphere.
  for (long r2 : {75L, 625L, 2601L}) {
    std::vector<Vec3> p = testing::integer_cospherical_points(r2);
    ASSERT_GT(p.size(), 20u);
    TetDelaunayResult r = delaunay_tetrahedralise(p);
    EXPECT_EQ(validate(r.tet, {.check_delaunay = true}), "") << r2;
    expect_all_vertices_used(r);
    // With the centre and a random cloud inside.
    p.emplace_back(0, 0, 0);
    for (const Vec3& q : testing::uniform_points3(200, 9)) p.push_back(std::sqrt(r2 / 3.0) * (q - Vec3(0.5, 0.5, 0.5)));
    TetDelaunayResult r2t = delaunay_tetrahedralise(p);
    EXPECT_EQ(validate(r2t.tet, {.check_delaunay = true}), "") << r2;
    expect_all_vertices_used(r2t);
  }
}

TEST(Delaunay3, DuplicatesAreReported) {
  std::vector<Vec3> p = testing::uniform_points3(500, 21);
  std::vector<Vec3> with = p;
  for (int i = 0; i < 100; ++i) with.push_back(p[static_cast<std::size_t>(i * 3)]);
  with.push_back(p[0]);
  TetDelaunayResult r = delaunay_tetrahedralise(with);
  EXPECT_EQ(validate(r.tet, {.check_delaunay = true}), "");
  EXPECT_EQ(r.duplicates.size(), 101u);
  for (auto [dup, orig] : r.duplicates) EXPECT_EQ(with[dup], with[orig]);
  expect_all_vertices_used(r);
}

TEST(Delaunay3, DegenerateInputHasLowerDimension) {
  EXPECT_EQ(delaunay_tetrahedralise({}).dimension, 0);
  EXPECT_EQ(delaunay_tetrahedralise({Vec3(1, 2, 3), Vec3(1, 2, 3)}).dimension, 0);
  EXPECT_EQ(delaunay_tetrahedralise({Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2), Vec3(3, 3, 3)}).dimension, 1);
  std::vector<Vec3> plane;
  for (const Vec3& q : testing::uniform_points3(100, 1)) {
    const double x = std::round(1000 * q.x()), y = std::round(1000 * q.y());  // exact: integers
    plane.emplace_back(x, y, 2.0 * x - y);
  }
  const TetDelaunayResult r = delaunay_tetrahedralise(plane);
  EXPECT_EQ(r.dimension, 2);
  EXPECT_EQ(r.tet.num_tets(), 0);
}

TEST(Delaunay3, InsertionIntoGridKeepsDelaunayAtEveryStep) {
  // Incremental insertion (the mesher's path) with validation after each point.
  TetDelaunayResult r = delaunay_tetrahedralise(testing::grid_points3(4, 4, 4));
  TetInserter inserter(r.tet);
  for (const Vec3& q : testing::uniform_points3(60, 17)) {
    r.tet.points.push_back(3.0 * q);
    const InsertResult res = inserter.insert(r.tet.num_vertices() - 1, kNone);
    ASSERT_EQ(res.status, InsertStatus::kInserted);
    ASSERT_EQ(validate(r.tet, {.check_delaunay = true}), "");
  }
  // Points outside the hull, on hull planes (coplanar with hull faces) and on grid edges.
  for (const Vec3& q : {Vec3(5, 1, 1), Vec3(1.5, 1.5, 3), Vec3(0, 0, 4), Vec3(-1, 3, 0), Vec3(1.5, 0, 0),
                        Vec3(3, 3, 3.5), Vec3(6, 6, 6)}) {
    r.tet.points.push_back(q);
    const InsertResult res = inserter.insert(r.tet.num_vertices() - 1, kNone);
    ASSERT_EQ(res.status, InsertStatus::kInserted);
    ASSERT_EQ(validate(r.tet, {.check_delaunay = true}), "") << q.transpose();
  }
}

TEST(SpatialSort3, HilbertCurveVisitsNeighbouringCells) {
  const int bits = 3, side = 1 << bits;
  std::vector<std::pair<std::uint64_t, Vec3>> cells;
  for (int x = 0; x < side; ++x)
    for (int y = 0; y < side; ++y)
      for (int z = 0; z < side; ++z)
        cells.push_back({hilbert_index3(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y),
                                        static_cast<std::uint32_t>(z), bits),
                         Vec3(x, y, z)});
  std::sort(cells.begin(), cells.end(), [](auto& a, auto& b) { return a.first < b.first; });
  for (std::size_t i = 0; i < cells.size(); ++i) {
    ASSERT_EQ(cells[i].first, i);  // a bijection onto [0, 512)
    if (i > 0) {
      EXPECT_EQ((cells[i].second - cells[i - 1].second).lpNorm<1>(), 1.0) << i;
    }
  }
  std::vector<Vec3> p = testing::uniform_points3(1000, 2);
  std::vector<Index> order = brio_order(std::span<const Vec3>(p));
  std::sort(order.begin(), order.end());
  for (Index i = 0; i < 1000; ++i) ASSERT_EQ(order[i], i);
}

}  // namespace
}  // namespace rebay
