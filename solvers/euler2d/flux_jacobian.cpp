#include "euler2d/flux_jacobian.hpp"

#include <algorithm>
#include <cmath>

#include "euler2d/boundary_conditions.hpp"

namespace rebay::euler2d {

namespace {

double fd_step(const State& u, int k) {
  const double scale = std::max(std::fabs(u[k]), 1e-2 * (std::fabs(u[0]) + std::fabs(u[3])));
  return 1e-7 * scale;
}

}  // namespace

void numerical_flux_jacobians(FluxScheme scheme, const State& ul, const State& ur, const State& wl,
                              const State& wr, const Vec2& n, const FluxParams& p, Block& dl, Block& dr) {
  const State f0 = numerical_flux(scheme, wl, wr, n, p);
  for (int k = 0; k < 4; ++k) {
    State up = ul;
    const double h = fd_step(ul, k);
    up[k] += h;
    dl.col(k) = (numerical_flux(scheme, primitive_from_conservative(up, p.gamma), wr, n, p) - f0) / h;
  }
  for (int k = 0; k < 4; ++k) {
    State up = ur;
    const double h = fd_step(ur, k);
    up[k] += h;
    dr.col(k) = (numerical_flux(scheme, wl, primitive_from_conservative(up, p.gamma), n, p) - f0) / h;
  }
}

Block boundary_flux_jacobian(BcKind kind, const State& u_in, const State& w_in, const State& w_inf,
                             const Vec2& n, double gamma) {
  Block j = Block::Zero();
  switch (kind) {
    case BcKind::slip_wall:
    case BcKind::symmetry: {
      // F = (0, p n, 0), dp/dU = (gamma - 1) (q^2 / 2, -u, -v, 1).
      const double g1 = gamma - 1.0;
      const Eigen::RowVector4d dp(g1 * 0.5 * (w_in[1] * w_in[1] + w_in[2] * w_in[2]), -g1 * w_in[1],
                                  -g1 * w_in[2], g1);
      j.row(1) = n.x() * dp;
      j.row(2) = n.y() * dp;
      return j;
    }
    case BcKind::supersonic_inflow: return j;
    case BcKind::far_field:
    case BcKind::supersonic_outflow: {
      const State f0 = boundary_flux(kind, w_in, w_inf, n, gamma);
      for (int k = 0; k < 4; ++k) {
        State up = u_in;
        const double h = fd_step(u_in, k);
        up[k] += h;
        j.col(k) = (boundary_flux(kind, primitive_from_conservative(up, gamma), w_inf, n, gamma) - f0) / h;
      }
      return j;
    }
  }
  return j;
}

}  // namespace rebay::euler2d
