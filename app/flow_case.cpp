#include "flow_case.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace rebay::app {

namespace e2 = euler2d;

e2::EulerOptions euler_options(const CaseConfig& config) {
  const FlowOptions& f = config.flow;
  const SolverOptions& s = config.solver;
  e2::EulerOptions o;
  o.gamma = f.gamma;
  o.mach = f.mach;
  o.alpha_deg = f.alpha_deg;
  o.ref_length = f.reference_length;
  o.moment_centre = f.moment_center;
  o.flux = e2::flux_scheme_from_name(s.flux);
  o.entropy_fix = s.entropy_fix;
  o.order = s.order;
  o.limiter = e2::limiter_from_name(s.limiter);
  o.limiter_k = s.limiter_k;
  o.freeze_limiter_orders = s.freeze_limiter_orders;
  o.freeze_limiter_stall = s.freeze_limiter_stall;
  o.time = e2::time_scheme_from_name(s.time);
  o.cfl_start = s.cfl;
  o.cfl_max = s.cfl_max;
  o.cfl_ramp = s.cfl_ramp;
  o.cfl_min = s.cfl_min;
  o.rk_stages = s.rk_stages;
  o.max_iterations = s.iterations;
  o.tolerance_orders = s.tolerance;
  o.absolute_tolerance = s.absolute_tolerance;
  o.end_time = s.end_time;
  o.max_relative_update = s.max_relative_update;
  o.preconditioner = s.preconditioner == "ilut" ? e2::Preconditioner::ilut : e2::Preconditioner::block_ilu0;
  o.linear_max_iterations = s.linear_iterations;
  o.linear_tolerance = s.linear_tolerance;
  o.divergence_orders = s.divergence_orders;
  o.threads = s.threads;
  for (const BoundaryConditionOption& c : config.boundary.conditions) o.far_field_vortex |= c.vortex;
  try {
    e2::validate(o);
  } catch (const Error& e) {
    REBAY_FAIL(config.file.string() << ": [solver]/[flow]: " << e.what());
  }
  return o;
}

e2::BoundaryConditions boundary_conditions(const CaseConfig& config) {
  e2::BoundaryConditions bcs;
  for (const BoundaryConditionOption& c : config.boundary.conditions) {
    e2::BcKind kind = e2::bc_kind_from_name(c.kind);
    if (kind == e2::BcKind::slip_wall && !c.monitor) kind = e2::BcKind::symmetry;  // same flux, no forces
    bcs[c.marker] = kind;
  }
  return bcs;
}

std::vector<double> solution_field(const std::vector<e2::State>& w, const std::string& name,
                                   const e2::EulerOptions& o) {
  const double g = o.gamma, p_inf = 1.0 / g, q_inf = 0.5 * o.mach * o.mach;
  std::vector<double> out(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    const e2::State& s = w[i];
    const double speed = std::hypot(s[1], s[2]);
    if (name == "density") out[i] = s[0];
    else if (name == "pressure") out[i] = s[3];
    else if (name == "velocity") out[i] = speed;
    else if (name == "mach") out[i] = speed / e2::sound_speed(s, g);
    else if (name == "entropy") out[i] = (s[3] / p_inf) * std::pow(1.0 / s[0], g) - 1.0;
    else if (name == "pressure_coefficient") out[i] = (s[3] - p_inf) / q_inf;
    else if (name == "total_enthalpy") out[i] = g / (g - 1.0) * s[3] / s[0] + 0.5 * speed * speed;
    else REBAY_FAIL("internal: unknown solution field '" << name << "'");
  }
  return out;
}

void add_solution_fields(MeshFields& fields, const std::vector<e2::State>& w, const CaseConfig& config) {
  const e2::EulerOptions o = euler_options(config);
  // Dimensional scaling: rho_inf -> density, p_inf = 1/gamma -> pressure, c_inf = 1 -> sqrt(gamma p / rho).
  const bool dimensional = config.flow.density > 0.0;
  const double rho_ref = dimensional ? config.flow.density : 1.0;
  const double p_ref = dimensional ? config.flow.pressure * o.gamma : 1.0;
  const double c_ref = dimensional ? std::sqrt(o.gamma * config.flow.pressure / config.flow.density) : 1.0;
  for (const std::string& name : config.output.fields) {
    if (name == "velocity") {
      std::vector<Vec2> v(w.size());
      for (std::size_t i = 0; i < w.size(); ++i) v[i] = c_ref * Vec2(w[i][1], w[i][2]);
      fields.point_fields.push_back(Field::vectors("velocity", v));
      continue;
    }
    std::vector<double> values = solution_field(w, name, o);
    const double scale = name == "density" ? rho_ref
                         : name == "pressure" ? p_ref
                         : name == "total_enthalpy" ? c_ref * c_ref
                                                    : 1.0;
    if (scale != 1.0)
      for (double& v : values) v *= scale;
    fields.point_fields.push_back(Field::scalar(name, std::move(values)));
  }
}

std::shared_ptr<SolutionSnapshot> solution_snapshot(const Mesh2& mesh, const std::vector<e2::State>& w,
                                                    const e2::EulerOptions& o) {
  auto snapshot = std::make_shared<SolutionSnapshot>();
  snapshot->mesh = mesh;
  for (const std::string& name : known_sensors()) snapshot->sensors[name] = solution_field(w, name, o);
  const double g = o.gamma;
  snapshot->scales = {{"mach", o.mach},
                      {"density", 1.0},
                      {"pressure", 1.0 / g},
                      {"velocity", o.mach},
                      {"entropy", 1.0},
                      {"total_enthalpy", 1.0 / (g - 1.0) + 0.5 * o.mach * o.mach}};
  return snapshot;
}

void write_solver_history(const std::filesystem::path& path, const std::vector<e2::IterationRecord>& history) {
  atomic_write_stream(path, [&](std::ostream& out) {
    out << "iteration,res_rho,res_rhou,res_rhov,res_rhoE,CL,CD,CM,cfl,linear_iterations,seconds\n";
    for (const e2::IterationRecord& r : history)
      out << fmt::format("{},{:.6e},{:.6e},{:.6e},{:.6e},{:.8f},{:.8f},{:.8f},{:.4g},{},{:.3f}\n", r.iteration,
                         r.residual[0], r.residual[1], r.residual[2], r.residual[3], r.cl, r.cd, r.cm, r.cfl,
                         r.linear_iterations, r.seconds);
  });
}

namespace {
std::atomic<bool> g_interrupted{false};

extern "C" void on_sigint(int) {
  if (g_interrupted.exchange(true)) std::_Exit(130);
}
}  // namespace

void install_interrupt_handler() { std::signal(SIGINT, on_sigint); }
bool interrupted() { return g_interrupted.load(); }

std::string iteration_text(const e2::IterationRecord& r) {
  return fmt::format("iteration {}, residual {:.3e}, CL {:.5f}, CD {:.5f}, CFL {:.3g}", r.iteration, r.residual[0],
                     r.cl, r.cd, r.cfl);
}

}  // namespace rebay::app

#include <unistd.h>

#include "terminal.hpp"

namespace rebay::app {

euler2d::SolveReport run_solver(euler2d::EulerSolver& solver, const std::string& label, int log_every) {
  Progress progress(label);
  const bool tty = isatty(fileno(stderr)) != 0;
  const euler2d::SolveReport report = solver.solve([&](const euler2d::IterationRecord& r) {
    progress.update(iteration_text(r));
    if (!tty && log_every > 0 && r.iteration % log_every == 0) {
      std::printf("%s: %s\n", label.c_str(), iteration_text(r).c_str());
      std::fflush(stdout);
    }
    return !interrupted();
  });
  progress.finish();
  return report;
}

}  // namespace rebay::app

#include "preview/mesh_png.hpp"

namespace rebay::app {

void write_solution_preview(const std::filesystem::path& path, const Mesh2& mesh,
                            const std::vector<euler2d::State>& primitive, const CaseConfig& config,
                            const std::string& title) {
  const std::vector<double> colour = solution_field(primitive, config.output.preview_field, euler_options(config));
  PreviewOptions preview;
  preview.width = config.output.preview_width;
  preview.point_field = &colour;
  preview.title = title;
  if (config.output.preview_view.size() == 4) {
    const auto& v = config.output.preview_view;
    preview.view_lower = Vec2(v[0], v[1]);
    preview.view_upper = Vec2(v[2], v[3]);
  }
  write_mesh_png(path, mesh, preview);
}

}  // namespace rebay::app
