// The estimators: Hessian recovery is exact for quadratics; the L^p-optimal sizes follow
// h ~ lambda^(-p/(2p+2)) and integrate to the target vertex count (with clamps and gradation); a mesh
// made from them has about that many vertices; several sensors combine by the minimum; the Loehner
// indicator separates a jump from a smooth field; the providers work through the registry.
#include <gtest/gtest.h>

#include <cmath>

#include "adapt/error_estimator.hpp"
#include "adapt/estimator_fields.hpp"
#include "adapt/nodal_gradation.hpp"
#include "adapt/recovery.hpp"
#include "adapt_test_util.hpp"
#include "pipeline/mesh_case.hpp"

namespace rebay {
namespace {

using adapt_test::error_of;

std::vector<double> sample(const Mesh2& mesh, const std::function<double(const Vec2&)>& f) {
  std::vector<double> v;
  for (const Vec2& p : mesh.points) v.push_back(f(p));
  return v;
}

TEST(Recovery, ReproducesTheHessianOfAQuadraticExactlyIncludingTheBoundary) {
  Domain domain;
  domain.loops.push_back(make_circle("disc", Vec2(0.3, -0.2), 1.0));
  domain.loops[0].pieces[0].marker = "wall";
  const Mesh2 mesh = adapt_test::uniform_mesh(domain, 0.12);
  const auto u = sample(mesh, [](const Vec2& x) {
    return 1.5 + 0.7 * x.x() - 0.2 * x.y() + 2.0 * x.x() * x.x() - 1.2 * x.x() * x.y() + 0.5 * x.y() * x.y();
  });
  const RecoveredDerivatives d = recover_derivatives(mesh, vertex_graph(mesh), u);
  const std::vector<char> boundary = boundary_vertices(mesh);
  int boundary_checked = 0;
  for (Index v = 0; v < mesh.num_points(); ++v) {
    const Vec2& x = mesh.points[v];
    EXPECT_NEAR(d.hessian[v](0, 0), 4.0, 1e-8);
    EXPECT_NEAR(d.hessian[v](0, 1), -1.2, 1e-8);
    EXPECT_NEAR(d.hessian[v](1, 1), 1.0, 1e-8);
    EXPECT_NEAR(d.gradient[v].x(), 0.7 + 4.0 * x.x() - 1.2 * x.y(), 1e-8);
    EXPECT_NEAR(d.gradient[v].y(), -0.2 - 1.2 * x.x() + 1.0 * x.y(), 1e-8);
    boundary_checked += boundary[v];
  }
  EXPECT_GT(boundary_checked, 40);
  Eigen::Matrix2d h;
  h << 4.0, -1.2, -1.2, 1.0;
  EXPECT_NEAR(max_abs_eigenvalue(h), 2.5 + std::sqrt(1.5 * 1.5 + 1.44), 1e-12);
}

TEST(HessianEstimator, ConstantHessianGivesAUniformSizeHittingTheCount) {
  const Mesh2 mesh = adapt_test::uniform_mesh(adapt_test::square_domain(2.0), 0.1);
  const auto u = sample(mesh, [](const Vec2& x) { return x.x() * x.x() + 3.0 * x.y() * x.y(); });
  const SensorField sensor{"u", u, 1.0};
  EstimateOptions o;
  o.complexity = 3000;
  const SizeEstimate e = hessian_sizes(mesh, {&sensor, 1}, o);
  // lambda = 6 everywhere; N = 2 / sqrt(3) area / h^2 over the area 4.
  const double h = std::sqrt(2.0 / std::sqrt(3.0) * 4.0 / 3000.0);
  for (double hi : e.h) EXPECT_NEAR(hi, h, 1e-6 * h);
  EXPECT_NEAR(e.predicted_vertices, 3000.0, 1e-6 * 3000.0);
  EXPECT_NEAR(predicted_vertex_count(mesh, e.h), 3000.0, 1e-6 * 3000.0);
}

TEST(HessianEstimator, SizesFollowTheLpOptimalPowerAndTheCountWithClamps) {
  const Mesh2 mesh = adapt_test::uniform_mesh(adapt_test::square_domain(1.0), 0.03);
  // u = exp(4x): lambda = 16 exp(4x) (u_yy = u_xy = 0), so h ~ exp(-4x p / (2p + 2)).
  const auto u = sample(mesh, [](const Vec2& x) { return std::exp(4.0 * x.x()); });
  const SensorField sensor{"u", u, 1.0};
  for (const double p : {1.0, 2.0, 4.0}) {
    EstimateOptions o;
    o.complexity = 2500;
    o.p = p;
    const SizeEstimate e = hessian_sizes(mesh, {&sensor, 1}, o);
    EXPECT_NEAR(e.predicted_vertices, 2500.0, 1e-6 * 2500.0);
    // Compare interior vertices at x ~ 0.25 and x ~ 0.75 through the power law (recovery of a
    // non-quadratic is second-order accurate, so allow a few per cent).
    const double exponent = p / (2.0 * p + 2.0);
    for (Index v = 0; v < mesh.num_points(); ++v) {
      const Vec2& x = mesh.points[v];
      if (x.x() < 0.2 || x.x() > 0.8 || x.y() < 0.2 || x.y() > 0.8) continue;
      const double expected = e.constant * std::pow(16.0 * std::exp(4.0 * x.x()), -exponent);
      EXPECT_NEAR(e.h[v] / expected, 1.0, 0.03) << "p = " << p << " at " << x.transpose();
    }
    // With clamps the constant moves so that the count is still N.
    o.hmin = 0.012;
    o.hmax = 0.03;
    const SizeEstimate c = hessian_sizes(mesh, {&sensor, 1}, o);
    EXPECT_NEAR(c.predicted_vertices, 2500.0, 1e-3 * 2500.0) << "p = " << p;
    for (double hi : c.h) {
      EXPECT_GE(hi, 0.012 - 1e-15);
      EXPECT_LE(hi, 0.03 + 1e-15);
    }
    // With gradation the graded field integrates to N and its interpolant is g-Lipschitz.
    o.gradation = 0.05;
    const SizeEstimate g = hessian_sizes(mesh, {&sensor, 1}, o);
    EXPECT_NEAR(g.predicted_vertices, 2500.0, 2e-3 * 2500.0) << "p = " << p;
    EXPECT_LE(max_triangle_gradient(mesh, g.h), 0.05);
  }
  // A tolerance instead of a count: the model error of the new mesh, (int lambda^q)^(1/q) / (4 sqrt 3 N),
  // equals the tolerance.
  EstimateOptions t;
  t.tolerance = 1e-3;
  const SizeEstimate e = hessian_sizes(mesh, {&sensor, 1}, t);
  const double n = e.target_vertices;
  EXPECT_GT(n, 100.0);
  EstimateOptions half = t;
  half.tolerance = 0.5e-3;
  EXPECT_NEAR(hessian_sizes(mesh, {&sensor, 1}, half).target_vertices / n, 2.0, 1e-9);  // E ~ 1 / N
}

TEST(HessianEstimator, AMeshFromTheEstimateHasAboutTheTargetCount) {
  const Domain domain = adapt_test::square_domain(1.0);
  const Mesh2 mesh = adapt_test::uniform_mesh(domain, 0.04);
  const auto u = sample(mesh, [](const Vec2& x) { return std::tanh(10.0 * (x.x() + 0.5 * x.y() - 0.7)); });
  const SensorField sensor{"u", u, 1.0};
  EstimateOptions o;
  o.complexity = 4000;
  o.gradation = 0.3;
  const SizeEstimate e = hessian_sizes(mesh, {&sensor, 1}, o);
  const NodalSizeField field(mesh, e.h, "hessian");
  const Mesh2 next = to_mesh2(generate_mesh(domain, field, MesherOptions{}));
  EXPECT_NEAR(next.num_points() / 4000.0, 1.0, 0.15) << next.num_points() << " points";
}

TEST(HessianEstimator, SeveralSensorsCombineByTheMinimumOfTheirSizes) {
  const Mesh2 mesh = adapt_test::uniform_mesh(adapt_test::square_domain(1.0), 0.05);
  const auto a = sample(mesh, [](const Vec2& x) { return std::exp(3.0 * x.x()); });
  const auto b = sample(mesh, [](const Vec2& x) { return std::exp(3.0 * (1.0 - x.y())); });
  const std::vector<SensorField> both{{"a", a, 1.0}, {"b", b, 2.0}};
  EstimateOptions o;
  o.complexity = 1500;
  const SizeEstimate e = hessian_sizes(mesh, both, o);
  const SizeEstimate ea = hessian_sizes(mesh, {&both[0], 1}, o), eb = hessian_sizes(mesh, {&both[1], 1}, o);
  // Same constant for all sensors: h = C min_s lambda_s^(-e) = min_s (C / C_s) h_s.
  for (Index v = 0; v < mesh.num_points(); ++v) {
    const double expected = std::min(e.constant / ea.constant * ea.h[v], e.constant / eb.constant * eb.h[v]);
    EXPECT_NEAR(e.h[v], expected, 1e-9 * expected);
  }
  EXPECT_NEAR(e.predicted_vertices, 1500.0, 1e-6 * 1500.0);
}

TEST(LoehnerIndicator, SeparatesAJumpFromASmoothFieldAndHitsTheCount) {
  const Mesh2 mesh = adapt_test::uniform_mesh(adapt_test::square_domain(1.0), 0.04);
  const auto u = sample(mesh, [](const Vec2& x) { return (x.x() < 0.5 ? 1.0 : 2.0) + 0.1 * x.y(); });
  const SensorField sensor{"u", u, 1.0};
  EstimateOptions o;
  o.complexity = 1200;
  o.epsilon = 0.01;
  const SizeEstimate e = loehner_sizes(mesh, {&sensor, 1}, o);
  double near_jump = 0.0, far = 0.0;
  for (Index v = 0; v < mesh.num_points(); ++v) {
    const double d = std::fabs(mesh.points[v].x() - 0.5);
    if (d < 0.03) near_jump = std::max(near_jump, e.indicator[v]);
    if (d > 0.2) far = std::max(far, e.indicator[v]);
  }
  EXPECT_GT(near_jump, 0.5);
  EXPECT_LT(far, 0.05);
  EXPECT_NEAR(e.predicted_vertices, 1200.0, 1e-3 * 1200.0);
}

TEST(EstimatorProviders, WorkThroughTheRegistryWithModifiersAndNameTheirErrors) {
  const Domain domain = adapt_test::square_domain(1.0);
  const Mesh2 mesh = adapt_test::uniform_mesh(domain, 0.05);
  SizeFieldRegistry registry = make_registry();
  const SizeFieldContext context = size_context(domain, ".");
  register_estimators(registry, nullptr);
  ParamTable table("adaptation", {"case.toml", 20, 1});
  table.set("type", "hessian", {"case.toml", 21, 13}).set("complexity", 500.0);
  const std::string no_solution = error_of([&] { registry.create(table, context); });
  EXPECT_NE(no_solution.find("case.toml:21:13: adaptation.type: the estimator 'hessian' needs a flow solution"),
            std::string::npos)
      << no_solution;

  auto snapshot = std::make_shared<SolutionSnapshot>();
  snapshot->mesh = mesh;
  snapshot->sensors["mach"] = sample(mesh, [](const Vec2& x) { return 0.5 + std::tanh(8.0 * (x.x() - 0.5)); });
  snapshot->scales["mach"] = 0.5;
  auto record = std::make_shared<EstimateRecord>();
  register_estimators(registry, snapshot, record);
  table.set("hmin", 0.01).set("hmax", 0.2).set("gradation", 0.3);
  const SizeFieldPtr field = registry.create(table, context);
  EXPECT_EQ(record->estimator, "hessian");
  EXPECT_NEAR(record->estimate.predicted_vertices, 500.0, 1.0);
  EXPECT_LE(field->lipschitz_bound(), 0.3);  // graded on the nodes: the registry's gradation is free
  for (const Vec2& p : mesh.points) {
    EXPECT_GE(field->size(p), 0.01 - 1e-12);
    EXPECT_LE(field->size(p), 0.2 + 1e-12);
  }
  table.set("sensors", ParamValue(std::vector<std::string>{"mahc"}), {"case.toml", 22, 11});
  const std::string bad = error_of([&] { registry.create(table, context); });
  EXPECT_NE(bad.find("case.toml:22:11: adaptation.sensors: unknown sensor 'mahc'; did you mean 'mach'?"),
            std::string::npos)
      << bad;
  ParamTable loehner("adaptation");
  loehner.set("type", "loehner").set("complexity", 400.0).set("p", 2.0);
  const std::string unknown = error_of([&] { registry.create(loehner, context); });
  EXPECT_NE(unknown.find("adaptation.p: unknown key"), std::string::npos) << unknown;
}

}  // namespace
}  // namespace rebay
