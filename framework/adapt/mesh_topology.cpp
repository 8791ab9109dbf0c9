#include "adapt/mesh_topology.hpp"

#include <algorithm>

namespace rebay {

VertexGraph vertex_graph(const Mesh2& mesh) {
  const Index n = mesh.num_points();
  std::vector<std::vector<Index>> lists(static_cast<std::size_t>(n));
  for (Index t = 0; t < mesh.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Index a = mesh.tri2vert[3 * t + k], b = mesh.tri2vert[3 * t + (k + 1) % 3];
      lists[a].push_back(b);
      lists[b].push_back(a);
    }
  VertexGraph g;
  g.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  for (Index v = 0; v < n; ++v) {
    auto& l = lists[v];
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    g.offsets[v + 1] = g.offsets[v] + static_cast<Index>(l.size());
  }
  g.neighbours.reserve(static_cast<std::size_t>(g.offsets[n]));
  for (const auto& l : lists) g.neighbours.insert(g.neighbours.end(), l.begin(), l.end());
  return g;
}

double triangle_area(const Mesh2& mesh, Index t) {
  const Vec2& a = mesh.points[mesh.tri2vert[3 * t]];
  const Vec2& b = mesh.points[mesh.tri2vert[3 * t + 1]];
  const Vec2& c = mesh.points[mesh.tri2vert[3 * t + 2]];
  return 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
}

std::vector<double> lumped_areas(const Mesh2& mesh) {
  std::vector<double> area(mesh.points.size(), 0.0);
  for (Index t = 0; t < mesh.num_triangles(); ++t) {
    const double a3 = triangle_area(mesh, t) / 3.0;
    for (int k = 0; k < 3; ++k) area[mesh.tri2vert[3 * t + k]] += a3;
  }
  return area;
}

std::vector<char> boundary_vertices(const Mesh2& mesh) {
  std::vector<char> on(mesh.points.size(), 0);
  for (const Index v : mesh.bedge2vert) on[v] = 1;
  return on;
}

std::vector<double> mean_edge_lengths(const Mesh2& mesh, const VertexGraph& graph) {
  std::vector<double> h(mesh.points.size(), 0.0);
  for (Index v = 0; v < mesh.num_points(); ++v) {
    const auto nb = graph.of(v);
    if (nb.empty()) continue;
    double sum = 0.0;
    for (const Index w : nb) sum += (mesh.points[w] - mesh.points[v]).norm();
    h[v] = sum / static_cast<double>(nb.size());
  }
  return h;
}

}  // namespace rebay
