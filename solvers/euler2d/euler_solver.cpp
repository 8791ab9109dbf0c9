#include "euler2d/euler_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "core/error.hpp"

namespace rebay::euler2d {

namespace {

// Multistage coefficients for upwind schemes with local time steps (Blazek, Computational Fluid
// Dynamics, table 6.1): first-order and second-order spatial discretisation.
const std::vector<double>& rk_coefficients(int stages, int order) {
  static const std::vector<double> first[5] = {{1.0},
                                               {0.3333, 1.0},
                                               {0.1481, 0.4, 1.0},
                                               {0.0833, 0.2069, 0.4265, 1.0},
                                               {0.0533, 0.1263, 0.2375, 0.4414, 1.0}};
  static const std::vector<double> second[5] = {{1.0},
                                                {0.4242, 1.0},
                                                {0.1918, 0.4929, 1.0},
                                                {0.1084, 0.2602, 0.5052, 1.0},
                                                {0.0695, 0.1602, 0.2898, 0.5060, 1.0}};
  return order >= 2 ? second[stages - 1] : first[stages - 1];
}

std::string join_markers(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
  return s.empty() ? "(none)" : s;
}

}  // namespace

EulerSolver::EulerSolver(EulerOptions options, BoundaryConditions bcs)
    : options_(std::move(options)), bcs_(std::move(bcs)), executor_(options_.threads) {
  validate(options_);
  w_inf_ = free_stream_primitive(options_.gamma, options_.mach, options_.alpha_deg);
}

void EulerSolver::setup(const Mesh2& mesh) {
  mesh_ = mesh;
  dual_ = build_dual_mesh(mesh_);

  // Every marker needs a boundary condition, every boundary condition a marker.
  const auto& names = mesh_.marker_names;
  std::vector<BcKind> marker_kind(names.size(), BcKind::slip_wall);
  std::vector<char> used(names.size(), 0);
  for (Index f = 0; f < dual_.num_bfaces(); ++f) used[dual_.bface2marker[f]] = 1;
  for (std::size_t m = 0; m < names.size(); ++m) {
    const auto it = bcs_.find(names[m]);
    REBAY_CHECK(it != bcs_.end() || !used[m],
                "euler2d: boundary marker '" << names[m] << "' has no boundary condition; give one of "
                                             << "slip_wall, symmetry, far_field, supersonic_inflow, "
                                             << "supersonic_outflow (mesh markers: " << join_markers(names)
                                             << ")");
    if (it != bcs_.end()) marker_kind[m] = it->second;
  }
  for (const auto& [name, kind] : bcs_)
    REBAY_CHECK(std::find(names.begin(), names.end(), name) != names.end(),
                "euler2d: a boundary condition (" << to_string(kind) << ") is given for marker '" << name
                                                  << "', which the mesh does not have; mesh markers: "
                                                  << join_markers(names));
  marker_in_force_.assign(names.size(), 0);
  for (std::size_t m = 0; m < names.size(); ++m)
    marker_in_force_[m] = marker_kind[m] == BcKind::slip_wall ? 1 : 0;

  std::vector<BcKind> bface_kind(dual_.num_bfaces());
  for (Index f = 0; f < dual_.num_bfaces(); ++f) bface_kind[f] = marker_kind[dual_.bface2marker[f]];
  op_ = SpatialOperator(&dual_, mesh_.points, options_, std::move(bface_kind), w_inf_);
  if (options_.time == TimeScheme::implicit_euler) {
    implicit_.set_scalar_copy(options_.preconditioner == Preconditioner::ilut);
    implicit_.setup(dual_);
  }
  initialised_ = false;
}

void EulerSolver::initialise_free_stream() {
  initialise(std::vector<State>(static_cast<std::size_t>(mesh_.num_points()), w_inf_));
}

void EulerSolver::initialise(const std::vector<State>& primitive) {
  REBAY_CHECK(dual_.num_vertices > 0, "euler2d: initialise() before setup(mesh)");
  REBAY_CHECK(primitive.size() == static_cast<std::size_t>(dual_.num_vertices),
              "euler2d: the initial state has " << primitive.size() << " points but the mesh has "
                                                << dual_.num_vertices);
  for (std::size_t i = 0; i < primitive.size(); ++i) {
    const State& w = primitive[i];
    REBAY_CHECK(is_physical(w), "euler2d: the initial state at point "
                                    << i << " (" << mesh_.points[i].x() << ", " << mesh_.points[i].y()
                                    << ") is not physical: rho = " << w[0] << ", u = " << w[1]
                                    << ", v = " << w[2] << ", p = " << w[3]
                                    << " (density and pressure must be positive and finite)");
  }
  w_ = primitive;
  u_.resize(w_.size());
  for (std::size_t i = 0; i < w_.size(); ++i) u_[i] = conservative_from_primitive(w_[i], options_.gamma);
  history_.clear();
  iteration_ = 0;
  time_ = 0.0;
  cfl_ = options_.cfl_start;
  vertex_cfl_.assign(w_.size(), options_.cfl_start);
  lowest_cfl_ = options_.cfl_start;
  reference_residual_ = 0.0;
  cfl_max_since_ = 0;
  op_.set_limiter_frozen(false);
  initialised_ = true;
}

void EulerSolver::require_initialised() const {
  REBAY_CHECK(initialised_, "euler2d: the solver needs setup(mesh) and initialise() before iterating");
}

AeroCoefficients EulerSolver::coefficients() const {
  return aero_coefficients(dual_, mesh_.points, w_, marker_in_force_, options_);
}

std::vector<State> EulerSolver::residual(int order) {
  require_initialised();
  std::vector<State> r;
  if (options_.far_field_vortex)
    op_.set_far_field_circulation(0.5 * options_.mach * options_.ref_length * coefficients().cl);
  op_.evaluate(w_, order == 0 ? options_.order : order, r, executor_);
  return r;
}

void EulerSolver::fail_at(int iteration, Index v, const std::string& what) const {
  std::ostringstream s;
  s << "euler2d: " << what << " at iteration " << iteration;
  if (v != kNone) {
    const Vec2& x = mesh_.points[v];
    s << ", point " << v << " at (x, y) = (" << x.x() << ", " << x.y() << ")";
  }
  s << "; the solve stopped and keeps the last valid state (try lower [solver] cfl and cfl_max, or "
       "order = 1 to start)";
  throw Error(s.str());
}

void EulerSolver::check_residual(const std::vector<State>& r, int iteration) const {
  for (Index v = 0; v < dual_.num_vertices; ++v)
    if (!r[v].allFinite()) fail_at(iteration, v, "the residual is not finite (NaN or infinity)");
}

void EulerSolver::commit(const std::vector<State>& u_new, int iteration, const std::string& stage) {
  w_new_.resize(u_new.size());
  executor_.for_chunks(dual_.num_vertices, [&](Index begin, Index end) {
    for (Index v = begin; v < end; ++v) w_new_[v] = primitive_from_conservative(u_new[v], options_.gamma);
  });
  for (Index v = 0; v < dual_.num_vertices; ++v) {
    const State& w = w_new_[v];
    if (!is_physical(w)) {
      std::ostringstream what;
      what << (std::isfinite(w[0]) && std::isfinite(w[3]) ? (w[0] <= 0.0 ? "negative density" : "negative pressure")
                                                          : "NaN in the state")
           << " (rho = " << w[0] << ", p = " << w[3] << ") in the " << stage;
      fail_at(iteration, v, what.str());
    }
  }
}

IterationRecord EulerSolver::start_record() {
  IterationRecord rec;
  rec.iteration = iteration_ + 1;
  const AeroCoefficients c = coefficients();
  if (options_.far_field_vortex)
    op_.set_far_field_circulation(0.5 * options_.mach * options_.ref_length * c.cl);
  op_.evaluate(w_, options_.order, r_, executor_);
  check_residual(r_, rec.iteration);
  const auto n = static_cast<double>(dual_.num_vertices);
  for (int q = 0; q < 4; ++q) {
    double sum = 0.0;
    for (const State& r : r_) sum += r[q] * r[q];
    rec.residual[q] = std::sqrt(sum / n);
  }
  rec.first_order_edges = op_.first_order_fallbacks();
  rec.max_residual_point = 0;
  for (Index v = 1; v < dual_.num_vertices; ++v)
    if (std::fabs(r_[v][0]) > std::fabs(r_[rec.max_residual_point][0])) rec.max_residual_point = v;
  rec.cl = c.cl;
  rec.cd = c.cd;
  rec.cm = c.cm;

  if (reference_residual_ <= 0.0) reference_residual_ = std::max(rec.residual[0], 1e-300);
  const double orders = std::log10(reference_residual_ / std::max(rec.residual[0], 1e-300));
  if (-orders > options_.divergence_orders) {
    const Index worst = rec.max_residual_point;
    std::ostringstream what;
    what << "divergence: the density residual " << rec.residual[0] << " exceeds its first value "
         << reference_residual_ << " by more than " << options_.divergence_orders
         << " orders (largest at this point)";
    fail_at(rec.iteration, worst, what.str());
  }
  // Limiter freezing (euler_options.hpp).
  if (options_.freeze_limiter_orders > 0.0 && orders >= options_.freeze_limiter_orders)
    op_.set_limiter_frozen(true);
  // "At cfl_max": every vertex there (local CFL), as with one global CFL that ramps only after
  // unrelaxed steps; the median alone reaches it while the shock is still moving.
  if ((options_.local_cfl && options_.time == TimeScheme::implicit_euler ? lowest_cfl_ : cfl_) < options_.cfl_max) {
    cfl_max_since_ = 0;
  } else if (cfl_max_since_ == 0) {
    cfl_max_since_ = rec.iteration;
  }
  const int stall = options_.freeze_limiter_stall;
  if (stall > 0 && cfl_max_since_ > 0 && rec.iteration - cfl_max_since_ >= stall) {
    const double before = history_[static_cast<std::size_t>(rec.iteration - stall - 1)].residual[0];
    if (rec.residual[0] > 0.5 * before) op_.set_limiter_frozen(true);
  }
  rec.limiter_frozen = op_.limiter_frozen();
  return rec;
}

IterationRecord EulerSolver::iterate() {
  require_initialised();
  IterationRecord rec = start_record();
  switch (options_.time) {
    case TimeScheme::implicit_euler: implicit_step(rec); break;
    case TimeScheme::explicit_rk: explicit_step(rec); break;
    case TimeScheme::ssp_rk3: ssp_rk3_step(rec); break;
  }
  iteration_ = rec.iteration;
  rec.time = time_;
  history_.push_back(rec);
  return rec;
}

// Backward Euler in pseudo time: (|C_i|/dt_i + dR1/dU) dU = -R, dt_i = CFL |C_i| / lambda_i, then a
// per-vertex under-relaxation limiting the density and pressure change to max_relative_update, and
// the CFL ramp: up by cfl_ramp after an unrelaxed step, halved after a strongly relaxed one.
void EulerSolver::implicit_step(IterationRecord& rec) {
  const Index nv = dual_.num_vertices;
  const double g = options_.gamma;
  const double cfl_min = std::min(options_.cfl_min, options_.cfl_start);
  op_.spectral_radii(w_, lambda_, executor_);
  std::vector<State> rhs(nv);
  for (Index v = 0; v < nv; ++v) rhs[v] = -r_[v];
  diag_.resize(nv);
  LinearSolveReport lin;
  const bool local = options_.local_cfl;
  bool newton = options_.newton_krylov && op_.limiter_frozen() && !history_.empty() &&
                history_.back().relaxed_points == 0;
  for (int attempt = 0;; ++attempt) {
    for (Index v = 0; v < nv; ++v) diag_[v] = lambda_[v] / (local ? vertex_cfl_[v] : cfl_);
    implicit_.assemble(dual_, op_, u_, w_, diag_, executor_);
    if (newton) {
      // The residual r_ belongs to the state and operator settings of start_record().
      const NewtonOperator a(&op_, &u_, &r_, &diag_, options_.order, g, &executor_);
      lin = implicit_.solve_newton(a, rhs, du_, options_);
      // GMRES can stagnate (exact Jacobian, first-order preconditioner) and return a step near 0,
      // which would repeat forever: then this step uses the first-order Jacobian.
      if (lin.finite && lin.relative_residual < 0.9) break;
      newton = false;  // fall back to the first-order Jacobian, at most at cfl_max
      for (double& c : vertex_cfl_) c = std::min(c, options_.cfl_max);
      cfl_ = std::min(cfl_, options_.cfl_max);
      continue;
    }
    lin = implicit_.solve(rhs, du_, options_);
    if (lin.finite) break;
    if (attempt >= 4 || cfl_ <= cfl_min)
      fail_at(rec.iteration, kNone, "the linear solver failed (no finite solution) at CFL " + std::to_string(cfl_));
    cfl_ = std::max(cfl_min, 0.1 * cfl_);
    for (double& c : vertex_cfl_) c = std::max(cfl_min, 0.1 * c);
  }
  rec.cfl = cfl_;
  rec.linear_iterations = lin.iterations;
  rec.linear_residual = lin.relative_residual;
  rec.newton = newton;

  const double limit = options_.max_relative_update;
  u_new_.resize(nv);
  std::vector<double> alpha(nv, 1.0);
  executor_.for_chunks(nv, [&](Index begin, Index end) {
    for (Index v = begin; v < end; ++v) {
      const State& w = w_[v];
      const State& du = du_[v];
      double a = 1.0;
      if (std::fabs(du[0]) > limit * w[0]) a = limit * w[0] / std::fabs(du[0]);
      const double dp =
          (g - 1.0) * (du[3] - w[1] * du[1] - w[2] * du[2] + 0.5 * (w[1] * w[1] + w[2] * w[2]) * du[0]);
      if (std::fabs(dp) > limit * w[3]) a = std::min(a, limit * w[3] / std::fabs(dp));
      State un = u_[v] + a * du;
      for (int k = 0; k < 30 && !is_physical(primitive_from_conservative(un, g)); ++k) {
        a *= 0.5;
        un = u_[v] + a * du;
      }
      u_new_[v] = un;
      alpha[v] = a;
    }
  });
  double alpha_min = 1.0;
  for (Index v = 0; v < nv; ++v) {
    alpha_min = std::min(alpha_min, alpha[v]);
    rec.relaxed_points += alpha[v] < 1.0 ? 1 : 0;
  }
  commit(u_new_, rec.iteration, "implicit update");
  u_.swap(u_new_);
  w_.swap(w_new_);

  if (local) {
    // Per vertex: halve where strongly relaxed (alpha < 0.1), hold where mildly relaxed (a moving
    // shock is always relaxed; halving there too would pin it at a small CFL), ramp elsewhere, up
    // to newton_cfl_max after a Newton step. The reported CFL is the median.
    // In the Newton phase the linear solve steers the ramp (as SU2's CFL adaptation does): on
    // while GMRES reaches 0.25, held up to 0.5, halved (not below cfl_max) beyond.
    const double cap = newton && options_.newton_cfl_max > 0.0 ? std::max(options_.cfl_max, options_.newton_cfl_max)
                                                               : options_.cfl_max;
    double ramp = options_.cfl_ramp;
    if (newton && lin.relative_residual > 0.5) ramp = 0.5;
    else if (newton && lin.relative_residual > 0.25) ramp = 1.0;
    for (Index v = 0; v < nv; ++v) {
      if (alpha[v] < 0.1) {
        vertex_cfl_[v] = std::max(cfl_min, 0.5 * vertex_cfl_[v]);
      } else if (alpha[v] >= 1.0) {
        const double c = vertex_cfl_[v];
        vertex_cfl_[v] = ramp >= 1.0 ? std::min(cap, c * ramp) : std::max(c * ramp, std::min(c, options_.cfl_max));
      }
    }
    std::vector<double> sorted = vertex_cfl_;
    std::nth_element(sorted.begin(), sorted.begin() + nv / 2, sorted.end());
    cfl_ = sorted[static_cast<std::size_t>(nv / 2)];
    lowest_cfl_ = *std::min_element(vertex_cfl_.begin(), vertex_cfl_.end());
  } else if (alpha_min < 0.1) {
    cfl_ = std::max(cfl_min, 0.5 * cfl_);
  } else if (rec.relaxed_points == 0) {
    cfl_ = std::min(options_.cfl_max, cfl_ * options_.cfl_ramp);
  }
}

// Explicit multistage RK with local time steps dt_i = CFL |C_i| / lambda_i.
void EulerSolver::explicit_step(IterationRecord& rec) {
  const Index nv = dual_.num_vertices;
  op_.spectral_radii(w_, lambda_, executor_);
  rec.cfl = cfl_ = options_.cfl_start;
  const std::vector<double>& alpha = rk_coefficients(options_.rk_stages, options_.order);
  u_stage_.resize(nv);
  for (std::size_t s = 0; s < alpha.size(); ++s) {
    if (s > 0) {
      op_.evaluate(w_new_, options_.order, r_, executor_);
      check_residual(r_, rec.iteration);
    }
    const double a = alpha[s] * cfl_;
    executor_.for_chunks(nv, [&](Index begin, Index end) {
      for (Index v = begin; v < end; ++v) u_stage_[v] = u_[v] - (a / lambda_[v]) * r_[v];
    });
    commit(u_stage_, rec.iteration, "explicit Runge-Kutta stage " + std::to_string(s + 1));
  }
  u_.swap(u_stage_);
  w_.swap(w_new_);
}

// SSP-RK3 (Shu and Osher 1988) with one global time step dt = CFL min_i |C_i| / lambda_i, shortened
// to land on options.end_time.
void EulerSolver::ssp_rk3_step(IterationRecord& rec) {
  const Index nv = dual_.num_vertices;
  op_.spectral_radii(w_, lambda_, executor_);
  rec.cfl = cfl_ = options_.cfl_start;
  double dt = std::numeric_limits<double>::infinity();
  for (Index v = 0; v < nv; ++v) dt = std::min(dt, cfl_ * dual_.dual_area[v] / lambda_[v]);
  if (options_.end_time > 0.0 && time_ + dt > options_.end_time) dt = options_.end_time - time_;
  const std::vector<State> u0 = u_;
  const double weights[3][2] = {{0.0, 1.0}, {0.75, 0.25}, {1.0 / 3.0, 2.0 / 3.0}};
  u_stage_ = u0;
  for (int s = 0; s < 3; ++s) {
    if (s > 0) {
      op_.evaluate(w_new_, options_.order, r_, executor_);
      check_residual(r_, rec.iteration);
    }
    const double a = weights[s][0], b = weights[s][1];
    executor_.for_chunks(nv, [&](Index begin, Index end) {
      for (Index v = begin; v < end; ++v)
        u_stage_[v] = a * u0[v] + b * (u_stage_[v] - (dt / dual_.dual_area[v]) * r_[v]);
    });
    commit(u_stage_, rec.iteration, "SSP-RK3 stage " + std::to_string(s + 1));
  }
  u_.swap(u_stage_);
  w_.swap(w_new_);
  time_ += dt;
}

SolveReport EulerSolver::solve(const ProgressCallback& progress) {
  require_initialised();
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  reference_residual_ = 0.0;
  SolveReport report;
  const bool unsteady = options_.time == TimeScheme::ssp_rk3;
  double first = 0.0;
  while (report.iterations < options_.max_iterations) {
    if (unsteady && time_ >= options_.end_time) break;
    IterationRecord rec = iterate();
    rec.seconds = history_.back().seconds = elapsed();
    ++report.iterations;
    if (report.iterations == 1) first = rec.residual[0];
    report.orders = std::log10(std::max(first, 1e-300) / std::max(rec.residual[0], 1e-300));
    if (progress && !progress(rec)) {
      report.stop_reason = "stopped by callback";
      break;
    }
    if (!unsteady && (report.orders >= options_.tolerance_orders ||
                      rec.residual[0] <= options_.absolute_tolerance)) {
      report.converged = true;
      report.stop_reason = "converged";
      break;
    }
  }
  if (report.stop_reason.empty()) {
    if (unsteady && time_ >= options_.end_time) {
      report.converged = true;
      report.stop_reason = "end_time";
    } else {
      report.stop_reason = "max_iterations";
    }
  }
  report.seconds = elapsed();
  return report;
}

}  // namespace rebay::euler2d
