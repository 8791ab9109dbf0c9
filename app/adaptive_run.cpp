#include "adaptive_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "adapt/local_adapt.hpp"
#include "adapt/mesh_topology.hpp"
#include "adapt/solution_transfer.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "flow_case.hpp"
#include "io/mesh_formats.hpp"
#include "pipeline/convergence_plot.hpp"
#include "pipeline/mesh_case.hpp"
#include "quality/quality.hpp"
#include "size/cell_estimate.hpp"
#include "vtk/vtu_reader.hpp"
#include "vtk/vtu_writer.hpp"

namespace rebay::app {

namespace e2 = euler2d;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU seconds of the calling thread (the mesher is serial): less sensitive to a loaded machine than
// wall-clock time, for the locality ratio adapt / regenerate.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// What a plug-in estimator reads: the current mesh with every sensor as a point array.
constexpr const char* kEstimatorInput = "estimator_input.vtu";

std::string cycle_file(int cycle, const char* extension) { return fmt::format("cycle_{:03d}.{}", cycle, extension); }

double entropy_l2(const Mesh2& mesh, const std::vector<e2::State>& w, const e2::EulerOptions& o) {
  const std::vector<double> area = lumped_areas(mesh);
  const std::vector<double> s = solution_field(w, "entropy", o);
  double sum = 0.0, total = 0.0;
  for (std::size_t i = 0; i < area.size(); ++i) sum += area[i] * s[i] * s[i], total += area[i];
  return total > 0.0 ? std::sqrt(sum / total) : 0.0;
}

const char* kHistoryHeader =
    "cycle,points,triangles,kept_fraction,added,removed,mesh_seconds,solve_seconds,iterations,final_residual,"
    "orders,CL,CD,CM,entropy_l2,target_points,estimate_seconds,transfer_seconds,time,min_sigma,adapted,"
    "mesh_cpu_seconds,regenerate_seconds,regenerate_cpu_seconds,target_within_10pct";

std::string history_row(const CycleRecord& r) {
  return fmt::format("{},{},{},{:.4f},{},{},{:.4f},{:.4f},{},{:.6e},{:.3f},{:.8f},{:.8f},{:.8f},{:.6e},{:.0f},{:.4f},{:.4f},{:.6g},{:.4f},"
                     "{},{:.4f},{:.4f},{:.4f},{:.4f}",
                     r.cycle, r.points, r.triangles, r.kept_fraction, r.added, r.removed, r.mesh_seconds,
                     r.solve_seconds, r.iterations, r.residual, r.orders, r.cl, r.cd, r.cm, r.entropy_l2,
                     r.target_points, r.estimate_seconds, r.transfer_seconds, r.time, r.min_sigma, r.adapted ? 1 : 0,
                     r.mesh_cpu_seconds, r.regenerate_seconds, r.regenerate_cpu_seconds, r.target_within_10pct);
}

CycleRecord parse_history_row(const std::string& line, const std::filesystem::path& file, int line_number) {
  std::vector<double> v;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) {
    try {
      v.push_back(std::stod(cell));
    } catch (...) {
      REBAY_FAIL(file.string() << ":" << line_number << ": not a number: '" << cell << "'");
    }
  }
  REBAY_CHECK(v.size() == 25, file.string() << ":" << line_number << ": expected 25 columns, got " << v.size());
  CycleRecord r;
  r.cycle = static_cast<int>(v[0]);
  r.points = static_cast<Index>(v[1]);
  r.triangles = static_cast<Index>(v[2]);
  r.kept_fraction = v[3];
  r.added = static_cast<std::int64_t>(v[4]);
  r.removed = static_cast<std::int64_t>(v[5]);
  r.mesh_seconds = v[6];
  r.solve_seconds = v[7];
  r.iterations = static_cast<int>(v[8]);
  r.residual = v[9];
  r.orders = v[10];
  r.cl = v[11];
  r.cd = v[12];
  r.cm = v[13];
  r.entropy_l2 = v[14];
  r.target_points = v[15];
  r.estimate_seconds = v[16];
  r.transfer_seconds = v[17];
  r.time = v[18];
  r.min_sigma = v[19];
  r.adapted = v[20] != 0.0;
  r.mesh_cpu_seconds = v[21];
  r.regenerate_seconds = v[22];
  r.regenerate_cpu_seconds = v[23];
  r.target_within_10pct = v[24];
  return r;
}

}  // namespace

AdaptiveRun::AdaptiveRun(CaseConfig config, const RunArgs& args)
    : config_(std::move(config)), args_(args),
      out_dir_(args.output.empty() ? config_.output.directory : std::filesystem::path(args.output)),
      pvd_(out_dir_ / (config_.name + ".pvd")) {
  REBAY_CHECK(config_.dimension == 2, config_.file.string() << ": dimension 3 cases are not run yet");
  require_flow_case(config_);
  REBAY_CHECK(config_.adaptation.present || args.cycles == 0,
              config_.file.string() << ": `rebay run` needs an [adaptation] section (or use `rebay solve`)");
  cycles_ = args.cycles >= 0 ? args.cycles : config_.adaptation.cycles;
  regenerate_ = args.regenerate || config_.adaptation.regenerate;
  options_ = euler_options(config_);
  bcs_ = boundary_conditions(config_);
  registry_ = make_registry();
  context_ = size_context(config_.domain, config_.directory);
  estimate_ = std::make_shared<EstimateRecord>();
}

bool AdaptiveRun::unsteady() const { return options_.time == e2::TimeScheme::ssp_rk3; }

void AdaptiveRun::log(const std::string& line) const {
  std::printf("cycle %d/%d: %s\n", cycle_, cycles_, line.c_str());
  std::fflush(stdout);
}

int AdaptiveRun::run() {
  const auto t0 = Clock::now();
  std::filesystem::create_directories(out_dir_);
  if (args_.resume) {
    resume_from_outputs();
    if (cycle_ >= cycles_ || (unsteady() && time_ >= options_.end_time)) {
      std::printf("%s: the run in %s is complete (%d cycles); nothing to resume\n", config_.name.c_str(),
                  out_dir_.string().c_str(), cycle_);
      return 0;
    }
    estimate();
    adapt();
    transfer();
  } else {
    make_initial_mesh();
  }
  for (;;) {
    solve();
    if (solve_stopped_) break;
    const bool last = cycle_ >= cycles_ || (unsteady() && time_ >= options_.end_time * (1.0 - 1e-12));
    estimate();
    if (!last) adapt();
    write_outputs();
    if (last || interrupted()) break;
    transfer();
  }
  run_seconds_ = seconds_since(t0);
  finish();
  if (interrupted()) {
    std::fprintf(stderr, "rebay: interrupted after %zu complete cycles; their outputs are in %s\n", history_.size(),
                 out_dir_.string().c_str());
    return 130;
  }
  return 0;
}

// ---- the steps ----

void AdaptiveRun::make_initial_mesh() {
  const auto t0 = Clock::now();
  const double cpu0 = thread_cpu_seconds();
  SizeFieldPtr size = create_size_field(config_.size, context_, registry_);
  initial_size_ = size;
  try {
    check_predicted_cell_count(*size, *context_.domain_box, domain_polygons(config_.domain),
                               2.0 * config_.adaptation.max_points);
  } catch (const Error& e) {
    REBAY_FAIL(config_.file.string() << ": [size], the first mesh: " << e.what()
                                     << " (`rebay run` allows 2 x adaptation.max_points triangles: raise "
                                        "adaptation.max_points)");
  }
  PlanarMesh planar = generate_mesh(config_.domain, *size, config_.mesher);
  set_mesh(std::move(planar), std::move(size), seconds_since(t0));
  record_.mesh_cpu_seconds = record_.regenerate_cpu_seconds = thread_cpu_seconds() - cpu0;
  record_.regenerate_seconds = record_.mesh_seconds;
  status_.assign(mesh_.points.size(), 1);
  log(fmt::format("initial mesh {} points, {} triangles ({:.2f} s)", mesh_.num_points(), mesh_.num_triangles(),
                  record_.mesh_seconds));
}

void AdaptiveRun::set_mesh(PlanarMesh planar, SizeFieldPtr size, double mesh_seconds) {
  planar_ = std::move(planar);
  mesh_ = to_mesh2(planar_);
  size_ = std::move(size);
  record_ = CycleRecord{};
  record_.cycle = cycle_;
  record_.points = mesh_.num_points();
  record_.triangles = mesh_.num_triangles();
  record_.mesh_seconds = mesh_seconds;
}

void AdaptiveRun::solve() {
  e2::EulerOptions o = options_;
  if (cycle_ > 0 && config_.adaptation.iterations > 0) o.max_iterations = config_.adaptation.iterations;
  // Intermediate cycles need a solution only good enough for the estimate; the last one gets the full tolerance.
  const bool last = cycle_ >= cycles_;
  if (!last && config_.adaptation.solver_tolerance > 0.0) o.tolerance_orders = config_.adaptation.solver_tolerance;
  if (unsteady()) {
    const double remaining = options_.end_time - time_;
    o.end_time = config_.adaptation.interval > 0 ? remaining
                                                 : std::min(remaining, options_.end_time / (cycles_ + 1));
    if (config_.adaptation.interval > 0) o.max_iterations = config_.adaptation.interval;
  }
  if (!initial_.empty() && !unsteady()) {
    // A restarted solve stops where a solve from the free stream on this mesh would: at its first
    // residual times 10^-tolerance (a relative drop from the restart's own first residual would ask
    // for more the closer the restart is to convergence).
    e2::EulerSolver probe(o, bcs_);
    probe.setup(mesh_);
    probe.initialise_free_stream();
    double sum = 0.0;
    for (const e2::State& r : probe.residual()) sum += r[0] * r[0];
    const double free_stream = std::sqrt(sum / mesh_.num_points());
    o.absolute_tolerance = std::max(o.absolute_tolerance, free_stream * std::pow(10.0, -o.tolerance_orders));
    o.tolerance_orders = 16.0;
  }
  solver_ = std::make_unique<e2::EulerSolver>(o, bcs_);
  solver_->setup(mesh_);
  if (initial_.empty()) solver_->initialise_free_stream();
  else solver_->initialise(initial_);
  const e2::SolveReport report = run_solver(*solver_, fmt::format("cycle {}/{} solve", cycle_, cycles_));
  if (report.stop_reason == "stopped by callback" && interrupted()) {
    solve_stopped_ = true;
    log("interrupted during the solve; this cycle is not written");
    return;
  }
  const e2::AeroCoefficients c = solver_->coefficients();
  if (unsteady()) time_ += solver_->time();
  record_.solve_seconds = report.seconds;
  record_.iterations = report.iterations;
  record_.orders = report.orders;
  record_.residual = solver_->history().empty() ? 0.0 : solver_->history().back().residual[0];
  record_.cl = c.cl, record_.cd = c.cd, record_.cm = c.cm;
  record_.entropy_l2 = entropy_l2(mesh_, solver_->primitive(), options_);
  record_.time = time_;
  record_.min_sigma = measure_quality(mesh_, size_.get()).min_sigma;
  log(unsteady() ? fmt::format("solve {} time steps to t = {:.4g} ({:.2f} s)", report.iterations, time_, report.seconds)
                 : fmt::format("solve {} iterations ({}), residual {:.3e} ({:.2f} orders), CL {:.5f}, CD {:.5f} "
                               "({:.2f} s)",
                               report.iterations, report.stop_reason, record_.residual, report.orders, c.cl, c.cd,
                               report.seconds));
}

ParamTable AdaptiveRun::estimator_table() const {
  const AdaptationOptions& a = config_.adaptation;
  const ParamTable& section = config_.section("adaptation");
  ParamTable t = a.estimator_params;
  t.set_path("adaptation");
  auto set_from = [&](const std::string& key, ParamValue value) { t.set(key, std::move(value), section.location_of(key)); };
  t.set("type", ParamValue(a.estimator), section.location_of("estimator"));
  const bool builtin = a.estimator == "hessian" || a.estimator == "loehner";
  const std::size_t k = static_cast<std::size_t>(cycle_);
  if (builtin) {
    set_from("sensors", ParamValue(a.sensors));
    if (!a.complexity.empty()) set_from("complexity", ParamValue(a.complexity[std::min(k, a.complexity.size() - 1)]));
    if (a.estimator == "hessian") {
      set_from("p", ParamValue(a.p));
      set_from("max_points", ParamValue(a.max_points));
      if (!a.tolerance.empty()) set_from("tolerance", ParamValue(a.tolerance[std::min(k, a.tolerance.size() - 1)]));
    } else {
      t.set("epsilon", ParamValue(a.loehner_epsilon), section.location_of("loehner_epsilon"));
      set_from("refine_limit", ParamValue(a.refine_limit));
    }
  }
  if (a.estimator == "plugin") {
    // A plug-in estimator reads the solution from estimator_input.vtu; its provider declares `solution`.
    ParamTable params = t.contains("params") ? t.get_table("params") : ParamTable("adaptation.estimator_params.params");
    params.set("solution", ParamValue((out_dir_ / kEstimatorInput).string()));
    t.set("params", std::move(params), t.location_of("params"));
  }
  if (a.hmin > 0.0) set_from("hmin", ParamValue(a.hmin));
  if (a.hmax > 0.0) set_from("hmax", ParamValue(a.hmax));
  if (a.gradation > 0.0) set_from("gradation", ParamValue(a.gradation));
  return t;
}

void AdaptiveRun::estimate() {
  const auto t0 = Clock::now();
  const std::vector<e2::State>& w = solver_ ? solver_->primitive() : initial_;
  auto snapshot = solution_snapshot(mesh_, w, options_);
  if (config_.adaptation.keep_initial_size) {
    if (!initial_size_) initial_size_ = create_size_field(config_.size, context_, registry_);  // after --resume
    snapshot->upper_bound.resize(mesh_.points.size());
    for (std::size_t i = 0; i < mesh_.points.size(); ++i) snapshot->upper_bound[i] = initial_size_->size(mesh_.points[i]);
  }
  register_estimators(registry_, snapshot, estimate_);
  if (config_.adaptation.estimator != "hessian" && config_.adaptation.estimator != "loehner") {
    // Another provider (a plug-in) sees the solution through a file: the mesh with every sensor.
    MeshFields sensors;
    for (const auto& [name, values] : snapshot->sensors) sensors.point_fields.push_back(Field::scalar(name, values));
    write_vtu(out_dir_ / kEstimatorInput, mesh_, sensors);
  }
  *estimate_ = EstimateRecord{};
  next_size_ = registry_.create(estimator_table(), context_);
  record_.estimate_seconds = seconds_since(t0);
  const SizeEstimate& e = estimate_->estimate;
  if (!e.h.empty())
    log(fmt::format("estimate {}: {:.0f} vertices asked, {:.0f} predicted after hmin/hmax ({:.2f} s)",
                    config_.adaptation.estimator, e.target_vertices, e.predicted_vertices, record_.estimate_seconds));
}

void AdaptiveRun::adapt() {
  const double predicted = predicted_cell_count(*next_size_, *context_.domain_box, domain_polygons(config_.domain)) / 2.0;
  REBAY_CHECK(predicted <= config_.adaptation.max_points,
              config_.file.string() << ": adaptation: the estimated size field asks for about " << predicted
                                    << " points, more than adaptation.max_points = "
                                    << config_.adaptation.max_points);
  // Local re-insertion adapts the triangulation of this cycle (framework/adapt/local_adapt.hpp); after
  // --resume it is not stored, so the first next mesh is regenerated once.
  next_adapted_ = !regenerate_ && !planar_.tri.points.empty();
  const auto t0 = Clock::now();
  const double cpu0 = thread_cpu_seconds();
  if (next_adapted_) {
    next_planar_ = std::move(planar_);
    planar_ = PlanarMesh{};
    AdaptOptions options;
    options.mesher = config_.mesher;
    options.coarsen_factor = config_.adaptation.coarsen_factor;
    options.split_factor = config_.adaptation.split_factor;
    options.count_kept = false;  // compare_meshes below counts by positions, outside the timing
    adapt_stats_ = adapt_mesh(next_planar_, *next_size_, options);
  } else {
    next_planar_ = generate_mesh(config_.domain, *next_size_, config_.mesher);
  }
  next_mesh_seconds_ = seconds_since(t0);
  next_mesh_cpu_seconds_ = thread_cpu_seconds() - cpu0;
  next_mesh_ = to_mesh2(next_planar_);
  // The locality figure of issue 6: a regeneration to the same size field, only timed (the adapted
  // mesh is the one used); with --regenerate the mesh itself is that regeneration.
  if (next_adapted_) {
    const auto t1 = Clock::now();
    const double cpu1 = thread_cpu_seconds();
    const PlanarMesh scratch = generate_mesh(config_.domain, *next_size_, config_.mesher);
    next_regenerate_cpu_seconds_ = thread_cpu_seconds() - cpu1;
    next_regenerate_seconds_ = seconds_since(t1);
  } else {
    next_regenerate_seconds_ = next_mesh_seconds_;
    next_regenerate_cpu_seconds_ = next_mesh_cpu_seconds_;
  }
  change_ = compare_meshes(mesh_, next_mesh_);
  // Where the target changed little: the fraction of the old mesh's points with h_next within 10% of h.
  std::size_t within = 0;
  for (const Vec2& x : mesh_.points) within += std::fabs(next_size_->size(x) / size_->size(x) - 1.0) < 0.1 ? 1u : 0u;
  next_target_within_ = mesh_.points.empty() ? 0.0 : static_cast<double>(within) / static_cast<double>(mesh_.points.size());
  if (next_adapted_)
    log(fmt::format("local re-insertion: {} interior and {} boundary vertices removed, {} boundary splits, {} "
                    "points inserted by the front (s: coarsen {:.3f}, boundary {:.3f}, front {:.3f}, smooth {:.3f})",
                    adapt_stats_.removed, adapt_stats_.boundary_removed, adapt_stats_.boundary_splits,
                    adapt_stats_.inserted, adapt_stats_.seconds_coarsen, adapt_stats_.seconds_boundary,
                    adapt_stats_.seconds_front, adapt_stats_.seconds_smooth));
  log(fmt::format("{} {} points, {} triangles ({:.2f} s, {:.2f} s CPU; regenerating: {:.2f} s CPU; {:.1f}% of the "
                  "triangles kept, {} points added, {} removed)",
                  next_adapted_ ? "adapted" : "regenerated", next_mesh_.num_points(), next_mesh_.num_triangles(),
                  next_mesh_seconds_, next_mesh_cpu_seconds_, next_regenerate_cpu_seconds_,
                  100.0 * change_.kept_triangle_fraction, change_.added, change_.removed));
}

void AdaptiveRun::write_outputs() {
  const std::vector<e2::State>& w = solver_->primitive();
  MeshFields fields;
  add_solution_fields(fields, w, config_);
  std::vector<double> h(mesh_.points.size());
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = size_->size(mesh_.points[i]);
  fields.point_fields.push_back(Field::scalar("h", std::move(h)));
  if (next_size_) {
    std::vector<double> h_next(mesh_.points.size());
    for (std::size_t i = 0; i < h_next.size(); ++i) h_next[i] = next_size_->size(mesh_.points[i]);
    fields.point_fields.push_back(Field::scalar("h_next", std::move(h_next)));
  }
  if (estimate_->estimate.indicator.size() == mesh_.points.size())
    fields.point_fields.push_back(Field::scalar("indicator", estimate_->estimate.indicator));
  std::vector<std::int32_t> status(mesh_.points.size(), 0), removed(mesh_.points.size(), 0);
  for (std::size_t i = 0; i < status.size() && i < status_.size(); ++i) status[i] = status_[i];
  if (change_.old_removed.size() == mesh_.points.size())
    for (std::size_t i = 0; i < removed.size(); ++i) removed[i] = change_.old_removed[i];
  fields.point_fields.push_back(Field::integers("status", std::move(status)));
  fields.point_fields.push_back(Field::integers("removed_next", std::move(removed)));
  fields.cell_fields.push_back(Field::scalar("sigma", triangle_sigma(mesh_)));
  const std::filesystem::path vtu = out_dir_ / cycle_file(cycle_, "vtu");
  write_vtu(vtu, mesh_, fields);
  // The solver formats the case asks for (output.formats: su2, msh, ...), beside the VTU.
  std::vector<MeshFormat> formats;
  for (MeshFormat f : parse_mesh_formats(config_.output.formats))
    if (f != MeshFormat::Vtu) formats.push_back(f);
  write_mesh_files(out_dir_, fmt::format("cycle_{:03d}", cycle_), mesh_, fields, formats);
  pvd_.add(unsteady() ? time_ : static_cast<double>(cycle_), vtu);
  if (config_.output.previews)
    write_solution_preview(
        out_dir_ / cycle_file(cycle_, "png"), mesh_, w, config_,
        unsteady() ? fmt::format("{} cycle {}: t = {:.4g}, {} points, {} = colour", config_.name, cycle_, time_,
                                 mesh_.num_points(), config_.output.preview_field)
                   : fmt::format("{} cycle {}: {} points, {} = colour, CL {:.4f}, CD {:.4f}", config_.name, cycle_,
                                 mesh_.num_points(), config_.output.preview_field, record_.cl, record_.cd));
  history_.push_back(record_);
  atomic_write_stream(out_dir_ / "history.csv", [&](std::ostream& out) {
    out << kHistoryHeader << "\n";
    for (const CycleRecord& r : history_) out << history_row(r) << "\n";
  });
}

void AdaptiveRun::transfer() {
  const auto t0 = Clock::now();
  const std::vector<e2::State>& w = solver_ ? solver_->primitive() : initial_;
  TransferOptions options;
  options.method = config_.adaptation.transfer == "conservative" ? TransferMethod::conservative : TransferMethod::interpolate;
  std::vector<double> from(4 * w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    const e2::State s = options.method == TransferMethod::conservative ? e2::conservative_from_primitive(w[i], options_.gamma) : w[i];
    for (int c = 0; c < 4; ++c) from[4 * i + static_cast<std::size_t>(c)] = s[c];
  }
  // The interpolant at each new point, for the fallback where a conservative state is unphysical.
  const std::vector<double> to = transfer_nodal(mesh_, from, 4, next_mesh_, options);
  std::vector<double> fallback;
  std::vector<e2::State> next(next_mesh_.points.size());
  for (std::size_t i = 0; i < next.size(); ++i) {
    e2::State s(to[4 * i], to[4 * i + 1], to[4 * i + 2], to[4 * i + 3]);
    if (options.method == TransferMethod::conservative) s = e2::primitive_from_conservative(s, options_.gamma);
    if (!e2::is_physical(s)) {
      if (fallback.empty()) {
        std::vector<double> prim(4 * w.size());
        for (std::size_t j = 0; j < w.size(); ++j)
          for (int c = 0; c < 4; ++c) prim[4 * j + static_cast<std::size_t>(c)] = w[j][c];
        fallback = transfer_nodal(mesh_, prim, 4, next_mesh_, {});
      }
      s = e2::State(fallback[4 * i], fallback[4 * i + 1], fallback[4 * i + 2], fallback[4 * i + 3]);
    }
    next[i] = s;
  }
  initial_ = std::move(next);
  const double seconds = seconds_since(t0);
  // The next cycle starts on the new mesh.
  const MeshChange change = change_;
  ++cycle_;
  set_mesh(std::move(next_planar_), next_size_, next_mesh_seconds_);
  record_.kept_fraction = change.kept_triangle_fraction;
  record_.added = change.added;
  record_.removed = change.removed;
  record_.transfer_seconds = seconds;
  record_.adapted = next_adapted_;
  record_.mesh_cpu_seconds = next_mesh_cpu_seconds_;
  record_.regenerate_seconds = next_regenerate_seconds_;
  record_.regenerate_cpu_seconds = next_regenerate_cpu_seconds_;
  record_.target_within_10pct = next_target_within_;
  record_.target_points = estimate_->estimate.target_vertices;
  status_ = change.new_status;
  next_planar_ = PlanarMesh{};
  next_mesh_ = Mesh2{};
  next_size_ = nullptr;
  change_ = MeshChange{};
  solver_.reset();
}

void AdaptiveRun::finish() {
  if (history_.empty()) return;
  if (config_.output.previews) {
    PlotPanel cl{"CL", {}, {}, std::nullopt}, cd{"CD", {}, {}, std::nullopt}, points{"points", {}, {}, std::nullopt};
    for (const CycleRecord& r : history_) {
      const double x = unsteady() ? r.time : r.cycle;
      cl.x.push_back(x), cl.y.push_back(r.cl);
      cd.x.push_back(x), cd.y.push_back(r.cd);
      points.x.push_back(x), points.y.push_back(r.points);
    }
    std::vector<PlotPanel> panels;
    if (unsteady()) {
      PlotPanel entropy{"entropy L2", points.x, {}, std::nullopt};
      for (const CycleRecord& r : history_) entropy.y.push_back(r.entropy_l2);
      panels = {entropy, points};
    } else {
      panels = {cl, cd, points};
    }
    write_convergence_png(out_dir_ / "convergence.png", config_.name + ": figures per cycle",
                          unsteady() ? "time" : "cycle", panels);
  }
  const CycleRecord& f = history_.back();
  double mesh_s = 0, solve_s = 0;
  for (const CycleRecord& r : history_) mesh_s += r.mesh_seconds, solve_s += r.solve_seconds;
  atomic_write_stream(out_dir_ / "summary.json", [&](std::ostream& out) {
    out << "{\n";
    out << fmt::format("  \"case\": \"{}\",\n  \"cycles_completed\": {},\n  \"cycles_requested\": {},\n", config_.name,
                       history_.size(), cycles_ + 1);
    out << fmt::format("  \"interrupted\": {},\n  \"regenerate\": {},\n", interrupted() ? "true" : "false",
                       regenerate_ ? "true" : "false");
    out << fmt::format("  \"total_seconds\": {:.3f},\n  \"mesh_seconds\": {:.3f},\n  \"solve_seconds\": {:.3f},\n",
                       run_seconds_, mesh_s, solve_s);
    out << fmt::format("  \"final\": {{\"cycle\": {}, \"points\": {}, \"triangles\": {}, \"CL\": {:.6f}, \"CD\": "
                       "{:.6f}, \"CM\": {:.6f}, \"iterations\": {}, \"final_residual\": {:.6e}, \"orders\": {:.3f}, "
                       "\"entropy_l2\": {:.6e}, \"time\": {:.6g}}},\n",
                       f.cycle, f.points, f.triangles, f.cl, f.cd, f.cm, f.iterations, f.residual, f.orders,
                       f.entropy_l2, f.time);
    out << fmt::format("  \"pvd\": \"{}\",\n  \"history\": \"history.csv\"\n}}\n", pvd_.path().filename().string());
  });
  std::printf("%s: %zu cycles in %.1f s (mesh %.1f s, solve %.1f s); final %d points, CL %.5f, CD %.5f\n  -> %s\n",
              config_.name.c_str(), history_.size(), run_seconds_, mesh_s, solve_s, f.points, f.cl, f.cd,
              pvd_.path().string().c_str());
}

// ---- --resume ----

void AdaptiveRun::resume_from_outputs() {
  const std::filesystem::path history_file = out_dir_ / "history.csv";
  std::ifstream in(history_file);
  REBAY_CHECK(in, "--resume: " << history_file.string() << " does not exist; nothing to resume (run without --resume)");
  std::string line;
  std::getline(in, line);
  REBAY_CHECK(line == kHistoryHeader, history_file.string() << ":1: not a history of `rebay run` (header differs)");
  for (int n = 2; std::getline(in, line); ++n)
    if (!line.empty()) history_.push_back(parse_history_row(line, history_file, n));
  REBAY_CHECK(!history_.empty(), "--resume: " << history_file.string() << " lists no cycle");
  const CycleRecord& last = history_.back();
  cycle_ = last.cycle;
  time_ = last.time;
  record_ = last;
  for (const CycleRecord& r : history_) pvd_.add(unsteady() ? r.time : r.cycle, out_dir_ / cycle_file(r.cycle, "vtu"));
  const std::filesystem::path vtu = out_dir_ / cycle_file(cycle_, "vtu");
  VtuMesh data = read_vtu(vtu);
  REBAY_CHECK(data.dim == 2, vtu.string() << ": not a 2D mesh");
  mesh_ = std::move(data.mesh2);
  const Field* rho = data.fields.find_point_field("density");
  const Field* vel = data.fields.find_point_field("velocity");
  const Field* p = data.fields.find_point_field("pressure");
  REBAY_CHECK(rho && vel && p, "--resume: " << vtu.string() << " lacks the point arrays density, velocity and pressure "
                                            << "(output.fields must include them)");
  const bool dimensional = config_.flow.density > 0.0;
  const double rho_ref = dimensional ? config_.flow.density : 1.0;
  const double p_ref = dimensional ? config_.flow.pressure * options_.gamma : 1.0;
  const double c_ref = dimensional ? std::sqrt(options_.gamma * config_.flow.pressure / config_.flow.density) : 1.0;
  initial_.resize(mesh_.points.size());
  for (std::size_t i = 0; i < initial_.size(); ++i)
    initial_[i] = e2::State(rho->as_double(i) / rho_ref, vel->as_double(i, 0) / c_ref, vel->as_double(i, 1) / c_ref,
                            p->as_double(i) / p_ref);
  const Field* h = data.fields.find_point_field("h");
  REBAY_CHECK(h, "--resume: " << vtu.string() << " lacks the point array h");
  size_ = std::make_shared<NodalSizeField>(mesh_, std::vector<double>(h->real()), "resumed");
  status_.assign(mesh_.points.size(), 0);
  planar_ = PlanarMesh{};  // not stored: the next mesh is regenerated once
  log(fmt::format("resuming from {} ({} points)", vtu.filename().string(), mesh_.num_points()));
}

int run_adaptive(const RunArgs& args) {
  install_interrupt_handler();
  CaseConfig config = load_case(args.input, args.overrides);
  // Errors of the run (geometry, size fields, max_points, a diverging solve) name the case file.
  const std::string file = config.file.string();
  try {
    AdaptiveRun run(std::move(config), args);
    return run.run();
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.find(file) != std::string::npos) throw;
    throw Error(file + ": " + what);
  }
}

}  // namespace rebay::app
