// Numerical fluxes across a median-dual face: Roe (Harten's entropy fix), HLLC, Rusanov.
//
// All take primitive states W = (rho, u, v, p) on the left (the cell the normal leaves) and on the
// right, and an integrated normal n (|n| = face length). Each is consistent: F(W, W, n) equals the
// physical flux F(W) . n.
#pragma once

#include "euler2d/euler_options.hpp"
#include "euler2d/gas_state.hpp"

namespace rebay::euler2d {

struct FluxParams {
  double gamma = 1.4;
  double entropy_fix = 0.1;
};

State roe_flux(const State& wl, const State& wr, const Vec2& n, const FluxParams& p);
State hllc_flux(const State& wl, const State& wr, const Vec2& n, const FluxParams& p);
State rusanov_flux(const State& wl, const State& wr, const Vec2& n, const FluxParams& p);

inline State numerical_flux(FluxScheme scheme, const State& wl, const State& wr, const Vec2& n,
                            const FluxParams& p) {
  switch (scheme) {
    case FluxScheme::roe: return roe_flux(wl, wr, n, p);
    case FluxScheme::hllc: return hllc_flux(wl, wr, n, p);
    case FluxScheme::rusanov: return rusanov_flux(wl, wr, n, p);
  }
  return roe_flux(wl, wr, n, p);
}

// Spectral radius (|u.n| + c |n|) of the face at the mean of the two states, for the time step.
inline double face_spectral_radius(const State& wl, const State& wr, const Vec2& n, double gamma) {
  const State w = 0.5 * (wl + wr);
  const double un = w[1] * n.x() + w[2] * n.y();
  return std::fabs(un) + std::sqrt(gamma * w[3] / w[0]) * n.norm();
}

}  // namespace rebay::euler2d
