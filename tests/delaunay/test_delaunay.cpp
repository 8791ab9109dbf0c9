// Property tests of the Delaunay kernel (issue 2): on random and degenerate inputs, validate()
// passes with the exact empty-circumcircle check, the hull is convex (checked by validate), Euler's
// formula holds, and duplicates are reported with the id of the point they repeat.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "delaunay/bowyer_watson.hpp"
#include "delaunay/delaunay.hpp"
#include "delaunay/spatial_sort.hpp"
#include "geometry/predicates.hpp"
#include "point_sets.hpp"

namespace rebay {
namespace {

struct Counts {
  Index real = 0, ghosts = 0, vertices_used = 0;
};

Counts count(const Triangulation& tri) {
  Counts c;
  std::vector<char> used(tri.points.size(), 0);
  for (Index t = 0; t < tri.num_triangles(); ++t) {
    if (tri.is_dead(t)) continue;
    if (tri.is_ghost(t)) {
      ++c.ghosts;
    } else {
      ++c.real;
    }
    for (int k = 0; k < 3; ++k)
      if (tri.vertex(t, k) >= 0) used[tri.vertex(t, k)] = 1;
  }
  for (char u : used) c.vertices_used += u;
  return c;
}

// Checks everything the issue asks of a Delaunay triangulation of `points`.
void expect_valid_delaunay(const std::vector<Vec2>& points, Index expected_duplicates = 0) {
  const DelaunayResult r = delaunay_triangulate(points);
  ASSERT_EQ(r.dimension, 2);
  // Vertex i is input point i: the points come back in input order after the insertion-order
  // permutation and its inverse.
  ASSERT_TRUE(r.tri.points == points);
  const std::string err = validate(r.tri, {.check_delaunay = true});
  ASSERT_EQ(err, "") << err;
  EXPECT_EQ(static_cast<Index>(r.duplicates.size()), expected_duplicates);
  const Counts c = count(r.tri);
  // Every distinct point is a vertex; Euler: T = 2V - 2 - H with H hull vertices = ghosts.
  EXPECT_EQ(c.vertices_used, static_cast<Index>(points.size()) - expected_duplicates);
  EXPECT_EQ(c.real, 2 * c.vertices_used - 2 - c.ghosts);
  // Each duplicate points at a vertex with the same coordinates that is in the triangulation.
  for (auto [dup, orig] : r.duplicates) {
    EXPECT_EQ(points[dup], points[orig]);
    EXPECT_NE(dup, orig);
  }
}

TEST(Delaunay, RandomPoints10k) {
  for (unsigned seed : {1u, 2u, 3u}) expect_valid_delaunay(testing::uniform_points(10000, seed));
}

TEST(Delaunay, RegularGridIsMassivelyCocircular) {
  expect_valid_delaunay(testing::grid_points(100, 100));
  expect_valid_delaunay(testing::grid_points(317, 3, 0.1));  // thin grid, inexact spacing
}

TEST(Delaunay, ExactlyCocircularPoints) {
  const auto p = testing::integer_cocircular_points(5525);  // 5525 = 5^2 * 13 * 17: many solutions
  ASSERT_GT(p.size(), 30u);
  expect_valid_delaunay(p);
}

TEST(Delaunay, PointsOnACircleWithCentre) {
  auto p = testing::circle_points(2000);
  p.emplace_back(0.0, 0.0);
  expect_valid_delaunay(p);
}

TEST(Delaunay, CollinearRunsAndOneOffPoint) {
  std::vector<Vec2> p;
  for (int i = 0; i < 1000; ++i) p.emplace_back(i * 0.001, 0.0);
  for (int i = 0; i < 1000; ++i) p.emplace_back(0.5, i * 0.001 + 0.0005);
  for (int i = 0; i < 500; ++i) p.emplace_back(1.0 + i * 0.003, 1.0 + i * 0.003);  // diagonal
  expect_valid_delaunay(p);
  // All collinear but one.
  std::vector<Vec2> q;
  for (int i = 0; i < 2000; ++i) q.emplace_back(static_cast<double>(i), 2.0 * i);
  q.emplace_back(3.0, -7.0);
  expect_valid_delaunay(q);
}

TEST(Delaunay, DuplicatesAreReportedNotInserted) {
  auto p = testing::uniform_points(3000, 7);
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < 500; ++i) p.push_back(p[(i * 37) % n]);
  p.push_back(p[5]);
  p.push_back(p[5]);  // a point repeated three times in all
  expect_valid_delaunay(p, 502);
}

TEST(Delaunay, ClusteredGaussian) {
  expect_valid_delaunay(testing::gaussian_clusters(10000, 5, 11));
}

TEST(Delaunay, SortedInput) {
  auto p = testing::uniform_points(10000, 5);
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); });
  expect_valid_delaunay(p);
}

TEST(Delaunay, ExtremeCoordinates) {
  for (double scale : {1e-150, 1e-30, 1e30, 1e150}) {
    auto p = testing::uniform_points(500, 3);
    for (auto& q : p) q *= scale;
    expect_valid_delaunay(p);
    auto g = testing::grid_points(20, 20);
    for (auto& q : g) q *= scale;
    expect_valid_delaunay(g);
  }
}

TEST(Delaunay, DegenerateInputsGiveNoTriangles) {
  EXPECT_EQ(delaunay_triangulate({}).dimension, 0);
  EXPECT_EQ(delaunay_triangulate({Vec2(1, 1), Vec2(1, 1)}).dimension, 0);
  const DelaunayResult r = delaunay_triangulate({Vec2(0, 0), Vec2(1, 1), Vec2(2, 2), Vec2(1, 1)});
  EXPECT_EQ(r.dimension, 1);
  EXPECT_EQ(r.tri.num_triangles(), 0);
  ASSERT_EQ(r.duplicates.size(), 1u);
  EXPECT_EQ(r.duplicates[0], std::make_pair(Index{3}, Index{1}));
}

TEST(Delaunay, ValidateCatchesCorruption) {
  DelaunayResult r = delaunay_triangulate(testing::uniform_points(200, 1));
  ASSERT_EQ(validate(r.tri, {.check_delaunay = true}), "");
  Index t = 0;
  while (!r.tri.is_real(t)) ++t;
  Triangulation flipped = r.tri;
  std::swap(flipped.tri2vert[3 * t], flipped.tri2vert[3 * t + 1]);
  EXPECT_NE(validate(flipped), "");
  Triangulation broken = r.tri;
  broken.tri2tri[3 * t] = broken.tri2tri[3 * t + 1];
  EXPECT_NE(validate(broken), "");
}

// The set of real triangles, each as its vertex triple rotated to start at the smallest id.
std::set<std::array<Index, 3>> triangle_set(const Triangulation& tri) {
  std::set<std::array<Index, 3>> out;
  for (Index t = 0; t < tri.num_triangles(); ++t) {
    if (!tri.is_real(t)) continue;
    std::array<Index, 3> v = {tri.vertex(t, 0), tri.vertex(t, 1), tri.vertex(t, 2)};
    std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
    out.insert(v);
  }
  return out;
}

// delaunay_triangulate's specialised insertion (unmarked ordered cavity search, appended slots)
// against the general BowyerWatson inserting the same points one by one in input order: on
// points in general position the Delaunay triangulation is unique, so the two must agree exactly.
TEST(Delaunay, BulkInsertionAgreesWithIncrementalBowyerWatson) {
  for (const auto& points : {testing::uniform_points(5000, 21), testing::gaussian_clusters(5000, 4, 22)}) {
    const DelaunayResult bulk = delaunay_triangulate(points);
    ASSERT_EQ(validate(bulk.tri, {.check_delaunay = true}), "");
    Triangulation tri;
    tri.points = points;
    Index c = 2;
    while (orient2d(points[0], points[1], points[c]) == 0) ++c;
    const bool ccw = orient2d(points[0], points[1], points[c]) > 0;
    const Index a = 0, b = ccw ? 1 : c, d = ccw ? c : 1;
    for (int i = 0; i < 4; ++i) tri.allocate_triangle();
    tri.set_triangle(0, a, b, d, 1, 2, 3);
    tri.set_triangle(1, d, b, kInfinite, 3, 2, 0);
    tri.set_triangle(2, a, d, kInfinite, 1, 3, 0);
    tri.set_triangle(3, b, a, kInfinite, 2, 1, 0);
    BowyerWatson inserter(tri);
    for (Index i = 2; i < static_cast<Index>(points.size()); ++i) {
      if (i == c) continue;
      ASSERT_EQ(inserter.insert(i, inserter.last_triangle()).status, InsertStatus::kInserted);
    }
    ASSERT_EQ(validate(tri, {.check_delaunay = true}), "");
    EXPECT_EQ(triangle_set(bulk.tri), triangle_set(tri));
    EXPECT_EQ(bulk.tri.num_real_triangles(), tri.num_real_triangles());
  }
}

TEST(SpatialSort, BrioIsAPermutation) {
  const auto p = testing::uniform_points(5000, 9);
  auto order = brio_order(p);
  std::set<Index> s(order.begin(), order.end());
  EXPECT_EQ(s.size(), p.size());
  EXPECT_EQ(*s.begin(), 0);
  EXPECT_EQ(*s.rbegin(), static_cast<Index>(p.size()) - 1);
}

TEST(SpatialSort, BrioWithScratchIsTheSameOrder) {
  // delaunay_triangulate lends brio_order a triangle array as working memory: same permutation,
  // and a scratch that is too small is not used.
  for (const int n : {1, 7, 5000, 70000}) {
    const auto p = testing::uniform_points(n, 11);
    const auto words = static_cast<std::size_t>(4 * n);
    std::vector<Index> scratch(words, kNone), small(words - 1, 5);
    EXPECT_EQ(brio_order(p, scratch), brio_order(p));
    EXPECT_EQ(brio_order(p, small), brio_order(p));
    EXPECT_TRUE(std::all_of(small.begin(), small.end(), [](Index v) { return v == 5; }));
  }
}

TEST(SpatialSort, HilbertIndexVisitsNeighbours) {
  // Consecutive Hilbert indices are grid neighbours: the defining property of the curve. Odd and
  // even bit counts (the index is computed two levels at a time, an odd top level alone).
  for (const int bits : {1, 2, 4, 5, 6}) {
    const int side = 1 << bits;
    std::vector<std::pair<std::uint64_t, std::pair<int, int>>> cells;
    for (int x = 0; x < side; ++x)
      for (int y = 0; y < side; ++y)
        cells.push_back({hilbert_index(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), bits), {x, y}});
    std::sort(cells.begin(), cells.end());
    for (std::size_t i = 0; i < cells.size(); ++i) ASSERT_EQ(cells[i].first, i);
    for (std::size_t i = 1; i < cells.size(); ++i) {
      const int d = std::abs(cells[i].second.first - cells[i - 1].second.first) +
                    std::abs(cells[i].second.second - cells[i - 1].second.second);
      EXPECT_EQ(d, 1);
    }
  }
}

}  // namespace
}  // namespace rebay
