// Subsonic cylinder (Mach 0.38): the discrete entropy error of a smooth, isentropic flow falls with
// uniform refinement; the observed order is printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "euler2d/euler_solver.hpp"
#include "test_meshes.hpp"

namespace rebay::euler2d {
namespace {

struct EntropyResult {
  double l2 = 0.0;  // sqrt(sum |C_i| s_i^2 / sum |C_i|) over the whole domain
  int points = 0, iterations = 0;
  double orders = 0.0;
};

EntropyResult cylinder_entropy_error(int n_theta) {
  const int nr = static_cast<int>(std::lround(0.6 * n_theta)) + 1;  // square cells
  const Mesh2 mesh = testing::cylinder_mesh(n_theta, nr, 0.5, 20.0, 0.0, 1);
  EulerOptions o;
  o.mach = 0.38;
  o.max_iterations = 200;
  o.tolerance_orders = 6.0;
  EulerSolver solver(o, {{"wall", BcKind::slip_wall}, {"farfield", BcKind::far_field}});
  solver.setup(mesh);
  solver.initialise_free_stream();
  const SolveReport r = solver.solve();
  const FlowFields f = solver.fields();
  const DualMesh& d = solver.dual();
  double num = 0.0, den = 0.0;
  for (Index v = 0; v < mesh.num_points(); ++v) {
    num += d.dual_area[v] * f.entropy[v] * f.entropy[v];
    den += d.dual_area[v];
  }
  return {std::sqrt(num / den), mesh.num_points(), r.iterations, r.orders};
}

// Two uniformly refined levels (64 x 39 and 128 x 78 points, square cells). Coarser meshes (32 or 48
// points around) develop a numerically separated, unsteady wake at this near-critical Mach number
// and do not converge; three levels 64 / 96 / 128 give orders 2.55 and 2.58 (too slow for a test).
TEST(EulerSmoothFlow, CylinderEntropyErrorFallsWithRefinement) {
  const int levels[2] = {64, 128};
  EntropyResult e[2];
  for (int k = 0; k < 2; ++k) {
    e[k] = cylinder_entropy_error(levels[k]);
    std::printf("[cylinder M 0.38] %3d x %3d (%5d points): L2 entropy error %.4e (%d iterations, %.1f orders)\n",
                levels[k], static_cast<int>(std::lround(0.6 * levels[k])) + 1, e[k].points, e[k].l2,
                e[k].iterations, e[k].orders);
    EXPECT_GE(e[k].orders, 6.0) << "level " << levels[k] << " did not converge";
  }
  const double order = std::log2(e[0].l2 / e[1].l2);
  std::printf("[cylinder M 0.38] observed order of the L2 entropy error: %.2f\n", order);
  EXPECT_LT(e[1].l2, e[0].l2);
  EXPECT_GE(order, 1.8);  // second-order scheme (measured 2.56)
}

}  // namespace
}  // namespace rebay::euler2d
