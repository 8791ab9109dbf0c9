#include "euler2d/boundary_conditions.hpp"

#include <cmath>

namespace rebay::euler2d {

State far_field_state(const State& w_in, const State& w_inf, const Vec2& n, double gamma) {
  const Vec2 nu = n / n.norm();
  const double c_in = sound_speed(w_in, gamma);
  const double un_in = w_in[1] * nu.x() + w_in[2] * nu.y();
  if (un_in <= -c_in) return w_inf;  // supersonic inflow
  if (un_in >= c_in) return w_in;    // supersonic outflow

  const double c_inf = sound_speed(w_inf, gamma);
  const double un_inf = w_inf[1] * nu.x() + w_inf[2] * nu.y();
  const double r_out = un_in + 2.0 * c_in / (gamma - 1.0);   // leaves the domain
  const double r_in = un_inf - 2.0 * c_inf / (gamma - 1.0);  // enters the domain
  const double un_b = 0.5 * (r_out + r_in);
  const double c_b = 0.25 * (gamma - 1.0) * (r_out - r_in);

  const State& upwind = un_b > 0.0 ? w_in : w_inf;  // outflow: interior entropy and tangential u
  const double entropy = upwind[3] / std::pow(upwind[0], gamma);
  const double un_up = upwind[1] * nu.x() + upwind[2] * nu.y();
  const double rho_b = std::pow(c_b * c_b / (gamma * entropy), 1.0 / (gamma - 1.0));
  const double p_b = rho_b * c_b * c_b / gamma;
  return State(rho_b, upwind[1] + (un_b - un_up) * nu.x(), upwind[2] + (un_b - un_up) * nu.y(), p_b);
}

State vortex_far_field_state(const Vec2& x, const Vec2& centre, double circulation, double gamma, double mach,
                             double alpha_deg) {
  const double alpha = alpha_deg * 3.14159265358979323846 / 180.0;
  const Vec2 r = x - centre;
  const double theta = std::atan2(r.y(), r.x());
  const double s = std::sin(theta - alpha);
  const double f = circulation * std::sqrt(1.0 - mach * mach) /
                   (2.0 * 3.14159265358979323846 * r.norm() * (1.0 - mach * mach * s * s));
  const double u = mach * std::cos(alpha) + f * std::sin(theta);
  const double v = mach * std::sin(alpha) - f * std::cos(theta);
  // Free-stream total enthalpy (c_inf = 1) and entropy (p = rho^gamma / gamma).
  const double c2 = (gamma - 1.0) * (1.0 / (gamma - 1.0) + 0.5 * mach * mach - 0.5 * (u * u + v * v));
  const double rho = std::pow(c2, 1.0 / (gamma - 1.0));
  return State(rho, u, v, rho * c2 / gamma);
}

State boundary_flux(BcKind kind, const State& w_in, const State& w_inf, const Vec2& n, double gamma) {
  switch (kind) {
    case BcKind::slip_wall:
    case BcKind::symmetry: return State(0.0, w_in[3] * n.x(), w_in[3] * n.y(), 0.0);
    case BcKind::far_field: return physical_flux(far_field_state(w_in, w_inf, n, gamma), n, gamma);
    case BcKind::supersonic_inflow: return physical_flux(w_inf, n, gamma);
    case BcKind::supersonic_outflow: return physical_flux(w_in, n, gamma);
  }
  return State::Zero();
}

}  // namespace rebay::euler2d
