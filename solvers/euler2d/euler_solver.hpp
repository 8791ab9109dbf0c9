// EulerSolver: compressible 2D Euler flow on a rebay::Mesh2.
//
// Discretisation: vertex-centred, edge-based finite volumes on the median dual (dual_mesh.hpp), as in
// SU2; Roe / HLLC / Rusanov fluxes (numerical_flux.hpp); MUSCL with least-squares gradients and the
// Venkatakrishnan limiter (reconstruction.hpp); boundary conditions by marker name
// (boundary_conditions.hpp). Steady: implicit backward Euler with local time steps, a per-vertex CFL
// ramp and a first-order Jacobian solved by GMRES + block ILU(0) (implicit_system.hpp), switching to
// Jacobian-free Newton-Krylov steps once the limiter is frozen (newton_operator.hpp); or explicit
// multistage RK.
// Unsteady: SSP-RK3 with a global time step.
//
// Usage:
//   EulerSolver solver(options, {{"airfoil", BcKind::slip_wall}, {"farfield", BcKind::far_field}});
//   solver.setup(mesh);
//   solver.initialise_free_stream();           // or initialise(transferred_primitive_state)
//   SolveReport r = solver.solve([](const IterationRecord& it) { ...; return true; });
//   FlowFields f = solver.fields();  AeroCoefficients c = solver.coefficients();
//
// Failure: NaN, a non-positive density or pressure, or divergence (the density residual above its
// first value by options.divergence_orders) throws rebay::Error naming the iteration, the point and
// its position. The state is then the last valid one (never NaN). No file I/O here.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "euler2d/dual_mesh.hpp"
#include "euler2d/euler_options.hpp"
#include "euler2d/executor.hpp"
#include "euler2d/flow_fields.hpp"
#include "euler2d/gas_state.hpp"
#include "euler2d/implicit_system.hpp"
#include "euler2d/residual.hpp"
#include "mesh/mesh2.hpp"

namespace rebay::euler2d {

struct IterationRecord {
  int iteration = 0;             // 1-based, counted since initialise()
  double time = 0.0;             // unsteady: physical time after the step
  double cfl = 0.0;              // the CFL used by the step
  std::array<double, 4> residual{};  // RMS over vertices of R_i (integrated flux imbalance), per
                                     // equation: rho, rho u, rho v, rho E; of the state before the step
  double cl = 0.0, cd = 0.0, cm = 0.0;  // of the state before the step
  int linear_iterations = 0;
  double linear_residual = 0.0;  // relative (preconditioned) residual of the linear solve
  bool newton = false;           // the step used the Newton-Krylov operator
  Index relaxed_points = 0;      // implicit: vertices whose update was under-relaxed
  Index first_order_edges = 0;   // edges whose MUSCL states were unphysical (first order there)
  bool limiter_frozen = false;
  Index max_residual_point = kNone;  // the vertex with the largest density residual
  double seconds = 0.0;          // wall time since the start of solve()
};

struct SolveReport {
  int iterations = 0;            // iterations done by this solve()
  bool converged = false;        // steady: tolerance reached; unsteady: end time reached
  double orders = 0.0;           // steady: log10(first / last density residual) in this solve()
  double seconds = 0.0;
  std::string stop_reason;       // "converged", "max_iterations", "end_time", "stopped by callback"
};

// Called after every iteration; return false to stop the solve (for example on Ctrl-C).
using ProgressCallback = std::function<bool(const IterationRecord&)>;

class EulerSolver {
 public:
  EulerSolver(EulerOptions options, BoundaryConditions bcs);
  EulerSolver(const EulerSolver&) = delete;  // the operator points into the dual mesh
  EulerSolver& operator=(const EulerSolver&) = delete;

  // Builds the dual metrics, checks the mesh and that every marker has a boundary condition (and
  // every boundary condition a marker). The mesh is copied (its points are needed for forces and
  // messages).
  void setup(const Mesh2& mesh);
  void initialise_free_stream();
  // From a nodal primitive state (rho, u, v, p) per mesh point, e.g. transferred from a previous mesh.
  void initialise(const std::vector<State>& primitive);

  // One pseudo-time iteration (steady) or time step (ssp_rk3).
  IterationRecord iterate();
  // Steady: iterates until converged or max_iterations; unsteady: until options.end_time.
  SolveReport solve(const ProgressCallback& progress = {});

  // Accessors.
  const EulerOptions& options() const { return options_; }
  const DualMesh& dual() const { return dual_; }
  const Mesh2& mesh() const { return mesh_; }
  const std::vector<State>& conservative() const { return u_; }
  const std::vector<State>& primitive() const { return w_; }
  FlowFields fields() const { return flow_fields(w_, options_); }
  AeroCoefficients coefficients() const;
  const std::vector<IterationRecord>& history() const { return history_; }
  double time() const { return time_; }
  double cfl() const { return cfl_; }
  // The residual of the current state (order 1 or 2; 0 = options.order), for checks and tests.
  std::vector<State> residual(int order = 0);
  // Flux evaluations (edges and boundary faces) so far, for the benchmark.
  long long flux_evaluations() const { return op_.flux_evaluations(); }

 private:
  void require_initialised() const;
  IterationRecord start_record();
  void check_residual(const std::vector<State>& r, int iteration) const;
  [[noreturn]] void fail_at(int iteration, Index vertex, const std::string& what) const;
  void implicit_step(IterationRecord& rec);
  void explicit_step(IterationRecord& rec);
  void ssp_rk3_step(IterationRecord& rec);
  // Primitive states of candidate conservative states; throws at the first unphysical one.
  void commit(const std::vector<State>& u_new, int iteration, const std::string& stage);

  EulerOptions options_;
  BoundaryConditions bcs_;
  Executor executor_;
  Mesh2 mesh_;
  DualMesh dual_;
  SpatialOperator op_;
  ImplicitSystem implicit_;
  std::vector<char> marker_in_force_;
  State w_inf_ = State::Zero();

  std::vector<State> u_, w_;       // conservative and primitive nodal states
  std::vector<State> r_, du_, u_new_, w_new_, u_stage_;
  std::vector<double> lambda_, diag_;
  std::vector<double> vertex_cfl_;   // implicit, local_cfl: the CFL of each vertex
  double lowest_cfl_ = 0.0;          // and the smallest of them

  std::vector<IterationRecord> history_;
  int iteration_ = 0;
  double time_ = 0.0;
  double cfl_ = 0.0;
  double reference_residual_ = 0.0;  // first density residual of the current solve()
  int cfl_max_since_ = 0;            // iteration from which the CFL has been at cfl_max (0: not)
  bool initialised_ = false;
};

}  // namespace rebay::euler2d
