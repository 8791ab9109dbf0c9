// Ideal-gas states of the 2D Euler equations and the physical flux.
//
// A State holds either conservative variables U = (rho, rho u, rho v, rho E) or primitive variables
// W = (rho, u, v, p); the name of the variable says which. Non-dimensional free-stream scaling
// (euler_options.hpp): rho_inf = 1, c_inf = 1, p_inf = 1 / gamma, |u_inf| = Mach.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "core/types.hpp"

namespace rebay::euler2d {

using State = Eigen::Vector4d;
using Block = Eigen::Matrix4d;  // one 4x4 block of a Jacobian

inline State primitive_from_conservative(const State& u, double gamma) {
  const double rho = u[0];
  const double vx = u[1] / rho, vy = u[2] / rho;
  return State(rho, vx, vy, (gamma - 1.0) * (u[3] - 0.5 * rho * (vx * vx + vy * vy)));
}

inline State conservative_from_primitive(const State& w, double gamma) {
  const double rho = w[0];
  return State(rho, rho * w[1], rho * w[2],
               w[3] / (gamma - 1.0) + 0.5 * rho * (w[1] * w[1] + w[2] * w[2]));
}

inline double sound_speed(const State& w, double gamma) { return std::sqrt(gamma * w[3] / w[0]); }

// Physical flux F(W) . n for a (not necessarily unit) normal n.
inline State physical_flux(const State& w, const Vec2& n, double gamma) {
  const double rho = w[0], u = w[1], v = w[2], p = w[3];
  const double un = u * n.x() + v * n.y();
  const double rho_h = gamma / (gamma - 1.0) * p + 0.5 * rho * (u * u + v * v);  // rho E + p
  return State(rho * un, rho * u * un + p * n.x(), rho * v * un + p * n.y(), rho_h * un);
}

// The free stream in the non-dimensional scaling above.
inline State free_stream_primitive(double gamma, double mach, double alpha_deg) {
  const double a = alpha_deg * 3.14159265358979323846 / 180.0;
  return State(1.0, mach * std::cos(a), mach * std::sin(a), 1.0 / gamma);
}

// A usable state: finite, positive density and pressure (primitive variables).
inline bool is_physical(const State& w) {
  return std::isfinite(w[0]) && std::isfinite(w[1]) && std::isfinite(w[2]) &&
         std::isfinite(w[3]) && w[0] > 0.0 && w[3] > 0.0;
}

}  // namespace rebay::euler2d
