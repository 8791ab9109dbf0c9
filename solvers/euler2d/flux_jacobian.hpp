// Jacobians of the first-order fluxes with respect to the conservative nodal states, for the
// implicit scheme: exact up to the finite-difference error (forward differences, step
// 1e-7 * scale per component), for any of the three numerical fluxes and the far-field boundary;
// analytic for the wall flux.
#pragma once

#include "euler2d/euler_options.hpp"
#include "euler2d/gas_state.hpp"
#include "euler2d/numerical_flux.hpp"

namespace rebay::euler2d {

// dl = dF/dU_l, dr = dF/dU_r of F(W(U_l), W(U_r), n). wl, wr are W(ul), W(ur).
void numerical_flux_jacobians(FluxScheme scheme, const State& ul, const State& ur, const State& wl,
                              const State& wr, const Vec2& n, const FluxParams& p, Block& dl, Block& dr);

// d F_b / d U_in of boundary_flux().
Block boundary_flux_jacobian(BcKind kind, const State& u_in, const State& w_in, const State& w_inf,
                             const Vec2& n, double gamma);

}  // namespace rebay::euler2d
