// Boundary fluxes of the vertex-centred scheme: a boundary vertex closes its dual cell with the
// flux through its boundary faces (half boundary edges), evaluated from the vertex state.
#pragma once

#include "euler2d/euler_options.hpp"
#include "euler2d/gas_state.hpp"
#include "euler2d/numerical_flux.hpp"

namespace rebay::euler2d {

// Far-field state from the Riemann invariants normal to the boundary (Blazek, Computational Fluid
// Dynamics, sec. 8.4 / Jameson-Baker): subsonic faces take the outgoing invariant
// u_n + 2c/(gamma-1) from the interior and the incoming one from the free stream, entropy and
// tangential velocity from the upwind side; supersonic faces take everything from the upwind side.
// n is the outward normal (any length).
State far_field_state(const State& w_in, const State& w_inf, const Vec2& n, double gamma);

// The far-field state corrected by the point vortex of the airfoil's circulation (Thomas and Salas
// 1986; Blazek sec. 8.4.2): at x, relative to the vortex centre (the moment centre),
//   u = u_inf + F sin(theta), v = v_inf - F cos(theta),
//   F = Gamma beta / (2 pi r (1 - M^2 sin^2(theta - alpha))),  Gamma = CL |u_inf| c / 2,
// beta = sqrt(1 - M^2), with the free-stream total enthalpy and entropy. Subsonic free streams only.
State vortex_far_field_state(const Vec2& x, const Vec2& centre, double circulation, double gamma, double mach,
                             double alpha_deg);

// Flux out of the domain through a boundary face with integrated outward normal n.
//   slip_wall, symmetry: (0, p n, 0);  far_field: F(W_b) . n with W_b = far_field_state;
//   supersonic_inflow: F(W_inf) . n;   supersonic_outflow: F(W_in) . n.
// w_inf is the outside state of the face (the free stream, or its vortex-corrected value).
State boundary_flux(BcKind kind, const State& w_in, const State& w_inf, const Vec2& n, double gamma);

}  // namespace rebay::euler2d
