// Second-order MUSCL reconstruction on the median dual: weighted least-squares nodal gradients and
// the Venkatakrishnan limiter, both on the primitive variables (rho, u, v, p).
#pragma once

#include <vector>

#include "euler2d/dual_mesh.hpp"
#include "euler2d/euler_options.hpp"
#include "euler2d/executor.hpp"
#include "euler2d/gas_state.hpp"

namespace rebay::euler2d {

using Gradient = Eigen::Matrix<double, 4, 2>;  // row k: (d/dx, d/dy) of variable k

// Weighted least squares over the edge neighbours, weights 1/|x_j - x_i|^2:
//   grad_i = M_i^-1 sum_j w_ij d_ij (W_j - W_i),  M_i = sum_j w_ij d_ij d_ij^T.
// Exact for linear fields. M_i is invertible for every vertex of a valid triangulation (each vertex
// has two non-collinear neighbours). The edge terms are the same at both ends, so they are formed
// once per edge and gathered per vertex (deterministic).
class LeastSquaresGradient {
 public:
  LeastSquaresGradient() = default;
  LeastSquaresGradient(const DualMesh& dual, const std::vector<Vec2>& points);
  void compute(const DualMesh& dual, const std::vector<State>& w, std::vector<Gradient>& grad,
               const Executor& ex) const;
  // x_j - x_i of edge (i, j).
  const std::vector<Vec2>& edge_vector() const { return edge_d_; }

 private:
  std::vector<Vec2> edge_d_;
  std::vector<double> edge_w_;
  std::vector<Eigen::Matrix2d> vertex_inverse_;
  mutable std::vector<Gradient> edge_term_;
};

// Venkatakrishnan (1995) limiter per vertex and variable:
//   phi_i = min over edges of phi(D_max or D_min, D_2), D_2 = grad_i . (x_mid - x_i),
//   phi(D1, D2) = (D1^2 + eps^2 + 2 D1 D2) / (D1^2 + 2 D2^2 + D1 D2 + eps^2), capped at 1,
//   D_max/min from the edge neighbours and i itself; eps^2 = (K h_i)^3, h_i = sqrt(dual area)
//   (local form) or (K range)^2, range = max - min of the variable over the mesh (Wang's form).
// kind must not be Limiter::none.
void venkatakrishnan_limiter(const DualMesh& dual, const std::vector<Vec2>& edge_d,
                             const std::vector<State>& w, const std::vector<Gradient>& grad,
                             Limiter kind, double k, std::vector<State>& phi, const Executor& ex);

}  // namespace rebay::euler2d
