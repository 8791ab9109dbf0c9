// EulerOptions and BoundaryConditions: everything a 2D Euler solve is configured by, as plain data.
//
// Non-dimensional free-stream scaling (used everywhere in solvers/euler2d):
//   rho_inf = 1, c_inf = 1 (so p_inf = 1 / gamma), |u_inf| = mach, direction alpha_deg from +x;
//   lengths are in units of the mesh coordinates, the reference length (chord) is ref_length.
// A case parser fills these structs; every member has a default that makes sense for a transonic
// airfoil. The *_from_name() helpers turn case-file words into enums with a message naming the
// allowed values.
#pragma once

#include <map>
#include <string>
#include <string_view>

#include "core/types.hpp"

namespace rebay::euler2d {

// Numerical flux across a median-dual face.
enum class FluxScheme { roe, hllc, rusanov };

// Pseudo-time / time integration.
//   implicit_euler: steady; backward Euler, local time steps, CFL ramp, first-order Jacobian.
//   explicit_rk:    steady; multistage Runge-Kutta with local time steps (the fallback).
//   ssp_rk3:        unsteady; third-order strong-stability-preserving RK, one global time step.
enum class TimeScheme { implicit_euler, explicit_rk, ssp_rk3 };

// Boundary condition kinds, applied per boundary marker.
//   slip_wall:          inviscid wall (flux p n); contributes to the forces.
//   symmetry:           the same flux as slip_wall; does not contribute to the forces.
//   far_field:          characteristic (Riemann-invariant) far field with the free stream outside.
//   supersonic_inflow:  everything imposed from the free stream.
//   supersonic_outflow: everything extrapolated from the interior.
// Slope limiter of the MUSCL reconstruction (Venkatakrishnan 1995):
//   venkatakrishnan:      eps^2 = (K h)^3 with h = sqrt(dual area), the original local form;
//   venkatakrishnan_wang: eps^2 = (K (max W - min W over the mesh))^2 per variable (Wang's
//                         scale-invariant form, as SU2's VENKATAKRISHNAN_WANG): the limiter does not
//                         clip smooth extrema on fine cells (stagnation points), converges better.
enum class Limiter { none, venkatakrishnan, venkatakrishnan_wang };

// Preconditioner of the implicit scheme's BiCGSTAB: block ILU(0) on the 4x4 blocks (default, fast)
// or Eigen's scalar IncompleteLUT (ilut_drop_tolerance, ilut_fill_factor).
enum class Preconditioner { block_ilu0, ilut };

// Krylov solver of the implicit scheme (block_ilu0 preconditioner; ilut always uses BiCGSTAB):
// Eigen's restarted GMRES (default) or Eigen's BiCGSTAB.
enum class LinearSolver { gmres, bicgstab };

enum class BcKind { slip_wall, symmetry, far_field, supersonic_inflow, supersonic_outflow };

// Marker name (Mesh2::marker_names) -> boundary condition. Every marker of the mesh needs one.
using BoundaryConditions = std::map<std::string, BcKind>;

struct EulerOptions {
  // Gas and free stream.
  double gamma = 1.4;
  double mach = 0.8;
  double alpha_deg = 0.0;

  // Space discretisation.
  FluxScheme flux = FluxScheme::roe;
  double entropy_fix = 0.1;      // Harten's fix on the acoustic waves: delta = entropy_fix * c_roe
  int order = 2;                 // 1: first order; 2: MUSCL, least-squares gradients
  Limiter limiter = Limiter::venkatakrishnan_wang;
  double limiter_k = 0.05;       // K of the limiter (see Limiter; about 0.02..0.2 for _wang,
                                 // 0.3..10 for the local form)
  // Limited shock solutions often stop converging in a limit cycle of the limiter (1e-4..1e-6), or
  // creep; freezing the limiter values removes it (as SU2's LIMITER_ITER). The limiter freezes when
  // the density residual has dropped freeze_limiter_orders below its first value, or when, with the
  // CFL at cfl_max for freeze_limiter_stall iterations, it fell by less than a factor 2 over them.
  // 0 disables either rule.
  double freeze_limiter_orders = 2.0;
  int freeze_limiter_stall = 10;

  // Time integration.
  TimeScheme time = TimeScheme::implicit_euler;
  double cfl_start = 5.0;        // first pseudo-time CFL (explicit: the constant CFL)
  double cfl_max = 1000.0;       // implicit: ramp ceiling
  double cfl_ramp = 1.5;         // implicit: factor per iteration while the iteration is healthy
  double cfl_min = 0.5;          // implicit: floor when the CFL is cut back (at most cfl_start)
  // implicit: local CFL adaptation (as SU2's CFL_ADAPT): every vertex has its own CFL, halved
  // where the update was under-relaxed and ramped elsewhere, so a few shock points do not hold the
  // whole field back. false: one global CFL, ramped only after an iteration without relaxation.
  bool local_cfl = true;
  int rk_stages = 4;             // explicit_rk: 1..5 stages (Jameson coefficients)
  int max_iterations = 2000;     // steady: pseudo-time iterations; unsteady: time steps
  double tolerance_orders = 6.0; // steady: stop when the density residual fell this many orders
  double absolute_tolerance = 0.0;  // steady: also stop when the density RMS residual <= this
  double end_time = 0.0;         // ssp_rk3: physical end time (non-dimensional, c_inf = 1)
  double max_relative_update = 0.2;  // implicit: per-vertex under-relaxation of rho and p changes

  // Linear solver (implicit): Eigen's GMRES (or BiCGSTAB) on the block matrix, preconditioned by
  // block ILU(0); or BiCGSTAB with IncompleteLUT on a scalar copy.
  Preconditioner preconditioner = Preconditioner::block_ilu0;
  LinearSolver linear_solver = LinearSolver::gmres;
  int gmres_restart = 30;
  // Loose solves are enough: with the first-order Jacobian the outer iteration converges no faster
  // for exact solves (bench_euler, 2e4 points: 100 iterations at 1e-4 took as many steps as 10 at
  // 0.1, which bench_euler uses). The defaults equal the case file's ([solver] linear_iterations,
  // linear_tolerance; test CaseSections.SolverDefaultsAreTheEulerSolversDefaults).
  int linear_max_iterations = 25;
  double linear_tolerance = 1e-2;  // relative residual of the linear system
  // Newton-Krylov end phase (newton_operator.hpp): once the limiter is frozen and the last step was
  // not under-relaxed, solve with the exact Jacobian applied matrix-free (one residual evaluation
  // per GMRES iteration) instead of the first-order one. false: first-order Jacobian throughout.
  bool newton_krylov = true;
  int newton_max_iterations = 20;
  double newton_tolerance = 1e-2;
  // CFL ceiling of the Newton-Krylov phase (each vertex ramps on by cfl_ramp per step past cfl_max;
  // back to cfl_max when a Newton solve fails). 0: cfl_max.
  double newton_cfl_max = 1e5;
  double ilut_drop_tolerance = 1e-4;
  int ilut_fill_factor = 2;

  // Robustness: the solve stops with rebay::Error when the density residual exceeds its first
  // value by this many orders, or on NaN, or a non-positive density or pressure.
  double divergence_orders = 5.0;

  // Far field of a lifting body: correct the far-field state by the point vortex of the current
  // lift (at moment_centre), lagged by one iteration; subsonic free streams only. It removes most of
  // the lift's dependence on the far-field distance. Leave off when walls reach the far field
  // (channels), where the wall "lift" is not a circulation.
  bool far_field_vortex = false;

  // Forces: coefficients over the slip_wall markers, reference length and moment centre.
  double ref_length = 1.0;
  Vec2 moment_centre = Vec2(0.25, 0.0);

  // Threads for edge and vertex loops (TBB): 0 = all cores, 1 = serial. Results are bit-identical
  // for any value.
  int threads = 0;
};

// Case-file words: "roe", "hllc", "rusanov"; "implicit", "explicit", "ssp_rk3" (also
// "implicit_euler", "explicit_rk"); "slip_wall" (also "wall", "euler_wall"), "symmetry",
// "far_field" (also "farfield"), "supersonic_inflow", "supersonic_outflow" (also "extrapolation").
FluxScheme flux_scheme_from_name(std::string_view name);
Limiter limiter_from_name(std::string_view name);  // "none", "venkatakrishnan", "venkatakrishnan_wang"
TimeScheme time_scheme_from_name(std::string_view name);
BcKind bc_kind_from_name(std::string_view name);
const char* to_string(FluxScheme f);
const char* to_string(TimeScheme t);
const char* to_string(Limiter l);
const char* to_string(BcKind b);

// Checks ranges (gamma > 1, mach > 0, order 1 or 2, CFLs positive, ...); throws rebay::Error naming
// the member, the value and the allowed range.
void validate(const EulerOptions& options);

}  // namespace rebay::euler2d
