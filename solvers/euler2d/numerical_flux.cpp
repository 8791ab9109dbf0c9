#include "euler2d/numerical_flux.hpp"

#include <algorithm>
#include <cmath>

namespace rebay::euler2d {

// Roe's approximate Riemann solver (Roe 1981) in the face-normal frame, with Harten's entropy fix
// on the two acoustic waves: |lambda| -> (lambda^2 + delta^2) / (2 delta) when |lambda| < delta,
// delta = entropy_fix * c_roe.
State roe_flux(const State& wl, const State& wr, const Vec2& n, const FluxParams& p) {
  const double g = p.gamma;
  const double area = n.norm();
  const double nx = n.x() / area, ny = n.y() / area;

  const double rl = wl[0], ul = wl[1], vl = wl[2], pl = wl[3];
  const double rr = wr[0], ur = wr[1], vr = wr[2], pr = wr[3];
  const double hl = g / (g - 1.0) * pl / rl + 0.5 * (ul * ul + vl * vl);
  const double hr = g / (g - 1.0) * pr / rr + 0.5 * (ur * ur + vr * vr);

  // Roe averages.
  const double sl = std::sqrt(rl), sr = std::sqrt(rr);
  const double inv = 1.0 / (sl + sr);
  const double rho = sl * sr;
  const double u = (sl * ul + sr * ur) * inv;
  const double v = (sl * vl + sr * vr) * inv;
  const double h = (sl * hl + sr * hr) * inv;
  const double q2 = u * u + v * v;
  const double c2 = std::max((g - 1.0) * (h - 0.5 * q2), 1e-14 * h);
  const double c = std::sqrt(c2);
  const double un = u * nx + v * ny;
  const double ut = -u * ny + v * nx;

  // Jumps.
  const double d_rho = rr - rl, d_p = pr - pl;
  const double d_un = (ur - ul) * nx + (vr - vl) * ny;
  const double d_ut = -(ur - ul) * ny + (vr - vl) * nx;

  // Wave strengths and speeds.
  const double a1 = (d_p - rho * c * d_un) / (2.0 * c2);
  const double a2 = d_rho - d_p / c2;
  const double a3 = rho * d_ut;
  const double a4 = (d_p + rho * c * d_un) / (2.0 * c2);
  double l1 = std::fabs(un - c), l4 = std::fabs(un + c);
  const double l23 = std::fabs(un);
  const double delta = p.entropy_fix * c;
  if (l1 < delta) l1 = 0.5 * (l1 * l1 + delta * delta) / delta;
  if (l4 < delta) l4 = 0.5 * (l4 * l4 + delta * delta) / delta;

  // Sum of |lambda_k| a_k r_k.
  const double w1 = l1 * a1, w2 = l23 * a2, w3 = l23 * a3, w4 = l4 * a4;
  State diss;
  diss[0] = w1 + w2 + w4;
  diss[1] = w1 * (u - c * nx) + w2 * u + w3 * (-ny) + w4 * (u + c * nx);
  diss[2] = w1 * (v - c * ny) + w2 * v + w3 * nx + w4 * (v + c * ny);
  diss[3] = w1 * (h - c * un) + w2 * 0.5 * q2 + w3 * ut + w4 * (h + c * un);

  const Vec2 nu(nx, ny);
  return area * (0.5 * (physical_flux(wl, nu, g) + physical_flux(wr, nu, g)) - 0.5 * diss);
}

// HLLC (Toro, Spruce and Speares 1994) with the Einfeldt/Roe wave-speed estimates of Batten et al.
State hllc_flux(const State& wl, const State& wr, const Vec2& n, const FluxParams& p) {
  const double g = p.gamma;
  const double area = n.norm();
  const Vec2 nu = n / area;

  const double rl = wl[0], pl = wl[3], rr = wr[0], pr = wr[3];
  const double unl = wl[1] * nu.x() + wl[2] * nu.y();
  const double unr = wr[1] * nu.x() + wr[2] * nu.y();
  const double cl = std::sqrt(g * pl / rl), cr = std::sqrt(g * pr / rr);
  const double hl = g / (g - 1.0) * pl / rl + 0.5 * (wl[1] * wl[1] + wl[2] * wl[2]);
  const double hr = g / (g - 1.0) * pr / rr + 0.5 * (wr[1] * wr[1] + wr[2] * wr[2]);
  const double sl_ = std::sqrt(rl), sr_ = std::sqrt(rr);
  const double inv = 1.0 / (sl_ + sr_);
  const double u = (sl_ * wl[1] + sr_ * wr[1]) * inv, v = (sl_ * wl[2] + sr_ * wr[2]) * inv;
  const double h = (sl_ * hl + sr_ * hr) * inv;
  const double c = std::sqrt(std::max((g - 1.0) * (h - 0.5 * (u * u + v * v)), 1e-14 * h));
  const double un = u * nu.x() + v * nu.y();

  const double s_l = std::min(unl - cl, un - c);
  const double s_r = std::max(unr + cr, un + c);
  if (s_l >= 0.0) return area * physical_flux(wl, nu, g);
  if (s_r <= 0.0) return area * physical_flux(wr, nu, g);

  const double ml = rl * (s_l - unl), mr = rr * (s_r - unr);
  const double s_m = (pr - pl + ml * unl - mr * unr) / (ml - mr);

  auto star_flux = [&](const State& w, double s, double unk, double m) {
    // F* = F(W) + s (U* - U), U* the HLLC star state on that side.
    const State uk = conservative_from_primitive(w, g);
    const double rho_star = m / (s - s_m);
    State u_star;
    u_star[0] = rho_star;
    u_star[1] = rho_star * (w[1] + (s_m - unk) * nu.x());
    u_star[2] = rho_star * (w[2] + (s_m - unk) * nu.y());
    u_star[3] = rho_star * (uk[3] / w[0] + (s_m - unk) * (s_m + w[3] / m));
    return State(physical_flux(w, nu, g) + s * (u_star - uk));
  };
  if (s_m >= 0.0) return area * star_flux(wl, s_l, unl, ml);
  return area * star_flux(wr, s_r, unr, mr);
}

// Rusanov (local Lax-Friedrichs): central flux plus the largest wave speed times the jump.
State rusanov_flux(const State& wl, const State& wr, const Vec2& n, const FluxParams& p) {
  const double g = p.gamma;
  const double area = n.norm();
  const Vec2 nu = n / area;
  const double unl = wl[1] * nu.x() + wl[2] * nu.y();
  const double unr = wr[1] * nu.x() + wr[2] * nu.y();
  const double lambda =
      std::max(std::fabs(unl) + std::sqrt(g * wl[3] / wl[0]), std::fabs(unr) + std::sqrt(g * wr[3] / wr[0]));
  const State jump = conservative_from_primitive(wr, g) - conservative_from_primitive(wl, g);
  return area * (0.5 * (physical_flux(wl, nu, g) + physical_flux(wr, nu, g)) - 0.5 * lambda * jump);
}

}  // namespace rebay::euler2d
