#include "adapt/solution_transfer.hpp"

#include <cmath>

#include "adapt/mesh_topology.hpp"
#include "adapt/point_locator.hpp"
#include "core/error.hpp"

namespace rebay {

namespace {

std::vector<double> interpolate_at_points(const PointLocator& locator, std::span<const double> values,
                                          int components, const Mesh2& to) {
  const std::size_t nc = static_cast<std::size_t>(components);
  std::vector<double> out(to.points.size() * nc, 0.0);
  for (std::size_t i = 0; i < to.points.size(); ++i)
    locator.interpolate(locator.locate(to.points[i]), values, components, std::span<double>(&out[i * nc], nc));
  return out;
}

// Centroids (barycentric) and weights (fractions of the area) of the 4^levels sub-triangles of the
// reference triangle, by recursive midpoint subdivision.
void subdivision_rule(int levels, std::vector<std::array<double, 3>>& points, std::vector<double>& weights) {
  using Tri = std::array<std::array<double, 3>, 3>;
  std::vector<Tri> tris{Tri{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}};
  auto mid = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
  };
  for (int l = 0; l < levels; ++l) {
    std::vector<Tri> next;
    for (const Tri& t : tris) {
      const auto ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({ab, t[1], bc});
      next.push_back({ca, bc, t[2]});
      next.push_back({ab, bc, ca});
    }
    tris = std::move(next);
  }
  points.clear();
  weights.assign(tris.size(), 1.0 / static_cast<double>(tris.size()));
  for (const Tri& t : tris)
    points.push_back({(t[0][0] + t[1][0] + t[2][0]) / 3.0, (t[0][1] + t[1][1] + t[2][1]) / 3.0,
                      (t[0][2] + t[1][2] + t[2][2]) / 3.0});
}

}  // namespace

std::vector<double> integrate_nodal(const Mesh2& mesh, std::span<const double> values, int components) {
  const std::vector<double> area = lumped_areas(mesh);
  const std::size_t nc = static_cast<std::size_t>(components);
  std::vector<double> total(nc, 0.0);
  for (std::size_t i = 0; i < area.size(); ++i)
    for (std::size_t c = 0; c < nc; ++c) total[c] += area[i] * values[i * nc + c];
  return total;
}

std::vector<double> transfer_nodal(const Mesh2& from, std::span<const double> values, int components,
                                   const Mesh2& to, const TransferOptions& options) {
  REBAY_CHECK(components >= 1, "solution transfer: components must be >= 1");
  const std::size_t nc = static_cast<std::size_t>(components);
  REBAY_CHECK(values.size() == from.points.size() * nc,
              "solution transfer: " << values.size() << " values for " << from.points.size() << " points x "
                                    << components << " components");
  const PointLocator locator(from);
  if (options.method == TransferMethod::interpolate) return interpolate_at_points(locator, values, components, to);

  // Lumped L2 projection onto the new P1 space.
  std::vector<std::array<double, 3>> rule;
  std::vector<double> weights;
  subdivision_rule(options.levels, rule, weights);
  const std::vector<double> mass = lumped_areas(to);
  std::vector<double> out(to.points.size() * nc, 0.0), sample(nc);
  for (Index t = 0; t < to.num_triangles(); ++t) {
    const Index* v = &to.tri2vert[3 * t];
    const double area = triangle_area(to, t);
    for (std::size_t q = 0; q < rule.size(); ++q) {
      const auto& b = rule[q];
      const Vec2 x = b[0] * to.points[v[0]] + b[1] * to.points[v[1]] + b[2] * to.points[v[2]];
      locator.interpolate(locator.locate(x), values, components, sample);
      for (int k = 0; k < 3; ++k)
        for (std::size_t c = 0; c < nc; ++c)
          out[static_cast<std::size_t>(v[k]) * nc + c] += area * weights[q] * b[k] * sample[c];
    }
  }
  for (std::size_t i = 0; i < to.points.size(); ++i)
    for (std::size_t c = 0; c < nc; ++c)
      if (mass[i] > 0.0) out[i * nc + c] /= mass[i];
  // Exact conservation: add D |u_i| / sum_j A_j |u_j| to each component (keeps signs for small D).
  const std::vector<double> old_total = integrate_nodal(from, values, components);
  const std::vector<double> new_total = integrate_nodal(to, out, components);
  for (std::size_t c = 0; c < nc; ++c) {
    double abs_total = 0.0;
    for (std::size_t i = 0; i < to.points.size(); ++i) abs_total += mass[i] * std::fabs(out[i * nc + c]);
    if (!(abs_total > 0.0)) continue;
    const double d = (old_total[c] - new_total[c]) / abs_total;
    for (std::size_t i = 0; i < to.points.size(); ++i) out[i * nc + c] += d * std::fabs(out[i * nc + c]);
  }
  return out;
}

}  // namespace rebay
