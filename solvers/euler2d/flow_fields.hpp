// Derived nodal fields of a solution and the aerodynamic coefficients on the wall markers.
#pragma once

#include <vector>

#include "euler2d/dual_mesh.hpp"
#include "euler2d/euler_options.hpp"
#include "euler2d/gas_state.hpp"

namespace rebay::euler2d {

// Per vertex, in the non-dimensional scaling of euler_options.hpp.
struct FlowFields {
  std::vector<double> density;
  std::vector<Vec2> velocity;
  std::vector<double> pressure;
  std::vector<double> mach;
  std::vector<double> entropy;               // (p / p_inf) (rho_inf / rho)^gamma - 1
  std::vector<double> pressure_coefficient;  // (p - p_inf) / (rho_inf |u_inf|^2 / 2)
};

FlowFields flow_fields(const std::vector<State>& w, const EulerOptions& options);

// Pressure forces on the selected markers, from the wall-vertex pressures integrated over the
// boundary faces (the same pressures the wall flux uses). force is the force on the body per unit
// span; cl, cd along the free-stream normal and direction; cm about options.moment_centre, positive
// nose-up (clockwise in the x-y plane), all divided by (rho_inf |u_inf|^2 / 2) ref_length (^2 for cm).
struct AeroCoefficients {
  double cl = 0.0;
  double cd = 0.0;
  double cm = 0.0;
  Vec2 force = Vec2::Zero();
};

AeroCoefficients aero_coefficients(const DualMesh& dual, const std::vector<Vec2>& points,
                                   const std::vector<State>& w, const std::vector<char>& marker_in_force,
                                   const EulerOptions& options);

}  // namespace rebay::euler2d
