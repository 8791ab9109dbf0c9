#include "euler2d/flow_fields.hpp"

#include <cmath>

namespace rebay::euler2d {

FlowFields flow_fields(const std::vector<State>& w, const EulerOptions& o) {
  const State w_inf = free_stream_primitive(o.gamma, o.mach, o.alpha_deg);
  const double p_inf = w_inf[3], rho_inf = w_inf[0];
  const double q_inf = 0.5 * rho_inf * o.mach * o.mach;
  FlowFields f;
  const std::size_t n = w.size();
  f.density.resize(n);
  f.velocity.resize(n);
  f.pressure.resize(n);
  f.mach.resize(n);
  f.entropy.resize(n);
  f.pressure_coefficient.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const State& s = w[i];
    f.density[i] = s[0];
    f.velocity[i] = Vec2(s[1], s[2]);
    f.pressure[i] = s[3];
    f.mach[i] = std::sqrt(s[1] * s[1] + s[2] * s[2]) / sound_speed(s, o.gamma);
    f.entropy[i] = (s[3] / p_inf) * std::pow(rho_inf / s[0], o.gamma) - 1.0;
    f.pressure_coefficient[i] = (s[3] - p_inf) / q_inf;
  }
  return f;
}

AeroCoefficients aero_coefficients(const DualMesh& d, const std::vector<Vec2>& x,
                                   const std::vector<State>& w, const std::vector<char>& marker_in_force,
                                   const EulerOptions& o) {
  const double p_inf = 1.0 / o.gamma;
  Vec2 force = Vec2::Zero();
  double moment_z = 0.0;  // counter-clockwise positive
  for (Index f = 0; f < d.num_bfaces(); ++f) {
    if (!marker_in_force[d.bface2marker[f]]) continue;
    const Index v = d.bface2vert[f];
    // The fluid pushes on the body along the domain's outward normal.
    const Vec2 df = (w[v][3] - p_inf) * d.bface_normal[f];
    force += df;
    // Centre of the half edge: bfaces 2k and 2k+1 are the two halves of boundary edge k.
    const Vec2 centre = 0.75 * x[v] + 0.25 * x[d.bface2vert[f ^ 1]];
    const Vec2 r = centre - o.moment_centre;
    moment_z += r.x() * df.y() - r.y() * df.x();
  }
  const double a = o.alpha_deg * 3.14159265358979323846 / 180.0;
  const double q = 0.5 * o.mach * o.mach;  // rho_inf = 1
  AeroCoefficients c;
  c.force = force;
  c.cl = (-std::sin(a) * force.x() + std::cos(a) * force.y()) / (q * o.ref_length);
  c.cd = (std::cos(a) * force.x() + std::sin(a) * force.y()) / (q * o.ref_length);
  c.cm = -moment_z / (q * o.ref_length * o.ref_length);
  return c;
}

}  // namespace rebay::euler2d
