// Euler solver speed on the NACA 0012 transonic case (Mach 0.8, 1.25 degrees) at about 2e4 and 1e5
// points: seconds per iteration, iterations and seconds to a 1e-6 drop of the density residual,
// edge-flux evaluations per second, and the aerodynamic figures.
//   build/bench/bench_euler [threads] [sizes: small|large|both] [meshes: rebay|ogrid|both]
// rebay: meshes from rebay's own generator in the 50-chord far-field circle of cases/naca0012
// (h = min(6, h0 + growth d): h0 0.0025, growth 0.08 -> 2.0e4 points; 0.001, 0.035 -> 1.08e5), free
// stream on the far field as the case. ogrid: generated O-grids to 40 chords (256 x 80, 512 x 196)
// with the far-field vortex. Wall and process CPU times are both printed: on a shared machine the
// wall time includes waiting.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <utility>
#include <vector>

#include "adapt/solution_transfer.hpp"
#include "euler2d/euler_solver.hpp"
#include "euler2d/renumbering.hpp"
#include "test_meshes.hpp"

using namespace rebay;
using namespace rebay::euler2d;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double cpu() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// x/c of the upper-surface shock: Cp crosses Cp* from below, aft of x/c = 0.2.
double upper_shock(const Mesh2& mesh, const FlowFields& f, double cp_star) {
  std::vector<std::pair<double, double>> side;
  for (Index e = 0; e < mesh.num_boundary_edges(); ++e) {
    if (mesh.marker_names[mesh.bedge2marker[e]] != "airfoil") continue;
    const Index v = mesh.bedge2vert[2 * e];
    if (mesh.points[v].y() > 0.0) side.emplace_back(mesh.points[v].x(), f.pressure_coefficient[v]);
  }
  std::sort(side.begin(), side.end());
  double x = -1.0;
  for (std::size_t k = 1; k < side.size(); ++k)
    if (side[k - 1].first > 0.2 && side[k - 1].second < cp_star && side[k].second >= cp_star)
      x = side[k - 1].first + (cp_star - side[k - 1].second) / (side[k].second - side[k - 1].second) *
                                  (side[k].first - side[k - 1].first);
  return x;
}

struct KindCost {
  int steps = 0;
  double linear = 0.0, cpu = 0.0, wall = 0.0;
};

struct Linearity {
  Index points = 0;
  KindCost kinds[2];
  double residual_cpu = 0.0;  // one second-order residual
  double ns_per_point_it(int k) const {
    const KindCost& c = kinds[k];
    return 1e9 * c.cpu / (static_cast<double>(points) * (c.linear + c.steps));
  }
};

std::vector<Linearity>& linearity_rows() {
  static std::vector<Linearity> rows;
  return rows;
}

// CPU seconds of one second-order residual of the current state (minimum over repeats).
double residual_cpu_seconds(EulerSolver& solver, int reps) {
  double best = 1e300;
  for (int k = 0; k < reps; ++k) {
    const double c0 = cpu();
    solver.residual();
    best = std::min(best, cpu() - c0);
  }
  return best;
}

// REBAY_BENCH_OPTIONS="key=value,...": experiment with the solver options (cfl_max, cfl_ramp,
// linear_max_iterations, linear_tolerance, gmres_restart, linear_solver=0|1, order_switch_orders,
// freeze_limiter_orders).
void apply_overrides(EulerOptions& o) {
  const char* env = std::getenv("REBAY_BENCH_OPTIONS");
  if (env == nullptr) return;
  std::string s = env;
  std::size_t at = 0;
  while (at < s.size()) {
    std::size_t end = s.find(',', at);
    if (end == std::string::npos) end = s.size();
    const std::string item = s.substr(at, end - at);
    at = end + 1;
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = item.substr(0, eq);
    const double v = std::atof(item.c_str() + eq + 1);
    if (key == "cfl_max") o.cfl_max = v;
    else if (key == "cfl_start") o.cfl_start = v;
    else if (key == "cfl_ramp") o.cfl_ramp = v;
    else if (key == "linear_max_iterations") o.linear_max_iterations = static_cast<int>(v);
    else if (key == "linear_tolerance") o.linear_tolerance = v;
    else if (key == "gmres_restart") o.gmres_restart = static_cast<int>(v);
    else if (key == "linear_solver") o.linear_solver = v == 0 ? LinearSolver::gmres : LinearSolver::bicgstab;
    else if (key == "freeze_limiter_orders") o.freeze_limiter_orders = v;
    else if (key == "local_cfl") o.local_cfl = v != 0;
    else if (key == "newton_krylov") o.newton_krylov = v != 0;
    else if (key == "newton_max_iterations") o.newton_max_iterations = static_cast<int>(v);
    else if (key == "newton_tolerance") o.newton_tolerance = v;
    else if (key == "max_relative_update") o.max_relative_update = v;
    else if (key == "newton_cfl_max") o.newton_cfl_max = v;
    else if (key == "max_iterations") o.max_iterations = static_cast<int>(v);
    else if (key == "freeze_limiter_stall") o.freeze_limiter_stall = static_cast<int>(v);
    else std::fprintf(stderr, "REBAY_BENCH_OPTIONS: unknown key '%s'\n", key.c_str());
    std::fprintf(stderr, "option %s = %g\n", key.c_str(), v);
  }
}

EulerOptions bench_options(int threads, bool vortex) {
  EulerOptions o;
  o.mach = 0.8;
  o.alpha_deg = 1.25;
  o.threads = threads;
  o.max_iterations = 1000;
  o.tolerance_orders = 6.0;
  o.far_field_vortex = vortex;
  o.linear_max_iterations = 10;  // [solver] linear_iterations = 10, linear_tolerance = 0.1
  o.linear_tolerance = 0.1;
  apply_overrides(o);
  return o;
}

const BoundaryConditions kBcs = {{"airfoil", BcKind::slip_wall}, {"farfield", BcKind::far_field}};

// Grid sequencing (argument "sequenced"): the coarse mesh is generated, solved to
// REBAY_BENCH_COARSE_ORDERS (default 4) orders from free stream, and its primitive state
// interpolated (adapt/solution_transfer.hpp) onto the fine mesh; all of it is timed with the fine
// solve. The fine solve then stops at the same absolute density residual as the cold start does:
// 1e-6 of the fine mesh's free-stream residual (EulerOptions::absolute_tolerance), and the "drop"
// column is log10(free-stream residual / final residual) on the fine mesh.
struct WarmStart {
  std::vector<State> primitive;
  double wall = 0.0, cpu = 0.0;
  int iterations = 0;
  Index points = 0;
};

WarmStart coarse_warm_start(const Mesh2& fine, int threads, bool vortex) {
  const double t0 = now(), c0 = cpu();
  WarmStart ws;
  const Mesh2 coarse = testing::naca0012_rebay_mesh(0.0025, 0.08);
  EulerOptions o = bench_options(threads, vortex);
  const char* orders = std::getenv("REBAY_BENCH_COARSE_ORDERS");
  o.tolerance_orders = orders != nullptr ? std::atof(orders) : 4.0;
  EulerSolver solver(o, kBcs);
  solver.setup(coarse);
  solver.initialise_free_stream();
  ws.iterations = solver.solve().iterations;
  const std::vector<State>& w = solver.primitive();
  std::vector<double> from(4 * w.size());
  for (std::size_t i = 0; i < w.size(); ++i)
    for (int c = 0; c < 4; ++c) from[4 * i + static_cast<std::size_t>(c)] = w[i][c];
  const std::vector<double> to = transfer_nodal(coarse, from, 4, fine);
  ws.primitive.resize(static_cast<std::size_t>(fine.num_points()));
  for (std::size_t i = 0; i < ws.primitive.size(); ++i) ws.primitive[i] = State(to[4 * i], to[4 * i + 1], to[4 * i + 2], to[4 * i + 3]);
  ws.points = coarse.num_points();
  ws.wall = now() - t0;
  ws.cpu = cpu() - c0;
  return ws;
}

// First-order start (argument "order1"): the same mesh solved at first order to
// REBAY_BENCH_ORDER1_ORDERS (default 2) orders, timed with the second-order solve, which stops as
// with "sequenced".
WarmStart first_order_warm_start(const Mesh2& mesh, int threads, bool vortex) {
  const double t0 = now(), c0 = cpu();
  WarmStart ws;
  EulerOptions o = bench_options(threads, vortex);
  o.order = 1;
  const char* orders = std::getenv("REBAY_BENCH_ORDER1_ORDERS");
  o.tolerance_orders = orders != nullptr ? std::atof(orders) : 2.0;
  EulerSolver solver(o, kBcs);
  solver.setup(mesh);
  solver.initialise_free_stream();
  ws.iterations = solver.solve().iterations;
  ws.primitive = solver.primitive();
  ws.points = mesh.num_points();
  ws.wall = now() - t0;
  ws.cpu = cpu() - c0;
  return ws;
}

void run(const char* label, const Mesh2& input, bool vortex, int threads, bool rcm, bool sequenced, bool order1) {
  const Mesh2 mesh = rcm ? renumber_vertices(input, reverse_cuthill_mckee(input)) : input;
  std::printf("(%s: vertex bandwidth %d%s)\n", label, vertex_bandwidth(mesh), rcm ? " after RCM" : "");
  EulerOptions o = bench_options(threads, vortex);
  double free_stream_residual = 0.0;
  if (sequenced || order1) {
    EulerSolver probe(o, kBcs);
    probe.setup(mesh);
    probe.initialise_free_stream();
    double sum = 0.0;
    for (const State& r : probe.residual()) sum += r[0] * r[0];
    free_stream_residual = std::sqrt(sum / mesh.num_points());
    o.absolute_tolerance = std::pow(10.0, -o.tolerance_orders) * free_stream_residual;
    o.tolerance_orders = 99.0;
  }
  EulerSolver solver(o, kBcs);
  const double t_setup = now();
  solver.setup(mesh);
  solver.initialise_free_stream();
  const double setup_s = now() - t_setup;

  const double t0 = now(), c0 = cpu();
  WarmStart warm;
  if (sequenced) {
    warm = coarse_warm_start(mesh, threads, vortex);
    solver.initialise(warm.primitive);
    std::printf("(sequenced: coarse mesh %d points, %d iterations, %.2f s wall, %.2f s cpu incl. transfer; "
                "fine free-stream density residual %.4g, stop at %.4g)\n",
                warm.points, warm.iterations, warm.wall, warm.cpu, free_stream_residual, o.absolute_tolerance);
  } else if (order1) {
    warm = first_order_warm_start(mesh, threads, vortex);
    solver.initialise(warm.primitive);
    std::printf("(first-order start: %d iterations, %.2f s wall, %.2f s cpu; free-stream density residual %.4g, "
                "stop at %.4g)\n", warm.iterations, warm.wall, warm.cpu, free_stream_residual, o.absolute_tolerance);
  }
  // REBAY_BENCH_HISTORY=1: one line per iteration on stderr (CFL, density residual, linear
  // iterations, relaxed points, limiter frozen, CL).
  const bool history = std::getenv("REBAY_BENCH_HISTORY") != nullptr;
  // Cost per step kind (first-order Jacobian / Newton-Krylov), from the process CPU time between
  // callbacks; iteration 1 (which includes first-touch allocations) is left out.
  KindCost kinds[2];
  double c_last = cpu(), w_last = now();
  const SolveReport r = solver.solve([&](const IterationRecord& h) {
    const double c_now = cpu(), w_now = now();
    if (h.iteration > 1) {
      KindCost& k = kinds[h.newton ? 1 : 0];
      ++k.steps;
      k.linear += h.linear_iterations;
      k.cpu += c_now - c_last;
      k.wall += w_now - w_last;
    }
    c_last = c_now;
    w_last = w_now;
    if (history)
      std::fprintf(stderr, "%4d cfl %9.3g res %10.4g lin %3d %8.2g%s relaxed %6d frozen %d cl %.5f t %.2f\n", h.iteration,
                   h.cfl, h.residual[0], h.linear_iterations, h.linear_residual, h.newton ? "N" : " ", static_cast<int>(h.relaxed_points),
                   h.limiter_frozen ? 1 : 0, h.cl, h.seconds);
    return true;
  });
  const double wall = now() - t0, cpu_s = cpu() - c0;
  const double drop = sequenced || order1 ? std::log10(free_stream_residual / solver.history().back().residual[0]) : r.orders;

  // Edge-flux rate: second-order residual evaluations of the converged state.
  const int reps = 20;
  const double t1 = now();
  for (int k = 0; k < reps; ++k) solver.residual();
  const double residual_s = (now() - t1) / reps;
  const double edges = solver.dual().num_edges();

  const AeroCoefficients c = solver.coefficients();
  const double g = o.gamma, m2 = o.mach * o.mach;
  const double cp_star = 2.0 / (g * m2) * (std::pow((2.0 + (g - 1.0) * m2) / (g + 1.0), g / (g - 1.0)) - 1.0);
  const double x_shock = upper_shock(mesh, solver.fields(), cp_star);
  std::printf("%-6s %8d %8d %7d | %9.4f %9.4f | %6d %5.2f %8.2f %8.2f | %9.3g | %7.4f %8.5f %7.4f %6.3f | %s\n",
              label, mesh.num_points(), solver.dual().num_edges(), solver.options().threads == 0 ? 0 : threads,
              wall / r.iterations, cpu_s / r.iterations, r.iterations, drop, wall, cpu_s, edges / residual_s,
              c.cl, c.cd, c.cm, x_shock, r.stop_reason.c_str());
  const double residual_cpu = residual_cpu_seconds(solver, reps);
  Linearity lin{mesh.num_points(), {kinds[0], kinds[1]}, residual_cpu};
  for (int k = 0; k < 2; ++k) {
    const KindCost& kc = kinds[k];
    if (kc.steps == 0) continue;
    std::printf("       %-11s steps %4d  GMRES it/step %5.1f  cpu s/step %7.4f  wall s/step %7.4f  "
                "cpu ns/(point x (GMRES it + 1)) %6.1f\n",
                k == 0 ? "first-order" : "newton", kc.steps, kc.linear / kc.steps, kc.cpu / kc.steps,
                kc.wall / kc.steps, lin.ns_per_point_it(k));
  }
  std::printf("       residual (2nd order) cpu ns/point %6.1f\n", 1e9 * residual_cpu / mesh.num_points());
  linearity_rows().push_back(lin);
  std::fflush(stdout);
  (void)setup_s;
}

// Linearity in N: the cost of one GMRES iteration per point (the steps' CPU time divided by points x
// (GMRES iterations + 1), the +1 for the step's residual, Jacobian and factorisation) of each step
// kind, and of one residual per point, at the largest mesh over the smallest of the run.
void print_linearity() {
  const std::vector<Linearity>& rows = linearity_rows();
  if (rows.size() < 2) return;
  const auto [lo, hi] = std::minmax_element(rows.begin(), rows.end(),
                                            [](const Linearity& a, const Linearity& b) { return a.points < b.points; });
  std::printf("linearity (cpu cost per point, %d points over %d points = x%.2f points):", hi->points, lo->points,
              static_cast<double>(hi->points) / lo->points);
  for (int k = 0; k < 2; ++k)
    if (lo->kinds[k].steps > 0 && hi->kinds[k].steps > 0)
      std::printf("  %s step per GMRES it x%.2f", k == 0 ? "first-order" : "newton",
                  hi->ns_per_point_it(k) / lo->ns_per_point_it(k));
  std::printf("  residual x%.2f  (1.00 = linear in N)\n",
              (hi->residual_cpu / hi->points) / (lo->residual_cpu / lo->points));
}

}  // namespace

int main(int argc, char** argv) {
  const int threads = argc > 1 ? std::atoi(argv[1]) : 0;
  const std::string sizes = argc > 2 ? argv[2] : "both";
  const std::string meshes = argc > 3 ? argv[3] : "rebay";
  bool rcm = false, sequenced = false, order1 = false;  // further arguments: "rcm", "sequenced", "order1"
  for (int k = 4; k < argc; ++k) {
    order1 = order1 || std::string(argv[k]) == "order1";
    rcm = rcm || std::string(argv[k]) == "rcm";
    sequenced = sequenced || std::string(argv[k]) == "sequenced";
  }
  std::printf("NACA 0012, Mach 0.8, alpha 1.25 deg; implicit Roe, MUSCL + Venkatakrishnan-Wang, GMRES 10 its / 0.1; threads %d (0 = all)\n",
              threads);
  std::printf("%-6s %8s %8s %7s | %9s %9s | %6s %5s %8s %8s | %9s | %7s %8s %7s %6s |\n", "mesh", "points", "edges",
              "threads", "s/it wall", "s/it cpu", "iters", "drop", "s wall", "s cpu", "edge F/s", "CL", "CD",
              "CM", "x_shk");
  const bool rebay = meshes != "ogrid", ogrid = meshes != "rebay";
  if (sizes != "large") {
    if (rebay) run("rebay", testing::naca0012_rebay_mesh(0.0025, 0.08), false, threads, rcm, sequenced, order1);
    if (ogrid) run("ogrid", testing::naca0012_ogrid(256, 80, 40.0), true, threads, rcm, sequenced, order1);
  }
  if (sizes != "small") {
    if (rebay) run("rebay", testing::naca0012_rebay_mesh(0.001, 0.035), false, threads, rcm, sequenced, order1);
    if (ogrid) run("ogrid", testing::naca0012_ogrid(512, 196, 40.0), true, threads, rcm, sequenced, order1);
  }
  if (meshes == "rebay") print_linearity();
  return 0;
}
