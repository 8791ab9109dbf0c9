#include "adapt/nodal_gradation.hpp"

#include <cmath>
#include <queue>

namespace rebay {

namespace {

std::vector<double> propagate(const Mesh2& mesh, const VertexGraph& graph, std::span<const double> h, double g) {
  std::vector<double> out(h.begin(), h.end());
  using Item = std::pair<double, Index>;  // (size, vertex), smallest first
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (Index v = 0; v < mesh.num_points(); ++v)
    if (!graph.of(v).empty()) queue.emplace(out[v], v);
  while (!queue.empty()) {
    const auto [hv, v] = queue.top();
    queue.pop();
    if (hv > out[v]) continue;  // stale
    for (const Index w : graph.of(v)) {
      const double candidate = hv + g * (mesh.points[w] - mesh.points[v]).norm();
      if (candidate < out[w]) {
        out[w] = candidate;
        queue.emplace(candidate, w);
      }
    }
  }
  return out;
}

}  // namespace

double max_triangle_gradient(const Mesh2& mesh, std::span<const double> h) {
  double worst = 0.0;
  for (Index t = 0; t < mesh.num_triangles(); ++t) {
    const Index a = mesh.tri2vert[3 * t], b = mesh.tri2vert[3 * t + 1], c = mesh.tri2vert[3 * t + 2];
    const Vec2 e1 = mesh.points[b] - mesh.points[a], e2 = mesh.points[c] - mesh.points[a];
    const double det = e1.x() * e2.y() - e1.y() * e2.x();
    if (!(std::fabs(det) > 0.0)) continue;
    const double d1 = h[b] - h[a], d2 = h[c] - h[a];
    const Vec2 grad((d1 * e2.y() - d2 * e1.y()) / det, (e1.x() * d2 - e2.x() * d1) / det);
    worst = std::max(worst, grad.norm());
  }
  return worst;
}

std::vector<double> grade_nodal_sizes(const Mesh2& mesh, const VertexGraph& graph, std::span<const double> h,
                                      double g) {
  if (!(g > 0.0)) return {h.begin(), h.end()};
  double g_edge = g;
  std::vector<double> out;
  for (int attempt = 0; attempt < 20; ++attempt) {
    out = propagate(mesh, graph, h, g_edge);
    const double worst = max_triangle_gradient(mesh, out);
    if (worst <= g) break;
    g_edge *= 0.999 * g / worst;
  }
  return out;
}

}  // namespace rebay
