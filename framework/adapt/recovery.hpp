// Recovery of nodal gradients and Hessians of a P1 field by local least squares: at each vertex i,
// the quadratic
//
//   u(x) ~ u_i + g . d + (1/2) d^T H d,      d = x - x_i,
//
// is fitted to the values at its neighbours (weights 1 / |d|) - the edge neighbours, or the
// neighbours of neighbours too where those are fewer than 7 or i is on the boundary (a one-sided
// patch). The five unknowns (g, H) are solved by column-pivoting QR on coordinates scaled by the
// patch size. Quadratic fields are recovered exactly (the property the estimator test checks); a
// rank-deficient patch falls back to a linear fit (H = 0).
#pragma once

#include <span>
#include <vector>

#include <Eigen/Dense>

#include "adapt/mesh_topology.hpp"

namespace rebay {

struct RecoveredDerivatives {
  std::vector<Vec2> gradient;              // per vertex
  std::vector<Eigen::Matrix2d> hessian;    // per vertex, symmetric
};

RecoveredDerivatives recover_derivatives(const Mesh2& mesh, const VertexGraph& graph,
                                         std::span<const double> values);

// max |eigenvalue| of a symmetric 2 x 2 matrix: the isotropic reduction of a Hessian.
double max_abs_eigenvalue(const Eigen::Matrix2d& h);

}  // namespace rebay
