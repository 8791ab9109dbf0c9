// The Euler solver's kernels timed one by one on the NACA 0012 benchmark meshes of bench_euler
// (about 2e4 and 1.08e5 points), to see which of them costs more per point on the larger mesh:
// the residual and its parts (least-squares gradients, limiter, fluxes), the spectral radii, the
// Jacobian assembly, the block ILU(0) factorisation and sweep, the block mat-vec, the Newton
// (matrix-free) operator, and Eigen's GMRES as the solver runs it (first-order: 10 iterations,
// restart 10; Newton: 20 iterations, restart 20), whose overhead is its time less the mat-vecs and
// sweeps it called. A stream over the Jacobian's blocks is the memory-bandwidth reference.
// Each figure is the minimum over repeats of the thread CPU time of one call (one thread), with the
// minor page faults per call.
//   build/bench/bench_euler_kernels [warm-up iterations, default 8] [rcm] [xlarge]
// "rcm": the meshes renumbered by reverse Cuthill-McKee before the solver sees them; "xlarge": a
// third mesh of about 4e5 points (h0 0.0005, growth 0.0175), to see whether the cost per point is
// flat once the working set is far beyond the cache.
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "euler2d/block_ilu.hpp"
#include "euler2d/block_operator.hpp"
#include "euler2d/euler_solver.hpp"
#include "euler2d/implicit_system.hpp"
#include "euler2d/newton_operator.hpp"
#include "euler2d/renumbering.hpp"
#include "test_meshes.hpp"

using namespace rebay;
using namespace rebay::euler2d;
using rebay::bench::thread_cpu_seconds;

namespace {

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

struct Timing {
  double seconds = 0.0;  // min over repeats, per call
  double faults = 0.0;   // per call, mean
};

Timing measure(int repeats, const std::function<void()>& f) {
  f();  // warm
  Timing t;
  t.seconds = 1e300;
  const long f0 = minor_faults();
  for (int k = 0; k < repeats; ++k) {
    const double c0 = thread_cpu_seconds();
    f();
    t.seconds = std::min(t.seconds, thread_cpu_seconds() - c0);
  }
  t.faults = static_cast<double>(minor_faults() - f0) / repeats;
  return t;
}

const BoundaryConditions kBcs = {{"airfoil", BcKind::slip_wall}, {"farfield", BcKind::far_field}};

struct Row {
  std::string name;
  double per_point_unit = 0.0;  // what "per point" divides by: points x this (1, or iterations)
  Timing t;
};

std::vector<Row> run(const Mesh2& input, bool rcm, int warmup, Index& points) {
  const Mesh2 mesh = rcm ? renumber_vertices(input, reverse_cuthill_mckee(input)) : input;
  points = mesh.num_points();
  EulerOptions o;
  o.mach = 0.8;
  o.alpha_deg = 1.25;
  o.threads = 1;
  o.linear_max_iterations = 10;
  o.linear_tolerance = 0.1;
  EulerSolver solver(o, kBcs);
  solver.setup(mesh);
  solver.initialise_free_stream();
  for (int k = 0; k < warmup; ++k) solver.iterate();

  const DualMesh& d = solver.dual();
  const std::vector<State>& w = solver.primitive();
  const Index nv = d.num_vertices;
  std::vector<State> u(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) u[i] = conservative_from_primitive(w[i], o.gamma);
  std::vector<BcKind> kind(d.num_bfaces());
  for (Index f = 0; f < d.num_bfaces(); ++f)
    kind[f] = kBcs.at(mesh.marker_names[d.bface2marker[f]]);
  const Executor ex(1);
  SpatialOperator op(&d, mesh.points, o, kind, free_stream_primitive(o.gamma, o.mach, o.alpha_deg));
  LeastSquaresGradient lsq(d, mesh.points);
  std::vector<Gradient> grad;
  std::vector<State> phi, r, r0;
  std::vector<double> lambda;
  const int reps = points > 200000 ? 3 : points > 50000 ? 5 : 15;
  std::vector<Row> rows;
  auto add = [&](const char* name, double unit, const std::function<void()>& f) {
    rows.push_back({name, unit, measure(reps, f)});
  };
  add("LSQ gradients", 1, [&] { lsq.compute(d, w, grad, ex); });
  add("limiter", 1, [&] { venkatakrishnan_limiter(d, lsq.edge_vector(), w, grad, o.limiter, o.limiter_k, phi, ex); });
  add("residual order 2 (all)", 1, [&] { op.evaluate(w, 2, r, ex); });
  add("residual order 1", 1, [&] { op.evaluate(w, 1, r, ex); });
  add("spectral radii", 1, [&] { op.spectral_radii(w, lambda, ex); });
  std::vector<double> diag(static_cast<std::size_t>(nv));
  for (Index v = 0; v < nv; ++v) diag[v] = lambda[v] / 50.0;
  ImplicitSystem sys;
  sys.setup(d);
  add("Jacobian assembly", 1, [&] { sys.assemble(d, op, u, w, diag, ex); });
  BlockIlu0 ilu;
  ilu.set_ordering(sys.pattern(), sys.ordering(), &ex);
  add("ILU(0) factorisation", 1, [&] { ilu.factorize_blocks(sys.pattern(), sys.blocks()); });
  const auto n = static_cast<Eigen::Index>(4 * nv);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(n), y(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = 1.0 + 1e-3 * static_cast<double>(i % 7);
  add("ILU(0) sweep (apply)", 1, [&] { ilu.apply(x.data(), y.data()); });
  const BlockOperator a(&sys.pattern(), &sys.blocks(), &ex);
  add("block mat-vec", 1, [&] { a.multiply(x.data(), y.data()); });
  add("block stream (sum of blocks)", 1, [&] {
    double s = 0.0;
    for (const Block& b : sys.blocks()) s += b.sum();
    if (s == 1.2345) std::printf(" ");
  });
  op.evaluate(w, 2, r0, ex);
  op.set_limiter_frozen(true);
  const NewtonOperator na(&op, &u, &r0, &diag, 2, o.gamma, &ex);
  add("Newton operator apply", 1, [&] { na.multiply(x.data(), y.data()); });
  std::vector<State> rhs(static_cast<std::size_t>(nv)), du;
  for (Index v = 0; v < nv; ++v) rhs[v] = -r0[v];
  EulerOptions lo = o;
  lo.linear_max_iterations = 10;
  lo.gmres_restart = 10;
  lo.linear_tolerance = 1e-30;
  lo.newton_max_iterations = 20;
  lo.newton_tolerance = 1e-30;
  add("GMRES first-order solve (10 it)", 10, [&] { sys.solve(rhs, du, lo); });
  add("GMRES Newton solve (20 it)", 20, [&] { sys.solve_newton(na, rhs, du, lo); });
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  const int warmup = argc > 1 ? std::atoi(argv[1]) : 8;
  bool rcm = false, xlarge = false;
  for (int k = 2; k < argc; ++k) {
    rcm = rcm || std::string(argv[k]) == "rcm";
    xlarge = xlarge || std::string(argv[k]) == "xlarge";
  }
  struct Size {
    double h0, growth;
    Index points = 0;
    std::vector<Row> rows;
  };
  std::vector<Size> sizes = {{0.0025, 0.08, 0, {}}, {0.001, 0.035, 0, {}}};
  if (xlarge) sizes.push_back({0.0005, 0.0175, 0, {}});
  for (Size& z : sizes) z.rows = run(testing::naca0012_rebay_mesh(z.h0, z.growth), rcm, warmup, z.points);
  auto get = [&](const Size& z, const char* name) {
    for (const Row& r : z.rows)
      if (r.name == name) return r.t.seconds;
    return 0.0;
  };
  std::printf("Euler kernels, one thread, thread CPU time (min of repeats), %d warm-up iterations%s\n", warmup,
              rcm ? ", RCM-renumbered meshes" : "");
  std::printf("ns/pt: seconds per call / points (the GMRES solves: / (points x iterations)); flt: minor page faults "
              "per call; ratio: ns/pt of a size over the previous size's (1.00 = linear in N)\n");
  std::printf("%-32s", "kernel");
  for (std::size_t z = 0; z < sizes.size(); ++z)
    std::printf(" | %9s %7s %6s%s", "s", "ns/pt", "flt", z > 0 ? "  ratio" : "");
  std::printf("\n%-32s", "points");
  for (std::size_t z = 0; z < sizes.size(); ++z)
    std::printf(" | %9d %7s %6s%s", sizes[z].points, "", "", z > 0 ? "       " : "");
  std::printf("\n");
  for (std::size_t k = 0; k < sizes[0].rows.size(); ++k) {
    std::printf("%-32s", sizes[0].rows[k].name.c_str());
    double prev = 0.0;
    for (std::size_t z = 0; z < sizes.size(); ++z) {
      const Row& r = sizes[z].rows[k];
      const double ns = 1e9 * r.t.seconds / (sizes[z].points * r.per_point_unit);
      std::printf(" | %9.5f %7.1f %6.0f", r.t.seconds, ns, r.t.faults);
      if (z > 0) std::printf("  %5.2f", ns / prev);
      prev = ns;
    }
    std::printf("\n");
  }
  // GMRES overhead: the solve less its mat-vecs, sweeps and the factorisation (Eigen's Householder
  // orthogonalisation, vector updates, allocation).
  for (int kind = 0; kind < 2; ++kind) {
    const int its = kind == 0 ? 10 : 20;
    const char* name = kind == 0 ? "GMRES first-order solve (10 it)" : "GMRES Newton solve (20 it)";
    std::printf("%-32s", kind == 0 ? "  first-order GMRES overhead" : "  Newton GMRES overhead");
    double prev = 0.0;
    for (std::size_t z = 0; z < sizes.size(); ++z) {
      const double per = get(sizes[z], "ILU(0) sweep (apply)") +
                         get(sizes[z], kind == 0 ? "block mat-vec" : "Newton operator apply");
      const double o = get(sizes[z], name) - get(sizes[z], "ILU(0) factorisation") - (its + 1) * per;
      const double ns = 1e9 * o / (sizes[z].points * its);
      std::printf(" | %9.5f %7.1f %6s", o, ns, "");
      if (z > 0) std::printf("  %5.2f", ns / prev);
      prev = ns;
    }
    std::printf("\n");
  }
  return 0;
}
