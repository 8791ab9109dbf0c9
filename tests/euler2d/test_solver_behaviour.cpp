// Threads give bit-identical results; failures stop with a message naming the iteration and the
// place; input errors name the marker, point or option; restart, unsteady and explicit paths.
#include <gtest/gtest.h>

#include <unsupported/Eigen/IterativeSolvers>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "core/error.hpp"
#include "euler2d/euler_solver.hpp"
#include "euler2d/block_ilu.hpp"
#include "euler2d/block_operator.hpp"
#include "euler2d/reconstruction.hpp"
#include "euler2d/renumbering.hpp"
#include "test_meshes.hpp"

namespace rebay::euler2d {
namespace {

const BoundaryConditions kWedgeBcs = {{"wall", BcKind::slip_wall},
                                      {"inflow", BcKind::supersonic_inflow},
                                      {"top", BcKind::far_field},
                                      {"outflow", BcKind::supersonic_outflow}};

EulerOptions wedge_options() {
  EulerOptions o;
  o.mach = 2.0;
  o.cfl_max = 500.0;
  return o;
}

bool all_physical(const std::vector<State>& w) {
  for (const State& s : w)
    if (!is_physical(s)) return false;
  return true;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(EulerThreads, TwoThreadsAreBitIdenticalToSerial) {
  const Mesh2 mesh = testing::wedge_mesh(61, 61, 15.0, 0.5, 42);
  for (TimeScheme scheme : {TimeScheme::implicit_euler, TimeScheme::explicit_rk}) {
    std::vector<State> state[2];
    std::vector<IterationRecord> history[2];
    for (int k = 0; k < 2; ++k) {
      EulerOptions o = wedge_options();
      o.time = scheme;
      o.cfl_start = scheme == TimeScheme::explicit_rk ? 0.8 : 5.0;
      o.threads = k == 0 ? 1 : 2;
      o.max_iterations = scheme == TimeScheme::implicit_euler ? 60 : 25;
      EulerSolver solver(o, kWedgeBcs);
      solver.setup(mesh);
      solver.initialise_free_stream();
      solver.solve();
      state[k] = solver.conservative();
      history[k] = solver.history();
    }
    ASSERT_EQ(state[0].size(), state[1].size());
    EXPECT_EQ(std::memcmp(state[0].data(), state[1].data(), state[0].size() * sizeof(State)), 0)
        << to_string(scheme);
    ASSERT_EQ(history[0].size(), history[1].size());
    int newton_steps = 0;
    for (std::size_t i = 0; i < history[0].size(); ++i) {
      for (int q = 0; q < 4; ++q) EXPECT_EQ(history[0][i].residual[q], history[1][i].residual[q]);
      newton_steps += history[0][i].newton ? 1 : 0;
    }
    // The implicit run covers both phases: first-order Jacobian (GMRES + two-domain block ILU) and
    // Newton-Krylov steps.
    if (scheme == TimeScheme::implicit_euler) {
      EXPECT_GT(newton_steps, 0);
      EXPECT_LT(newton_steps, static_cast<int>(history[0].size()));
    }
  }
}

TEST(EulerFailure, DivergenceStopsNamingIterationAndPlace) {
  // Explicit RK far above its stability limit.
  const Mesh2 mesh = testing::wedge_mesh(31, 31, 15.0, 0.3, 5);
  EulerOptions o = wedge_options();
  o.time = TimeScheme::explicit_rk;
  o.cfl_start = 40.0;
  o.max_iterations = 500;
  EulerSolver solver(o, kWedgeBcs);
  solver.setup(mesh);
  solver.initialise_free_stream();
  const std::string m = message_of([&] { solver.solve(); });
  ASSERT_FALSE(m.empty()) << "no error";
  EXPECT_NE(m.find("at iteration "), std::string::npos) << m;
  EXPECT_NE(m.find("(x, y) = ("), std::string::npos) << m;
  EXPECT_TRUE(m.find("negative") != std::string::npos || m.find("NaN") != std::string::npos ||
              m.find("diverge") != std::string::npos)
      << m;
  // The solver keeps the last valid state: no NaN reaches the outputs.
  EXPECT_TRUE(all_physical(solver.primitive()));
  const FlowFields f = solver.fields();
  for (double x : f.mach) EXPECT_TRUE(std::isfinite(x));
}

TEST(EulerFailure, ResidualGrowthIsReportedAsDivergence) {
  // Forward Euler (one stage) with a second-order upwind scheme: unstable, the residual grows by
  // more than divergence_orders before any state turns unphysical.
  const Mesh2 mesh = testing::cylinder_mesh(32, 20, 0.5, 20.0, 0.0, 1);
  EulerOptions o;
  o.mach = 0.38;
  o.time = TimeScheme::explicit_rk;
  o.rk_stages = 1;
  o.cfl_start = 2.0;
  o.divergence_orders = 1.0;
  o.max_iterations = 500;
  EulerSolver solver(o, {{"wall", BcKind::slip_wall}, {"farfield", BcKind::far_field}});
  solver.setup(mesh);
  solver.initialise_free_stream();
  const std::string m = message_of([&] { solver.solve(); });
  ASSERT_FALSE(m.empty()) << "no error";
  EXPECT_NE(m.find("divergence"), std::string::npos) << m;
  EXPECT_NE(m.find("at iteration "), std::string::npos) << m;
  EXPECT_NE(m.find("(x, y) = ("), std::string::npos) << m;
  EXPECT_TRUE(all_physical(solver.primitive()));
}

TEST(EulerFailure, InputErrorsNameWhatIsWrong) {
  const Mesh2 mesh = testing::wedge_mesh(13, 7, 15.0, 0.0, 1);
  {
    BoundaryConditions bcs = kWedgeBcs;
    bcs.erase("top");
    EulerSolver solver(wedge_options(), bcs);
    const std::string m = message_of([&] { solver.setup(mesh); });
    EXPECT_NE(m.find("'top' has no boundary condition"), std::string::npos) << m;
  }
  {
    BoundaryConditions bcs = kWedgeBcs;
    bcs["farfeld"] = BcKind::far_field;
    EulerSolver solver(wedge_options(), bcs);
    const std::string m = message_of([&] { solver.setup(mesh); });
    EXPECT_NE(m.find("'farfeld'"), std::string::npos) << m;
    EXPECT_NE(m.find("'inflow'"), std::string::npos) << m;  // lists the mesh's markers
  }
  {
    EulerSolver solver(wedge_options(), kWedgeBcs);
    solver.setup(mesh);
    std::vector<State> w(mesh.points.size(), State(1.0, 2.0, 0.0, 0.7));
    w[17][0] = std::nan("");
    const std::string m = message_of([&] { solver.initialise(w); });
    EXPECT_NE(m.find("point 17"), std::string::npos) << m;
  }
  {
    EulerOptions o = wedge_options();
    o.mach = -1.0;
    const std::string m = message_of([&] { EulerSolver solver(o, kWedgeBcs); });
    EXPECT_NE(m.find("mach = -1"), std::string::npos) << m;
  }
  EXPECT_NE(message_of([] { bc_kind_from_name("inlet"); }).find("supersonic_inflow"), std::string::npos);
  EXPECT_EQ(bc_kind_from_name("farfield"), BcKind::far_field);
  EXPECT_EQ(flux_scheme_from_name("hllc"), FluxScheme::hllc);
}

TEST(EulerReconstruction, LeastSquaresGradientIsExactForLinearFields) {
  const Mesh2 mesh = testing::square_mesh(15, 0.7, true, 21);
  const DualMesh d = build_dual_mesh(mesh);
  const LeastSquaresGradient lsq(d, mesh.points);
  std::vector<State> w(mesh.points.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Vec2& x = mesh.points[i];
    w[i] = State(1.0 + 2.0 * x.x() - x.y(), 0.5 * x.y(), -3.0 * x.x(), 0.7 + x.x() + x.y());
  }
  std::vector<Gradient> g;
  lsq.compute(d, w, g, Executor(1));
  Gradient exact;
  exact << 2.0, -1.0, 0.0, 0.5, -3.0, 0.0, 1.0, 1.0;
  for (const Gradient& x : g) EXPECT_LE((x - exact).cwiseAbs().maxCoeff(), 1e-12);
}

// Restarting from a converged state (the adaptive loop's solution transfer) starts orders of
// magnitude below the free-stream residual and returns to the same solution. (Not to the converged
// residual: the limiter, frozen in the first solve, is recomputed, and freezes again on stall.)
TEST(EulerRestart, FromAConvergedStateReturnsToIt) {
  const Mesh2 mesh = testing::wedge_mesh(31, 31, 10.0, 0.3, 7);
  EulerOptions o = wedge_options();
  o.tolerance_orders = 8.0;
  EulerSolver a(o, kWedgeBcs);
  a.setup(mesh);
  a.initialise_free_stream();
  const SolveReport ra = a.solve();
  ASSERT_TRUE(ra.converged);
  EulerSolver b(o, kWedgeBcs);
  b.setup(mesh);
  b.initialise(a.primitive());
  b.iterate();
  EXPECT_LT(b.history().front().residual[0], 1e-2 * a.history().front().residual[0]);
  // To the residual the free-stream start reached at 6 orders, starting at the CFL ceiling.
  const double target = 1e-6 * a.history().front().residual[0];
  int from_free_stream = 0;
  while (a.history()[from_free_stream].residual[0] > target) ++from_free_stream;
  o.absolute_tolerance = target;
  o.cfl_start = o.cfl_max;
  EulerSolver c(o, kWedgeBcs);
  c.setup(mesh);
  c.initialise(a.primitive());
  const SolveReport rc = c.solve();
  EXPECT_TRUE(rc.converged);
  EXPECT_LE(rc.iterations, ra.iterations) << from_free_stream << " from the free stream";
  double diff = 0.0;
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    diff = std::max(diff, std::fabs(c.primitive()[i][3] - a.primitive()[i][3]));
  EXPECT_LT(diff, 3e-3);  // the limiter freezes at a different moment: p differs near the shock
}

// SSP-RK3 in a closed box: mass and energy are conserved to round-off and the run ends exactly at
// end_time; a pressure pulse spreads.
TEST(EulerUnsteady, SspRk3ConservesInAClosedBoxAndStopsAtEndTime) {
  const Mesh2 mesh = testing::square_mesh(31, 0.4, true, 17);
  EulerOptions o;
  o.time = TimeScheme::ssp_rk3;
  o.cfl_start = 0.8;
  o.end_time = 0.15;
  o.max_iterations = 10000;
  EulerSolver solver(o, {{"bottom", BcKind::slip_wall},
                         {"right", BcKind::slip_wall},
                         {"top", BcKind::slip_wall},
                         {"left", BcKind::slip_wall}});
  solver.setup(mesh);
  std::vector<State> w(mesh.points.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double r2 = (mesh.points[i] - Vec2(0.5, 0.5)).squaredNorm();
    w[i] = State(1.0, 0.0, 0.0, 1.0 / 1.4 * (1.0 + 0.5 * std::exp(-r2 / 0.01)));
  }
  solver.initialise(w);
  auto totals = [&] {
    State t = State::Zero();
    const auto& u = solver.conservative();
    for (std::size_t i = 0; i < u.size(); ++i) t += solver.dual().dual_area[i] * u[i];
    return t;
  };
  const State before = totals();
  double p_max_before = 0.0;
  for (const State& s : solver.primitive()) p_max_before = std::max(p_max_before, s[3]);
  const SolveReport r = solver.solve();
  const State after = totals();
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.stop_reason, "end_time");
  EXPECT_EQ(solver.time(), 0.15);
  EXPECT_GT(r.iterations, 10);
  EXPECT_NEAR(after[0], before[0], 1e-13 * before[0]);
  EXPECT_NEAR(after[3], before[3], 1e-13 * before[3]);
  double p_max_after = 0.0;
  for (const State& s : solver.primitive()) p_max_after = std::max(p_max_after, s[3]);
  EXPECT_LT(p_max_after, 0.9 * p_max_before);
}

// The explicit fallback reaches the same oblique shock as the implicit scheme.
TEST(EulerExplicit, MultistageRungeKuttaConvergesToTheImplicitSolution) {
  const Mesh2 mesh = testing::wedge_mesh(31, 31, 10.0, 0.3, 7);
  EulerOptions o = wedge_options();
  o.tolerance_orders = 4.0;
  EulerSolver implicit(o, kWedgeBcs);
  implicit.setup(mesh);
  implicit.initialise_free_stream();
  ASSERT_TRUE(implicit.solve().converged);
  o.time = TimeScheme::explicit_rk;
  o.cfl_start = 1.0;
  o.max_iterations = 3000;
  EulerSolver rk(o, kWedgeBcs);
  rk.setup(mesh);
  rk.initialise_free_stream();
  const SolveReport r = rk.solve();
  EXPECT_TRUE(r.converged) << r.stop_reason << " after " << r.iterations << " iterations";
  double diff = 0.0;
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    diff = std::max(diff, std::fabs(rk.primitive()[i][3] - implicit.primitive()[i][3]));
  EXPECT_LT(diff, 2e-3);
}

// The block pattern of a matrix on the mesh's edges, in the vertex numbering: row v holds v and
// its neighbours, in increasing order.
BlockPattern edge_block_pattern(const VertexAdjacency& g) {
  const auto n = static_cast<Index>(g.offset.size()) - 1;
  BlockPattern p;
  p.row_ptr.assign(static_cast<std::size_t>(n) + 1, 0);
  p.diag.resize(static_cast<std::size_t>(n));
  for (Index v = 0; v < n; ++v) {
    std::vector<Index> row{v};
    for (Index k = g.offset[v]; k < g.offset[v + 1]; ++k) row.push_back(g.adj[k]);
    std::sort(row.begin(), row.end());
    for (Index c : row) {
      if (c == v) p.diag[v] = static_cast<Index>(p.col.size());
      p.col.push_back(c);
    }
    p.row_ptr[v + 1] = static_cast<Index>(p.col.size());
  }
  return p;
}

// The block ILU's elimination order: a permutation whose two domains share no edge (so their rows
// can be factored and swept concurrently), balanced, with a separator far smaller than either; and
// the permuted ILU(0) on the edge pattern solves a block-diagonal matrix exactly (the permutation
// in and out of the sweeps is consistent).
TEST(EulerOrdering, TwoDomainsAreUncoupledAndBalanced) {
  const Mesh2 mesh = testing::wedge_mesh(61, 61, 15.0, 0.5, 42);
  const DualMesh d = build_dual_mesh(mesh);
  const Index n = d.num_vertices;
  const VertexAdjacency g = vertex_adjacency(d);
  const DomainOrdering o = two_domain_ordering(g.offset, g.adj);
  ASSERT_EQ(static_cast<Index>(o.new2old.size()), n);
  std::vector<int> part(static_cast<std::size_t>(n), -1);
  for (Index k = 0; k < n; ++k) {
    ASSERT_EQ(part[o.new2old[k]], -1) << "not a permutation at " << k;
    part[o.new2old[k]] = k < o.a_end ? 0 : k < o.b_end ? 1 : 2;
  }
  for (Index e = 0; e < d.num_edges(); ++e) {
    const int pa = part[d.edge2vert[2 * e]], pb = part[d.edge2vert[2 * e + 1]];
    EXPECT_FALSE((pa == 0 && pb == 1) || (pa == 1 && pb == 0)) << "edge " << e << " joins the two domains";
  }
  const Index na = o.a_end, nb = o.b_end - o.a_end, ns = n - o.b_end;
  EXPECT_GT(ns, 0);
  EXPECT_LT(10 * ns, std::min(na, nb));
  EXPECT_LT(std::abs(na - nb), n / 10);

  // Block-diagonal matrix (off-diagonal blocks zero): ILU(0) in any order is exact.
  const BlockPattern p = edge_block_pattern(g);
  std::vector<Block> blocks(p.col.size(), Block::Zero());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Index v = 0; v < n; ++v) {
    Block b;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) b(i, j) = u(rng) + (i == j ? 4.0 : 0.0);
    blocks[p.diag[v]] = b;
  }
  Executor ex(2);
  BlockIlu0 ilu;
  ilu.set_ordering(p, o, &ex);
  ASSERT_TRUE(ilu.factorize_blocks(p, blocks));
  Eigen::VectorXd rhs(4 * n);
  for (Eigen::Index i = 0; i < rhs.size(); ++i) rhs[i] = u(rng);
  const Eigen::VectorXd x = ilu.solve(rhs);
  double err = 0.0;
  for (Index v = 0; v < n; ++v)
    err = std::max(err, (blocks[p.diag[v]] * x.segment<4>(4 * v) - rhs.segment<4>(4 * v)).cwiseAbs().maxCoeff());
  EXPECT_LT(err, 1e-12);
}

// GMRES + the two-domain block ILU(0) on a nonsymmetric, block diagonally dominant system on the
// edge pattern of a mesh: the true residual |b - A x| / |b| falls below the tolerance (the
// preconditioned one is what GMRES steers by; the two agree to a factor here), and 1 and 2 threads
// give the same bits.
TEST(EulerLinear, GmresWithTheBlockIluSolvesANonsymmetricBlockSystem) {
  const Mesh2 mesh = testing::wedge_mesh(43, 43, 15.0, 0.5, 7);
  const DualMesh d = build_dual_mesh(mesh);
  const Index n = d.num_vertices;
  const VertexAdjacency g = vertex_adjacency(d);
  const BlockPattern p = edge_block_pattern(g);
  const DomainOrdering ordering = two_domain_ordering(g.offset, g.adj);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Block> blocks(p.col.size());
  for (Index v = 0; v < n; ++v)
    for (Index q = p.row_ptr[v]; q < p.row_ptr[v + 1]; ++q) {
      Block b;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) b(i, j) = u(rng);
      // A neighbour block is -0.8 I plus random noise (nonsymmetric); the diagonal, 10 I plus
      // noise, dominates by a margin.
      blocks[q] = q == p.diag[v] ? Block(b + 10.0 * Block::Identity()) : Block(0.3 * b - 0.8 * Block::Identity());
    }
  Eigen::VectorXd rhs(4 * n);
  for (Eigen::Index i = 0; i < rhs.size(); ++i) rhs[i] = u(rng);
  Eigen::VectorXd x[2];
  for (int t = 0; t < 2; ++t) {
    Executor ex(t + 1);
    const BlockOperator a(&p, &blocks, &ex);
    Eigen::GMRES<BlockOperator, BlockIlu0> gmres;
    gmres.preconditioner().set_ordering(p, ordering, &ex);
    ASSERT_TRUE(gmres.preconditioner().factorize_blocks(p, blocks));
    gmres.set_restart(30);
    gmres.setMaxIterations(60);
    gmres.setTolerance(1e-8);
    gmres.compute(a);
    ASSERT_EQ(gmres.info(), Eigen::Success);
    x[t] = gmres.solve(rhs);
    EXPECT_TRUE(x[t].allFinite());
    EXPECT_LT(gmres.error(), 1e-8);
    EXPECT_LE(gmres.iterations(), 60);
    Eigen::VectorXd ax(rhs.size());
    a.multiply(x[t].data(), ax.data());
    EXPECT_LT((rhs - ax).norm() / rhs.norm(), 1e-6);
  }
  ASSERT_EQ(x[0].size(), x[1].size());
  EXPECT_EQ(std::memcmp(x[0].data(), x[1].data(), sizeof(double) * static_cast<std::size_t>(x[0].size())), 0);
}

}  // namespace
}  // namespace rebay::euler2d
