#include "adapt/recovery.hpp"

#include <algorithm>
#include <cmath>

namespace rebay {

namespace {

// The patch of vertex v: its neighbours, and their neighbours when needed (see the header).
void patch_of(const VertexGraph& graph, const std::vector<char>& on_boundary, Index v,
              std::vector<Index>& patch, std::vector<Index>& seen_stamp, Index stamp) {
  patch.clear();
  seen_stamp[v] = stamp;
  for (const Index w : graph.of(v)) {
    seen_stamp[w] = stamp;
    patch.push_back(w);
  }
  if (patch.size() >= 7 && !on_boundary[v]) return;
  const std::size_t first_ring = patch.size();
  for (std::size_t k = 0; k < first_ring; ++k)
    for (const Index w : graph.of(patch[k]))
      if (seen_stamp[w] != stamp) {
        seen_stamp[w] = stamp;
        patch.push_back(w);
      }
}

}  // namespace

double max_abs_eigenvalue(const Eigen::Matrix2d& h) {
  const double mean = 0.5 * (h(0, 0) + h(1, 1));
  const double half_diff = 0.5 * (h(0, 0) - h(1, 1));
  const double radius = std::sqrt(half_diff * half_diff + h(0, 1) * h(0, 1));
  return std::fabs(mean) + radius;
}

RecoveredDerivatives recover_derivatives(const Mesh2& mesh, const VertexGraph& graph,
                                         std::span<const double> values) {
  const Index n = mesh.num_points();
  RecoveredDerivatives out;
  out.gradient.assign(static_cast<std::size_t>(n), Vec2::Zero());
  out.hessian.assign(static_cast<std::size_t>(n), Eigen::Matrix2d::Zero());
  const std::vector<char> on_boundary = boundary_vertices(mesh);
  std::vector<Index> patch, stamp(static_cast<std::size_t>(n), -1);
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  for (Index v = 0; v < n; ++v) {
    if (graph.of(v).empty()) continue;
    patch_of(graph, on_boundary, v, patch, stamp, v);
    const Vec2& x0 = mesh.points[v];
    double scale = 0.0;
    for (const Index w : patch) scale = std::max(scale, (mesh.points[w] - x0).norm());
    if (!(scale > 0.0)) continue;
    const Eigen::Index m = static_cast<Eigen::Index>(patch.size());
    a.resize(m, 5);
    b.resize(m);
    for (Eigen::Index r = 0; r < m; ++r) {
      const Index w = patch[static_cast<std::size_t>(r)];
      const Vec2 d = (mesh.points[w] - x0) / scale;
      const double weight = 1.0 / std::max(d.norm(), 1e-12);
      a.row(r) << d.x(), d.y(), 0.5 * d.x() * d.x(), d.x() * d.y(), 0.5 * d.y() * d.y();
      a.row(r) *= weight;
      b(r) = weight * (values[w] - values[v]);
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
    if (m >= 5 && qr.rank() == 5) {
      const Eigen::VectorXd c = qr.solve(b);
      out.gradient[v] = Vec2(c(0), c(1)) / scale;
      out.hessian[v] << c(2), c(3), c(3), c(4);
      out.hessian[v] /= scale * scale;
    } else {
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> linear(a.leftCols(2));
      const Eigen::VectorXd c = linear.solve(b);
      out.gradient[v] = Vec2(c(0), c(1)) / scale;
    }
  }
  return out;
}

}  // namespace rebay
