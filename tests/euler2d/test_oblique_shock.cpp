// Oblique shock: Mach 2 over a 15 degree wedge (exact: shock angle 45.34 deg, p2/p1 = 2.1947) and a
// 10 degree wedge (39.31 deg, 1.7066), measured from the computed solution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "euler2d/euler_solver.hpp"
#include "test_meshes.hpp"

namespace rebay::euler2d {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct ShockMeasure {
  double plateau = 0.0;     // mean p / p1 in the region between the shock and the ramp
  double plateau_min = 0.0, plateau_max = 0.0;
  double angle_deg = 0.0;   // least-squares line through the p = (p1 + p2) / 2 iso-line crossings
  int samples = 0, crossings = 0;
};

// theta_deg: the wedge angle; beta_guess_deg: a rough shock angle to keep the plateau region clear
// of the shock (4 degrees away from it and from the ramp).
ShockMeasure measure_shock(const EulerSolver& solver, double theta_deg, double beta_guess_deg) {
  const Mesh2& mesh = solver.mesh();
  const FlowFields f = solver.fields();
  const double p1 = 1.0 / solver.options().gamma;
  ShockMeasure m;
  m.plateau_min = 1e30;
  m.plateau_max = -1e30;
  double sum = 0.0;
  for (Index v = 0; v < mesh.num_points(); ++v) {
    const Vec2& x = mesh.points[v];
    const double r = x.norm(), a = std::atan2(x.y(), x.x()) * 180.0 / kPi;
    if (r < 0.3 || x.x() > 0.95 || a < theta_deg + 4.0 || a > beta_guess_deg - 4.0) continue;
    const double ratio = f.pressure[v] / p1;
    sum += ratio;
    m.plateau_min = std::min(m.plateau_min, ratio);
    m.plateau_max = std::max(m.plateau_max, ratio);
    ++m.samples;
  }
  m.plateau = sum / m.samples;
  // Iso-line p_mid crossings of mesh edges with 0.3 <= x <= 0.9.
  const double p_mid = 0.5 * (p1 + m.plateau * p1);
  const DualMesh& d = solver.dual();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (Index e = 0; e < d.num_edges(); ++e) {
    const Index a = d.edge2vert[2 * e], b = d.edge2vert[2 * e + 1];
    const double pa = f.pressure[a] - p_mid, pb = f.pressure[b] - p_mid;
    if ((pa < 0.0) == (pb < 0.0)) continue;
    const Vec2 x = mesh.points[a] + (pa / (pa - pb)) * (mesh.points[b] - mesh.points[a]);
    if (x.x() < 0.3 || x.x() > 0.9) continue;
    sx += x.x();
    sy += x.y();
    sxx += x.x() * x.x();
    sxy += x.x() * x.y();
    ++m.crossings;
  }
  const double n = m.crossings;
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  m.angle_deg = std::atan(slope) * 180.0 / kPi;
  return m;
}

ShockMeasure run_wedge(double theta_deg, double beta_guess, FluxScheme flux, int threads,
                       int* iterations = nullptr, double* seconds = nullptr) {
  const Mesh2 mesh = testing::wedge_mesh(61, 61, theta_deg, 0.5, 42);
  EulerOptions o;
  o.mach = 2.0;
  o.flux = flux;
  o.threads = threads;
  o.cfl_start = 5.0;
  o.cfl_max = 500.0;
  o.max_iterations = 400;
  o.tolerance_orders = 8.0;
  EulerSolver solver(o, {{"wall", BcKind::slip_wall},
                         {"inflow", BcKind::supersonic_inflow},
                         {"top", BcKind::far_field},
                         {"outflow", BcKind::supersonic_outflow}});
  solver.setup(mesh);
  solver.initialise_free_stream();
  const SolveReport r = solver.solve();
  if (iterations) *iterations = r.iterations;
  if (seconds) *seconds = r.seconds;
  EXPECT_GE(r.orders, 6.0) << "wedge " << theta_deg << " did not converge: " << r.stop_reason;
  const ShockMeasure m = measure_shock(solver, theta_deg, beta_guess);
  std::printf("[wedge %g deg, %s, %d pts] %d iterations (%.2f s, %.1f orders): p2/p1 = %.4f "
              "(range %.4f .. %.4f over %d points), shock angle %.2f deg (%d crossings)\n",
              theta_deg, to_string(flux), mesh.num_points(), r.iterations, r.seconds, r.orders, m.plateau,
              m.plateau_min, m.plateau_max, m.samples, m.angle_deg, m.crossings);
  return m;
}

TEST(EulerObliqueShock, Mach2Wedge15Degrees) {
  for (FluxScheme flux : {FluxScheme::roe, FluxScheme::hllc}) {
    const ShockMeasure m = run_wedge(15.0, 45.34, flux, 0);
    EXPECT_NEAR(m.plateau, 2.1947, 0.01 * 2.1947) << to_string(flux);
    EXPECT_NEAR(m.angle_deg, 45.34, 1.0) << to_string(flux);
    EXPECT_GT(m.samples, 100);
    EXPECT_GT(m.crossings, 20);
  }
}

TEST(EulerObliqueShock, Mach2Wedge10Degrees) {
  const ShockMeasure m = run_wedge(10.0, 39.31, FluxScheme::roe, 0);
  EXPECT_NEAR(m.plateau, 1.7066, 0.01 * 1.7066);
  EXPECT_NEAR(m.angle_deg, 39.31, 1.0);
}

}  // namespace
}  // namespace rebay::euler2d
