#include "config/case_sections.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace rebay::config {

namespace {

using S = ParamSpec;
using T = ParamType;

std::string number(double v) { return to_string(ParamValue(v)); }

std::string join(std::span<const std::string> words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

const std::vector<std::string> kFluxes = {"roe", "hllc", "rusanov"};
const std::vector<std::string> kLimiters = {"none", "venkatakrishnan", "venkatakrishnan_wang"};
const std::vector<std::string> kTimes = {"implicit", "implicit_euler", "explicit", "explicit_rk", "ssp_rk3"};
const std::vector<std::string> kPreconditioners = {"block_ilu0", "ilut"};
const std::vector<std::string> kBoundaryKinds = {"slip_wall",         "wall",
                                                 "euler_wall",        "symmetry",
                                                 "far_field",         "farfield",
                                                 "supersonic_inflow", "supersonic_outflow",
                                                 "extrapolation"};
const std::vector<std::string> kTransfers = {"interpolate", "conservative"};

bool is_wall(const std::string& kind) { return kind == "slip_wall" || kind == "wall" || kind == "euler_wall"; }

}  // namespace

double in_range(const ParamTable& t, const std::string& key, double value, double lo, double hi) {
  if (!(std::isfinite(value) && value >= lo && value <= hi)) {
    std::string message = "must be in [";
    message += number(lo);
    message += ", ";
    message += hi == kInf ? std::string("inf)") : number(hi) + "]";
    message += ", got ";
    message += number(value);
    t.fail(key, message);
  }
  return value;
}

int int_in_range(const ParamTable& t, const std::string& key, std::int64_t value, std::int64_t lo,
                 std::int64_t hi) {
  if (value < lo || value > hi)
    t.fail(key, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                    std::to_string(value));
  return static_cast<int>(value);
}

const std::string& one_of(const ParamTable& t, const std::string& key, const std::string& value,
                          std::span<const std::string> allowed, const std::string& what) {
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return value;
  const std::string near = closest_match(value, allowed);
  t.fail(key, "unknown " + what + " '" + value + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?") +
                  " (allowed: " + join(allowed) + ")");
}

ParamTable number_as_list(const ParamTable& t, const std::string& key) {
  const ParamTable::Entry* e = t.find(key);
  if (!e || (type_of(e->value) != T::Double && type_of(e->value) != T::Integer)) return t;
  ParamTable copy = t;
  copy.set(key, ParamValue(std::vector<double>{t.get_double(key)}), e->location);
  return copy;
}

// ---- [flow] ----

const std::vector<ParamSpec>& flow_specs() {
  static const std::vector<ParamSpec> specs = {
      S::with_default("mach", 0.5, "free-stream Mach number (> 0)"),
      S::with_default("alpha", 0.0, "angle of attack in degrees, from +x towards +y, in [-90, 90]"),
      S::with_default("gamma", 1.4, "ratio of specific heats (> 1)"),
      S::with_default("reference_length", 1.0, "length that divides the force coefficients (> 0)"),
      S::optional_param("moment_center", T::DoubleList, "[x, y] of the moment coefficient, default [0.25, 0]"),
      S::optional_param("density", T::Double, "dimensional free-stream density for the outputs (> 0)"),
      S::optional_param("pressure", T::Double, "dimensional free-stream pressure for the outputs (> 0)")};
  return specs;
}

FlowOptions build_flow(const ParamTable& f) {
  f.validate(flow_specs());
  FlowOptions o;
  o.mach = in_range(f, "mach", f.get_double("mach", o.mach), 1e-3, 50.0);
  o.alpha_deg = in_range(f, "alpha", f.get_double("alpha", o.alpha_deg), -90.0, 90.0);
  o.gamma = f.get_double("gamma", o.gamma);
  if (!(o.gamma > 1.0 && o.gamma <= 5.0 / 3.0 + 1e-12))
    f.fail("gamma", "must be in (1, 5/3], got " + number(o.gamma));
  o.reference_length = f.get_positive("reference_length", 1.0);
  if (f.contains("moment_center")) {
    const std::vector<double>& c = f.get_doubles("moment_center");
    if (c.size() != 2) f.fail("moment_center", "expected two numbers [x, y], got " + std::to_string(c.size()));
    o.moment_center = Vec2(c[0], c[1]);
  }
  if (f.contains("density") != f.contains("pressure"))
    f.fail(f.contains("density") ? "density" : "pressure",
           "give both flow.density and flow.pressure (the dimensional free stream), or neither");
  if (f.contains("density")) {
    o.density = f.get_positive("density");
    o.pressure = f.get_positive("pressure");
  }
  return o;
}

// ---- [boundary] ----

BoundaryOptions build_boundary(const ParamTable& b, const std::vector<std::string>& markers) {
  BoundaryOptions out;
  for (const ParamTable::Entry& e : b.entries()) {
    if (!markers.empty() && std::find(markers.begin(), markers.end(), e.key) == markers.end()) {
      const std::string near = closest_match(e.key, markers);
      b.fail(e.key, "no boundary of the geometry has the marker '" + e.key + "'" +
                        (near.empty() ? "" : "; did you mean '" + near + "'?") + " (markers: " + join(markers) +
                        ")");
    }
    BoundaryConditionOption c;
    c.marker = e.key;
    const ParamType type = type_of(e.value);
    if (type == T::String) {
      c.kind = one_of(b, e.key, b.get_string(e.key), kBoundaryKinds, "boundary condition");
      c.monitor = is_wall(c.kind);
    } else if (type == T::Table) {
      const ParamTable& t = b.get_table(e.key);
      t.validate(std::vector<ParamSpec>{
          S::required_param("type", T::String, "the condition: " + join(kBoundaryKinds)),
          S::optional_param("monitor", T::Bool, "count this wall in CL, CD, CM (walls: default true)"),
          S::optional_param("vortex", T::Bool, "far_field: correct the far-field state by the lift's point vortex")});
      c.kind = one_of(t, "type", t.get_string("type"), kBoundaryKinds, "boundary condition");
      c.monitor = t.get_bool("monitor", is_wall(c.kind));
      if (c.monitor && !is_wall(c.kind))
        t.fail("monitor", "only a slip wall carries forces; '" + c.kind + "' cannot be monitored");
      c.vortex = t.get_bool("vortex", false);
      if (c.vortex && c.kind != "far_field" && c.kind != "farfield")
        t.fail("vortex", "applies to a far_field condition only, not '" + c.kind + "'");
    } else {
      b.fail(e.key, "must be a condition name (\"slip_wall\") or a table { type = \"slip_wall\", monitor = "
                    "true }, got a " + std::string(to_string(type)));
    }
    out.conditions.push_back(c);
  }
  // The vortex correction is one setting of the solver: every far field has it, or none.
  for (const BoundaryConditionOption& c : out.conditions)
    for (const BoundaryConditionOption& d : out.conditions)
      if ((c.kind == "far_field" || c.kind == "farfield") && (d.kind == "far_field" || d.kind == "farfield") &&
          c.vortex != d.vortex)
        b.fail(c.vortex ? d.marker : c.marker, "give every far_field the same 'vortex' setting ('" + c.marker +
                                                   "' and '" + d.marker + "' differ)");
  return out;
}

// ---- [solver] ----

const std::vector<ParamSpec>& solver_specs() {
  static const std::vector<ParamSpec> specs = {
      S::with_default("flux", std::string("roe"), "numerical flux: roe | hllc | rusanov"),
      S::with_default("order", std::int64_t{2}, "1: first order; 2: MUSCL with least-squares gradients"),
      S::with_default("limiter", std::string("venkatakrishnan_wang"),
                      "none | venkatakrishnan | venkatakrishnan_wang"),
      S::with_default("limiter_k", 0.05, "K of the Venkatakrishnan limiter (> 0)"),
      S::with_default("entropy_fix", 0.1, "Harten's entropy fix of the Roe flux, [0, 1)"),
      S::with_default("time", std::string("implicit"), "implicit | explicit (steady) | ssp_rk3 (unsteady)"),
      S::with_default("cfl", 5.0, "first CFL number (explicit: the CFL)"),
      S::with_default("cfl_max", 1000.0, "implicit: largest CFL of the ramp"),
      S::with_default("cfl_ramp", 1.5, "implicit: CFL growth per healthy iteration (>= 1)"),
      S::with_default("cfl_min", 0.5, "implicit: floor when the CFL is cut back"),
      S::with_default("rk_stages", std::int64_t{4}, "explicit: Runge-Kutta stages, 1..5"),
      S::with_default("iterations", std::int64_t{2000}, "steady: pseudo-time iterations; unsteady: time steps"),
      S::with_default("tolerance", 6.0, "steady: orders of density-residual drop to stop at"),
      S::with_default("absolute_tolerance", 0.0, "steady: also stop at this density RMS residual"),
      S::with_default("end_time", 0.0, "ssp_rk3: physical end time (non-dimensional, c_inf = 1)"),
      S::with_default("max_relative_update", 0.2, "implicit: largest relative change of rho and p per step"),
      S::with_default("preconditioner", std::string("block_ilu0"), "implicit: block_ilu0 | ilut"),
      S::with_default("linear_iterations", std::int64_t{25}, "implicit: BiCGSTAB iterations per step"),
      S::with_default("linear_tolerance", 1e-2, "implicit: relative residual of the linear solve"),
      S::with_default("freeze_limiter_orders", 2.0, "freeze the limiter after this drop (0: never)"),
      S::with_default("freeze_limiter_stall", std::int64_t{10}, "or after this many stalled iterations (0: never)"),
      S::with_default("divergence_orders", 5.0, "stop with an error when the residual grows this much"),
      S::with_default("threads", std::int64_t{0}, "threads of the edge loops (0: all cores)")};
  return specs;
}

SolverOptions build_solver(const ParamTable& s) {
  s.validate(solver_specs());
  SolverOptions o;
  o.flux = one_of(s, "flux", s.get_string("flux", o.flux), kFluxes, "flux");
  o.order = static_cast<int>(s.get_integer("order", o.order));
  if (o.order != 1 && o.order != 2) s.fail("order", "must be 1 or 2, got " + std::to_string(o.order));
  o.limiter = one_of(s, "limiter", s.get_string("limiter", o.limiter), kLimiters, "limiter");
  o.limiter_k = in_range(s, "limiter_k", s.get_double("limiter_k", o.limiter_k), 1e-6, 100.0);
  o.entropy_fix = in_range(s, "entropy_fix", s.get_double("entropy_fix", o.entropy_fix), 0.0, 0.999);
  o.time = one_of(s, "time", s.get_string("time", o.time), kTimes, "time scheme");
  o.cfl = in_range(s, "cfl", s.get_double("cfl", o.cfl), 1e-3, 1e6);
  o.cfl_max = in_range(s, "cfl_max", s.get_double("cfl_max", std::max(o.cfl_max, o.cfl)), o.cfl, 1e8);
  o.cfl_ramp = in_range(s, "cfl_ramp", s.get_double("cfl_ramp", o.cfl_ramp), 1.0, 10.0);
  o.cfl_min = in_range(s, "cfl_min", s.get_double("cfl_min", std::min(o.cfl_min, o.cfl)), 1e-4, o.cfl);
  o.rk_stages = int_in_range(s, "rk_stages", s.get_integer("rk_stages", o.rk_stages), 1, 5);
  o.iterations = int_in_range(s, "iterations", s.get_integer("iterations", o.iterations), 1, 10000000);
  o.tolerance = in_range(s, "tolerance", s.get_double("tolerance", o.tolerance), 0.0, 16.0);
  o.absolute_tolerance = in_range(s, "absolute_tolerance", s.get_double("absolute_tolerance", 0.0), 0.0, kInf);
  o.end_time = in_range(s, "end_time", s.get_double("end_time", 0.0), 0.0, kInf);
  if ((o.time == "ssp_rk3") != (o.end_time > 0.0)) {
    if (o.time == "ssp_rk3") s.fail("time", "the unsteady scheme ssp_rk3 needs solver.end_time > 0");
    s.fail("end_time", "applies to time = \"ssp_rk3\" only (time is \"" + o.time + "\")");
  }
  o.max_relative_update =
      in_range(s, "max_relative_update", s.get_double("max_relative_update", o.max_relative_update), 1e-3, 1e3);
  o.preconditioner =
      one_of(s, "preconditioner", s.get_string("preconditioner", o.preconditioner), kPreconditioners, "preconditioner");
  o.linear_iterations =
      int_in_range(s, "linear_iterations", s.get_integer("linear_iterations", o.linear_iterations), 1, 1000);
  o.linear_tolerance = in_range(s, "linear_tolerance", s.get_double("linear_tolerance", o.linear_tolerance), 1e-12, 1.0);
  o.freeze_limiter_orders =
      in_range(s, "freeze_limiter_orders", s.get_double("freeze_limiter_orders", o.freeze_limiter_orders), 0.0, 16.0);
  o.freeze_limiter_stall =
      int_in_range(s, "freeze_limiter_stall", s.get_integer("freeze_limiter_stall", o.freeze_limiter_stall), 0, 1000000);
  o.divergence_orders = in_range(s, "divergence_orders", s.get_double("divergence_orders", o.divergence_orders), 0.5, 50.0);
  o.threads = int_in_range(s, "threads", s.get_integer("threads", o.threads), 0, 1024);
  return o;
}

// ---- [adaptation] ----

const std::vector<ParamSpec>& adaptation_specs() {
  static const std::vector<ParamSpec> specs = {
      S::with_default("cycles", std::int64_t{5}, "number of adaptations (cycle 0 is the initial mesh), 0..100"),
      S::with_default("estimator", std::string("hessian"), "hessian | loehner | another size-field provider"),
      S::optional_param("sensors", T::StringList, "solution variables the estimator looks at, default [\"mach\"]"),
      S::optional_param("complexity", T::DoubleList, "target vertex count per adaptation (a number or a list)"),
      S::optional_param("tolerance", T::DoubleList, "or: target L^p interpolation error per adaptation"),
      S::with_default("p", 1.0, "the L^p norm the Hessian estimator's sizes are optimal in, [1, 16]"),
      S::optional_param("hmin", T::Double, "smallest size the estimator may ask for (> 0)"),
      S::optional_param("hmax", T::Double, "largest size the estimator may ask for (> 0)"),
      S::with_default("gradation", 0.3, "g in h(x) <= h(y) + g |x - y| of the estimated field (0: off)"),
      S::with_default("coarsen_factor", 1.6, "local re-insertion: remove a vertex whose edges are shorter than h / factor"),
      S::with_default("split_factor", 1.1, "local re-insertion: split a boundary edge longer than factor h"),
      S::with_default("refine_limit", 4.0, "loehner: the size changes at most by this factor per cycle"),
      S::with_default("loehner_epsilon", 0.05, "loehner: noise filter of the indicator"),
      S::with_default("keep_initial_size", false, "the estimated size is at most the [size] field's (refine only)"),
      S::with_default("regenerate", false, "mesh every cycle from scratch instead of adapting"),
      S::with_default("transfer", std::string("interpolate"), "solution transfer: interpolate | conservative"),
      S::with_default("iterations", std::int64_t{0}, "solver iterations per restarted cycle (0: solver.iterations)"),
      S::with_default("solver_tolerance", 0.0, "orders of residual drop of every cycle but the last (0: solver.tolerance)"),
      S::with_default("interval", std::int64_t{0}, "unsteady: time steps between adaptations (0: end_time / cycles)"),
      S::with_default("max_points", 2e6, "refuse an estimate that asks for more vertices"),
      S::optional_param("estimator_params", T::Table, "the keys of an estimator that is neither hessian nor loehner")};
  return specs;
}

AdaptationOptions build_adaptation(const ParamTable& given) {
  const ParamTable a = number_as_list(number_as_list(given, "complexity"), "tolerance");
  a.validate(adaptation_specs());
  AdaptationOptions o;
  o.cycles = int_in_range(a, "cycles", a.get_integer("cycles", o.cycles), 0, 100);
  o.estimator = a.get_string("estimator", o.estimator);
  if (o.estimator.empty()) a.fail("estimator", "must name a size-field provider (hessian, loehner, ...)");
  const bool builtin = o.estimator == "hessian" || o.estimator == "loehner";
  if (a.contains("sensors")) {
    o.sensors = a.get_strings("sensors");
    if (o.sensors.empty()) a.fail("sensors", "needs at least one sensor (" + join(known_sensors()) + ")");
    for (const std::string& s : o.sensors) one_of(a, "sensors", s, known_sensors(), "sensor");
  }
  if (a.contains("complexity") && a.contains("tolerance"))
    a.fail("tolerance", "give adaptation.complexity (vertex counts) or adaptation.tolerance, not both");
  if (a.contains("complexity")) {
    o.complexity = a.get_doubles("complexity");
    if (o.complexity.empty()) a.fail("complexity", "needs at least one vertex count");
    for (double n : o.complexity) in_range(a, "complexity", n, 10.0, 1e8);
  }
  if (a.contains("tolerance")) {
    o.tolerance = a.get_doubles("tolerance");
    if (o.tolerance.empty()) a.fail("tolerance", "needs at least one value");
    for (double e : o.tolerance)
      if (!(e > 0.0 && std::isfinite(e))) a.fail("tolerance", "every value must be > 0, got " + number(e));
  }
  if (builtin && o.cycles > 0 && o.complexity.empty() && o.tolerance.empty())
    a.fail_table("the " + o.estimator + " estimator needs adaptation.complexity (target vertex count per cycle, "
                 "e.g. complexity = [4000, 8000, 16000]) or adaptation.tolerance");
  o.p = in_range(a, "p", a.get_double("p", o.p), 1.0, 16.0);
  if (a.contains("hmin")) o.hmin = a.get_positive("hmin");
  if (a.contains("hmax")) o.hmax = a.get_positive("hmax");
  if (o.hmin > 0.0 && o.hmax > 0.0 && o.hmin > o.hmax)
    a.fail("hmin", "must not exceed adaptation.hmax = " + number(o.hmax) + ", got " + number(o.hmin));
  o.gradation = in_range(a, "gradation", a.get_double("gradation", o.gradation), 0.0, 10.0);
  o.coarsen_factor = in_range(a, "coarsen_factor", a.get_double("coarsen_factor", o.coarsen_factor), 1.0, 10.0);
  // Below 2 / sqrt(3) = 1.1547: a longer boundary front edge can leave the resumed front a triangle it
  // cannot accept (framework/adapt/local_adapt.cpp, split_boundary).
  o.split_factor = in_range(a, "split_factor", a.get_double("split_factor", o.split_factor), 1.0, 1.15);
  o.refine_limit = in_range(a, "refine_limit", a.get_double("refine_limit", o.refine_limit), 1.0, 100.0);
  o.loehner_epsilon = in_range(a, "loehner_epsilon", a.get_double("loehner_epsilon", o.loehner_epsilon), 0.0, 10.0);
  o.regenerate = a.get_bool("regenerate", o.regenerate);
  o.keep_initial_size = a.get_bool("keep_initial_size", o.keep_initial_size);
  o.transfer = one_of(a, "transfer", a.get_string("transfer", o.transfer), kTransfers, "transfer");
  o.iterations = int_in_range(a, "iterations", a.get_integer("iterations", 0), 0, 10000000);
  o.solver_tolerance = in_range(a, "solver_tolerance", a.get_double("solver_tolerance", 0.0), 0.0, 16.0);
  o.interval = int_in_range(a, "interval", a.get_integer("interval", 0), 0, 100000000);
  o.max_points = in_range(a, "max_points", a.get_double("max_points", o.max_points), 10.0, 1e9);
  if (a.contains("estimator_params")) {
    if (builtin)
      a.fail("estimator_params", "is for estimators other than hessian and loehner, whose keys are adaptation's own");
    o.estimator_params = a.get_table("estimator_params");
  }
  o.present = true;
  return o;
}

}  // namespace rebay::config

namespace rebay {

std::vector<std::string> known_boundary_kinds() { return config::kBoundaryKinds; }

std::vector<std::string> known_sensors() {
  return {"mach", "density", "pressure", "entropy", "velocity", "total_enthalpy"};
}

std::vector<std::string> known_solution_fields() {
  return {"density", "velocity", "pressure", "mach", "entropy", "pressure_coefficient", "total_enthalpy"};
}

}  // namespace rebay
