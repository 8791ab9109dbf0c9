#include "euler2d/reconstruction.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace rebay::euler2d {

LeastSquaresGradient::LeastSquaresGradient(const DualMesh& dual, const std::vector<Vec2>& x) {
  const Index ne = dual.num_edges(), nv = dual.num_vertices;
  edge_d_.resize(ne);
  edge_w_.resize(ne);
  for (Index e = 0; e < ne; ++e) {
    edge_d_[e] = x[dual.edge2vert[2 * e + 1]] - x[dual.edge2vert[2 * e]];
    edge_w_[e] = 1.0 / edge_d_[e].squaredNorm();
  }
  vertex_inverse_.resize(nv);
  for (Index v = 0; v < nv; ++v) {
    Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
    for (Index k = dual.vert2edge_offset[v]; k < dual.vert2edge_offset[v + 1]; ++k) {
      const Index e = dual.vert2edge[k];
      m += edge_w_[e] * edge_d_[e] * edge_d_[e].transpose();
    }
    vertex_inverse_[v] = m.inverse();
  }
  edge_term_.resize(ne);
}

void LeastSquaresGradient::compute(const DualMesh& dual, const std::vector<State>& w,
                                   std::vector<Gradient>& grad, const Executor& ex) const {
  ex.for_chunks(dual.num_edges(), [&](Index begin, Index end) {
    for (Index e = begin; e < end; ++e) {
      const State dw = w[dual.edge2vert[2 * e + 1]] - w[dual.edge2vert[2 * e]];
      edge_term_[e] = edge_w_[e] * dw * edge_d_[e].transpose();
    }
  });
  grad.resize(dual.num_vertices);
  ex.for_chunks(dual.num_vertices, [&](Index begin, Index end) {
    for (Index v = begin; v < end; ++v) {
      Gradient b = Gradient::Zero();
      for (Index k = dual.vert2edge_offset[v]; k < dual.vert2edge_offset[v + 1]; ++k)
        b += edge_term_[dual.vert2edge[k]];
      grad[v] = b * vertex_inverse_[v];  // M symmetric: (M^-1 b^T)^T = b M^-1
    }
  });
}

void venkatakrishnan_limiter(const DualMesh& dual, const std::vector<Vec2>& edge_d,
                             const std::vector<State>& w, const std::vector<Gradient>& grad,
                             Limiter kind, double k, std::vector<State>& phi, const Executor& ex) {
  phi.resize(dual.num_vertices);
  // Wang: eps^2 per variable from the global range (min and max are exact, so order-independent).
  State wang_eps2 = State::Zero();
  if (kind == Limiter::venkatakrishnan_wang) {
    State lo = w[0], hi = w[0];
    for (const State& x : w) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    wang_eps2 = (k * (hi - lo)).cwiseAbs2();
  }
  ex.for_chunks(dual.num_vertices, [&](Index begin, Index end) {
    for (Index v = begin; v < end; ++v) {
      State w_max = w[v], w_min = w[v];
      for (Index j = dual.vert2edge_offset[v]; j < dual.vert2edge_offset[v + 1]; ++j) {
        const State& wo = w[dual.other(dual.vert2edge[j], v)];
        w_max = w_max.cwiseMax(wo);
        w_min = w_min.cwiseMin(wo);
      }
      const State d_max = w_max - w[v], d_min = w_min - w[v];
      const State eps2 = kind == Limiter::venkatakrishnan_wang
                             ? wang_eps2
                             : State::Constant(std::pow(k * std::sqrt(dual.dual_area[v]), 3.0));
      State f = State::Ones();
      for (Index j = dual.vert2edge_offset[v]; j < dual.vert2edge_offset[v + 1]; ++j) {
        const Index e = dual.vert2edge[j];
        const double half = dual.edge2vert[2 * e] == v ? 0.5 : -0.5;
        const State d2 = grad[v] * (half * edge_d[e]);
        for (int q = 0; q < 4; ++q) {
          if (d2[q] == 0.0) continue;
          const double d1 = d2[q] > 0.0 ? d_max[q] : d_min[q];
          const double num = d1 * d1 + eps2[q] + 2.0 * d1 * d2[q];
          const double den = d1 * d1 + 2.0 * d2[q] * d2[q] + d1 * d2[q] + eps2[q];
          f[q] = std::min(f[q], num / den);
        }
      }
      phi[v] = f.cwiseMax(0.0);
    }
  });
}

}  // namespace rebay::euler2d
