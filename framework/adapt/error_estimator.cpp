#include "adapt/error_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "adapt/mesh_topology.hpp"
#include "adapt/nodal_gradation.hpp"
#include "adapt/recovery.hpp"
#include "core/error.hpp"

namespace rebay {

namespace {

constexpr double kVertexDensity = 1.1547005383792515;  // 2 / sqrt(3): vertices per h^2

void check_sensors(const Mesh2& mesh, std::span<const SensorField> sensors, const EstimateOptions& o) {
  REBAY_CHECK(o.upper_bound.empty() || o.upper_bound.size() == mesh.points.size(),
              "estimator: the upper bound has " << o.upper_bound.size() << " values for " << mesh.points.size()
                                                << " points");
  REBAY_CHECK(!sensors.empty(), "estimator: no sensor fields");
  for (const SensorField& s : sensors) {
    REBAY_CHECK(s.values.size() == mesh.points.size(),
                "estimator: the sensor '" << s.name << "' has " << s.values.size() << " values for "
                                          << mesh.points.size() << " points");
    REBAY_CHECK(s.scale > 0.0 && std::isfinite(s.scale),
                "estimator: the sensor '" << s.name << "' has the scale " << s.scale << " (must be > 0)");
  }
}

double clamp_size(double h, const EstimateOptions& o, std::size_t i) {
  if (!o.upper_bound.empty()) h = std::min(h, o.upper_bound[i]);
  if (o.hmin > 0.0) h = std::max(h, o.hmin);
  if (o.hmax > 0.0) h = std::min(h, o.hmax);
  return h;
}

// Finds C with count(C) = target (relative precision `precision` in C), count decreasing in C,
// starting from the guess c0; returns C.
double solve_constant(const std::function<double(double)>& count, double target, double c0,
                      double precision = 1e-10) {
  double lo = c0, hi = c0;
  for (int i = 0; i < 200 && count(lo) < target; ++i) lo *= 0.5;
  for (int i = 0; i < 200 && count(hi) > target; ++i) hi *= 2.0;
  if (count(lo) < target || count(hi) > target) return count(lo) < target ? lo : hi;  // clamps bind
  for (int i = 0; i < 100 && hi / lo > 1.0 + precision; ++i) {
    const double mid = std::sqrt(lo * hi);
    (count(mid) > target ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

double vertex_count(std::span<const double> area, std::span<const double> h) {
  double n = 0.0;
  for (std::size_t i = 0; i < area.size(); ++i)
    if (area[i] > 0.0) n += area[i] * kVertexDensity / (h[i] * h[i]);
  return n;
}

// The sizes of `size_at(i, c)` at the used vertices, graded if g > 0.
std::vector<double> nodal_sizes(const Mesh2& mesh, const VertexGraph& graph, const std::vector<char>& used,
                                double g, double c, const std::function<double(std::size_t, double)>& size_at) {
  std::vector<double> h(mesh.points.size(), 1.0);
  for (std::size_t i = 0; i < h.size(); ++i)
    if (used[i]) h[i] = size_at(i, c);
  return g > 0.0 ? grade_nodal_sizes(mesh, graph, h, g) : h;
}

// C for `size_at` so that the (graded) field integrates to `target` vertices; the graded count is
// solved after the ungraded one (grading only adds vertices, so it needs a larger C).
double normalise(const Mesh2& mesh, const VertexGraph& graph, const std::vector<char>& used, double g,
                 double target, double c0, const std::function<double(std::size_t, double)>& size_at) {
  const std::vector<double> area = lumped_areas(mesh);
  auto count = [&](double c, bool graded) {
    const std::vector<double> h = nodal_sizes(mesh, graph, used, graded ? g : 0.0, c, size_at);
    return vertex_count(area, h);
  };
  const double c = solve_constant([&](double x) { return count(x, false); }, target, c0);
  if (!(g > 0.0)) return c;
  return solve_constant([&](double x) { return count(x, true); }, target, c, 1e-4);
}

// Vertices that carry a value (belong to a triangle).
std::vector<char> used_vertices(const Mesh2& mesh) {
  std::vector<char> used(mesh.points.size(), 0);
  for (const Index v : mesh.tri2vert) used[v] = 1;
  return used;
}

}  // namespace

double predicted_vertex_count(const Mesh2& mesh, std::span<const double> h) {
  return vertex_count(lumped_areas(mesh), h);
}

SizeEstimate hessian_sizes(const Mesh2& mesh, std::span<const SensorField> sensors, const EstimateOptions& o) {
  check_sensors(mesh, sensors, o);
  REBAY_CHECK(o.complexity > 0.0 || o.tolerance > 0.0, "hessian estimator: give a complexity or a tolerance");
  REBAY_CHECK(o.p >= 1.0, "hessian estimator: p must be >= 1, got " << o.p);
  const VertexGraph graph = vertex_graph(mesh);
  const std::vector<double> area = lumped_areas(mesh);
  const std::vector<double> h_old = mean_edge_lengths(mesh, graph);
  const std::size_t n = mesh.points.size();

  // lambda = max over sensors of max |eig H_s| / scale_s.
  std::vector<double> lambda(n, 0.0);
  for (const SensorField& s : sensors) {
    const RecoveredDerivatives d = recover_derivatives(mesh, graph, s.values);
    for (std::size_t i = 0; i < n; ++i) lambda[i] = std::max(lambda[i], max_abs_eigenvalue(d.hessian[i]) / s.scale);
  }
  double lambda_max = 0.0;
  for (double l : lambda) lambda_max = std::max(lambda_max, l);
  REBAY_CHECK(lambda_max > 0.0 && std::isfinite(lambda_max),
              "hessian estimator: the recovered Hessians are all zero (or not finite): the sensor fields are "
              "linear; nothing to adapt to");
  const double floor = 1e-12 * lambda_max;
  for (double& l : lambda) l = std::max(l, floor);

  SizeEstimate out;
  const double q = o.p / (o.p + 1.0), e = 0.5 * q;  // h = C lambda^(-e), e = p / (2p + 2)
  double integral = 0.0, error_p = 0.0;
  out.indicator.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(area[i] > 0.0)) continue;
    integral += area[i] * std::pow(lambda[i], q);
    out.indicator[i] = lambda[i] * h_old[i] * h_old[i] / 8.0;
    error_p += area[i] * std::pow(out.indicator[i], o.p);
  }
  out.estimated_error = std::pow(error_p, 1.0 / o.p);
  out.target_vertices = o.complexity > 0.0
                            ? o.complexity
                            : std::pow(integral, 1.0 / q) / (4.0 * std::sqrt(3.0) * o.tolerance);
  REBAY_CHECK(out.target_vertices <= o.max_points,
              "hessian estimator: the tolerance " << o.tolerance << " asks for " << out.target_vertices
                                                  << " vertices, more than max_points = " << o.max_points
                                                  << "; raise the tolerance or max_points");
  const std::vector<char> used = used_vertices(mesh);
  std::vector<double> base(n);  // lambda^(-e)
  for (std::size_t i = 0; i < n; ++i) base[i] = std::pow(lambda[i], -e);
  const auto size_at = [&](std::size_t i, double c) { return clamp_size(c * base[i], o, i); };
  const double c0 = std::sqrt(kVertexDensity * integral / out.target_vertices);
  out.constant = normalise(mesh, graph, used, o.gradation, out.target_vertices, c0, size_at);
  // Isolated points (in no triangle) keep h = 1: never interpolated.
  out.h = nodal_sizes(mesh, graph, used, o.gradation, out.constant, size_at);
  out.predicted_vertices = predicted_vertex_count(mesh, out.h);
  return out;
}

SizeEstimate loehner_sizes(const Mesh2& mesh, std::span<const SensorField> sensors, const EstimateOptions& o) {
  check_sensors(mesh, sensors, o);
  REBAY_CHECK(o.complexity > 0.0, "loehner estimator: needs a complexity (target vertex count)");
  REBAY_CHECK(o.refine_limit >= 1.0, "loehner estimator: refine_limit must be >= 1");
  const VertexGraph graph = vertex_graph(mesh);
  const std::vector<double> h_old = mean_edge_lengths(mesh, graph);
  const std::size_t n = mesh.points.size();
  SizeEstimate out;
  out.indicator.assign(n, 0.0);
  for (const SensorField& s : sensors) {
    const RecoveredDerivatives d = recover_derivatives(mesh, graph, s.values);
    for (Index i = 0; i < mesh.num_points(); ++i)
      for (const Index j : graph.of(i)) {
        const Vec2 edge = mesh.points[j] - mesh.points[i];
        const double second = std::fabs((d.gradient[j] - d.gradient[i]).dot(edge));
        const double first = std::fabs(d.gradient[i].dot(edge)) + std::fabs(d.gradient[j].dot(edge));
        const double noise = o.epsilon * (std::fabs(s.values[i]) + std::fabs(s.values[j]) + 2.0 * s.scale);
        const double denominator = first + noise;
        if (denominator > 0.0) out.indicator[i] = std::max(out.indicator[i], second / denominator);
      }
  }
  out.target_vertices = o.complexity;
  const std::vector<char> used = used_vertices(mesh);
  const auto size_at = [&](std::size_t i, double c) {
    const double ratio = std::clamp(c / std::max(out.indicator[i], 1e-3), 1.0 / o.refine_limit, o.refine_limit);
    return clamp_size(ratio * h_old[i], o, i);
  };
  out.constant = normalise(mesh, graph, used, o.gradation, out.target_vertices, 0.1, size_at);
  out.h = nodal_sizes(mesh, graph, used, o.gradation, out.constant, size_at);
  out.predicted_vertices = predicted_vertex_count(mesh, out.h);
  return out;
}

}  // namespace rebay
