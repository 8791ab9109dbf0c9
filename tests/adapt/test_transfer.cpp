// Point location and solution transfer: every point is found in a triangle that contains it (exact
// predicates); interpolation reproduces a linear field exactly on a different mesh of the same
// domain; the conservative transfer keeps the integrals exactly and positive fields positive; the
// mesh comparison counts kept, added and removed points.
#include <gtest/gtest.h>

#include <random>

#include "adapt/mesh_change.hpp"
#include "adapt/point_locator.hpp"
#include "adapt/solution_transfer.hpp"
#include "adapt_test_util.hpp"
#include "geometry/predicates.hpp"

namespace rebay {
namespace {

Domain l_shape() {
  Domain d;
  d.loops.push_back(make_polygon("l", {Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(1, 2), Vec2(0, 2)}, {"wall"}));
  return d;
}

TEST(PointLocator, FindsAContainingTriangleOrTheNearestOne) {
  const Mesh2 mesh = adapt_test::uniform_mesh(l_shape(), 0.1);
  const PointLocator locator(mesh);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-0.5, 2.5);
  int inside = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec2 x(coord(rng), coord(rng));
    const PointLocation at = locator.locate(x);
    ASSERT_NE(at.triangle, kNone);
    const Index* v = &mesh.tri2vert[3 * at.triangle];
    const bool in_domain = x.x() >= 0 && x.y() >= 0 && x.x() <= 2 && x.y() <= 2 && (x.x() <= 1 || x.y() <= 1);
    if (at.inside) {
      ++inside;
      EXPECT_GE(orient2d(mesh.points[v[0]], mesh.points[v[1]], x), 0);
      EXPECT_GE(orient2d(mesh.points[v[1]], mesh.points[v[2]], x), 0);
      EXPECT_GE(orient2d(mesh.points[v[2]], mesh.points[v[0]], x), 0);
      EXPECT_TRUE(in_domain);
    } else {
      EXPECT_FALSE(in_domain) << x.transpose();
      // The nearest point of the mesh: no vertex is closer than the reported distance.
      for (const Vec2& p : mesh.points) EXPECT_GE((p - x).norm(), at.distance - 1e-12);
    }
    const double sum = at.weights[0] + at.weights[1] + at.weights[2];
    EXPECT_NEAR(sum, 1.0, 1e-14);
  }
  EXPECT_GT(inside, 550);  // the L covers 3/9 of the sampled square
}

TEST(SolutionTransfer, InterpolationReproducesALinearFieldExactly) {
  const Mesh2 from = adapt_test::uniform_mesh(l_shape(), 0.15);
  const Mesh2 to = adapt_test::uniform_mesh(l_shape(), 0.07);
  auto f = [](const Vec2& x) { return std::array<double, 2>{1.0 + 2.0 * x.x() - 3.0 * x.y(), -0.5 * x.x() + 0.25 * x.y()}; };
  std::vector<double> values;
  for (const Vec2& p : from.points) {
    const auto v = f(p);
    values.insert(values.end(), v.begin(), v.end());
  }
  const std::vector<double> out = transfer_nodal(from, values, 2, to);
  ASSERT_EQ(out.size(), 2 * to.points.size());
  for (std::size_t i = 0; i < to.points.size(); ++i) {
    const auto v = f(to.points[i]);
    EXPECT_NEAR(out[2 * i], v[0], 1e-12);
    EXPECT_NEAR(out[2 * i + 1], v[1], 1e-12);
  }
}

TEST(SolutionTransfer, ConservativeTransferKeepsIntegralsAndPositivity) {
  const Mesh2 from = adapt_test::uniform_mesh(l_shape(), 0.08);
  const Mesh2 to = adapt_test::uniform_mesh(l_shape(), 0.2);
  std::vector<double> values;
  for (const Vec2& p : from.points) {
    values.push_back(1.0 + 0.9 * std::tanh(6.0 * (p.x() - p.y())));  // positive, steep
    values.push_back(std::sin(3.0 * p.x()) * std::cos(2.0 * p.y()));  // changes sign
  }
  const TransferOptions conservative{TransferMethod::conservative, 2};
  const std::vector<double> out = transfer_nodal(from, values, 2, to, conservative);
  const std::vector<double> before = integrate_nodal(from, values, 2), after = integrate_nodal(to, out, 2);
  EXPECT_NEAR(after[0], before[0], 1e-12 * std::fabs(before[0]));
  EXPECT_NEAR(after[1], before[1], 1e-12 * (std::fabs(before[1]) + 1.0));
  for (std::size_t i = 0; i < to.points.size(); ++i) EXPECT_GT(out[2 * i], 0.0);
  // Plain interpolation onto the coarse mesh does not conserve the steep field.
  const std::vector<double> plain = transfer_nodal(from, values, 2, to);
  EXPECT_GT(std::fabs(integrate_nodal(to, plain, 2)[0] - before[0]), 1e-6);
}

TEST(MeshChange, CountsKeptAddedAndRemovedPoints) {
  const Mesh2 a = adapt_test::uniform_mesh(adapt_test::square_domain(), 0.25);
  MeshChange same = compare_meshes(a, a);
  EXPECT_EQ(same.added, 0);
  EXPECT_EQ(same.removed, 0);
  EXPECT_EQ(same.kept, a.num_points());
  EXPECT_DOUBLE_EQ(same.kept_triangle_fraction, 1.0);
  const Mesh2 b = adapt_test::uniform_mesh(adapt_test::square_domain(), 0.1);
  const MeshChange c = compare_meshes(a, b);
  EXPECT_EQ(c.kept + c.added, b.num_points());
  EXPECT_GE(c.kept, 4);  // the corners
  EXPECT_EQ(c.removed, a.num_points() - c.kept);
  EXPECT_LT(c.kept_triangle_fraction, 0.5);
}

}  // namespace
}  // namespace rebay
