// NACA 0012 at Mach 0.8 and 1.25 degrees (AGARD AR-211 case): lift, drag and the upper-surface
// shock within the acceptance bands of issue 5, on a coarse generated O-grid (128 x 48 points) and
// on the fixed-mesh acceptance case: about 1.1e4 points made by rebay's own mesher in the 50-chord
// far-field circle of cases/naca0012.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "euler2d/euler_solver.hpp"
#include "test_meshes.hpp"

namespace rebay::euler2d {
namespace {

// x/c where the surface Cp, sorted by x over the points of one side, crosses the sonic Cp* from
// below (suction) to above, aft of x/c = 0.2: the shock position.
double shock_position(const Mesh2& mesh, const std::vector<double>& cp, bool upper, double cp_star) {
  std::vector<std::pair<double, double>> side;
  for (Index f = 0; f < mesh.num_boundary_edges(); ++f) {
    if (mesh.marker_names[mesh.bedge2marker[f]] != "airfoil") continue;
    const Index v = mesh.bedge2vert[2 * f];
    if ((mesh.points[v].y() > 0.0) == upper) side.emplace_back(mesh.points[v].x(), cp[v]);
  }
  std::sort(side.begin(), side.end());
  double x_shock = -1.0;
  for (std::size_t k = 1; k < side.size(); ++k)
    if (side[k - 1].first > 0.2 && side[k - 1].second < cp_star && side[k].second >= cp_star) {
      const double t = (cp_star - side[k - 1].second) / (side[k].second - side[k - 1].second);
      x_shock = side[k - 1].first + t * (side[k].first - side[k - 1].first);
    }
  return x_shock;
}

// The case's flow (M 0.8, 1.25 degrees, wall "airfoil", far field "farfield") solved on `mesh`,
// with the coefficients and both shock positions (where Cp crosses the sonic Cp*).
struct NacaSolve {
  SolveReport report;
  AeroCoefficients c;
  double x_upper = -1.0, x_lower = -1.0;
  double last_history_cl = 0.0;
};

NacaSolve solve_naca0012(const Mesh2& mesh, EulerOptions o, const char* label) {
  o.mach = 0.8;
  o.alpha_deg = 1.25;
  o.max_iterations = 300;
  EulerSolver solver(o, {{"airfoil", BcKind::slip_wall}, {"farfield", BcKind::far_field}});
  solver.setup(mesh);
  solver.initialise_free_stream();
  NacaSolve out;
  out.report = solver.solve();
  out.c = solver.coefficients();
  const double g = o.gamma, m2 = o.mach * o.mach;
  const double cp_star = 2.0 / (g * m2) * (std::pow((2.0 + (g - 1.0) * m2) / (g + 1.0), g / (g - 1.0)) - 1.0);
  const FlowFields f = solver.fields();
  out.x_upper = shock_position(mesh, f.pressure_coefficient, true, cp_star);
  out.x_lower = shock_position(mesh, f.pressure_coefficient, false, cp_star);
  out.last_history_cl = solver.history().back().cl;
  const SolveReport& r = out.report;
  std::printf("[naca0012 M 0.8 a 1.25, %s, %d points] %d iterations, %.1f orders, %.2f s: CL %.4f CD %.5f "
              "CM %.4f, shock x/c upper %.3f lower %.3f\n",
              label, mesh.num_points(), r.iterations, r.orders, r.seconds, out.c.cl, out.c.cd, out.c.cm, out.x_upper,
              out.x_lower);
  return out;
}

// The issue 5 bands (AGARD AR-211): CL, CD, the upper shock within (upper_lo, upper_hi) and the weaker
// lower-surface shock ahead of it.
void expect_agard_bands(const NacaSolve& s, double upper_lo, double upper_hi) {
  EXPECT_TRUE(s.report.converged) << s.report.stop_reason;
  EXPECT_GT(s.c.cl, 0.33);
  EXPECT_LT(s.c.cl, 0.38);
  EXPECT_GT(s.c.cd, 0.019);
  EXPECT_LT(s.c.cd, 0.027);
  EXPECT_GT(s.x_upper, upper_lo);
  EXPECT_LT(s.x_upper, upper_hi);
  EXPECT_GT(s.x_lower, 0.25);
  EXPECT_LT(s.x_lower, s.x_upper);
}

TEST(EulerAirfoil, Naca0012TransonicOnACoarseOGrid) {
  const Mesh2 mesh = testing::naca0012_ogrid(128, 48, 40.0);
  EulerOptions o;
  o.far_field_vortex = true;
  const NacaSolve s = solve_naca0012(mesh, o, "O-grid");
  expect_agard_bands(s, 0.60, 0.67);
  // The history carries CL per iteration; the last one is the reported value.
  EXPECT_NEAR(s.last_history_cl, s.c.cl, 1e-3);
}

// The acceptance case of issue 5: a fixed mesh of 1e4..3e4 points from rebay::generate_mesh
// (h = min(6, 0.004 + 0.1 d) from the airfoil), the case's solver settings (Roe, MUSCL +
// Venkatakrishnan-Wang, implicit, free stream imposed on the far-field circle of 50 chords).
TEST(EulerAirfoil, Naca0012TransonicOnARebayMesh) {
  const Mesh2 mesh = testing::naca0012_rebay_mesh(0.004, 0.1);
  ASSERT_GE(mesh.num_points(), 10000);
  ASSERT_LE(mesh.num_points(), 30000);
  EulerOptions o;
  o.tolerance_orders = 4.0;  // CL, CD and the shock are settled to 1e-4 by then
  const NacaSolve s = solve_naca0012(mesh, o, "rebay mesh");
  expect_agard_bands(s, 0.62, 0.65);
}

}  // namespace
}  // namespace rebay::euler2d
