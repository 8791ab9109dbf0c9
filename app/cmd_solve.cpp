// rebay solve CASE_DIR [-o OUT_DIR] [--set SECTION.KEY=VALUE]   mesh a case and solve it, no adaptation
#include <cstdio>

#include <fmt/format.h>

#include "commands.hpp"
#include "config/case_config.hpp"
#include "core/error.hpp"
#include "flow_case.hpp"
#include "pipeline/mesh_case.hpp"
#include "quality/quality.hpp"
#include "size/cell_estimate.hpp"
#include "terminal.hpp"
#include "vtk/vtu_writer.hpp"

namespace rebay::app {

namespace {

struct SolveArgs {
  std::string input;
  std::string output;
  std::vector<std::string> overrides;
  double max_cells = kDefaultMaxCells;
};

int run_solve(const SolveArgs& args) {
  const CaseConfig config = load_case(args.input, args.overrides);
  REBAY_CHECK(config.dimension == 2, config.file.string() << ": dimension 3 cases are not solved yet");
  require_flow_case(config);
  const euler2d::EulerOptions options = euler_options(config);
  const euler2d::BoundaryConditions bcs = boundary_conditions(config);
  const std::filesystem::path out_dir = args.output.empty() ? config.output.directory : std::filesystem::path(args.output);
  install_interrupt_handler();

  Progress progress("meshing");
  MesherOptions mesher = config.mesher;
  mesher.progress = [&progress](std::int64_t points) { progress.update(std::to_string(points) + " points"); };
  // Errors of the meshing and the solve (geometry, size field, --max-cells, divergence) name the case file.
  const auto naming_the_case = [&config](const Error& e) {
    const std::string what = e.what();
    return what.find(config.file.string()) != std::string::npos ? Error(what) : Error(config.file.string() + ": " + what);
  };
  const MeshedDomain meshed = [&] {
    try {
      return mesh_domain(config.domain, config.size, config.directory, mesher, args.max_cells);
    } catch (const Error& e) {
      throw naming_the_case(e);
    }
  }();
  progress.finish();
  std::printf("mesh: %d points, %d triangles (%.2f s)\n", meshed.mesh2.num_points(), meshed.mesh2.num_triangles(),
              meshed.seconds);
  std::fflush(stdout);

  euler2d::EulerSolver solver(options, bcs);
  solver.setup(meshed.mesh2);
  solver.initialise_free_stream();
  const euler2d::SolveReport report = [&] {
    try {
      return run_solver(solver, "solve");
    } catch (const Error& e) {
      throw naming_the_case(e);
    }
  }();
  const euler2d::AeroCoefficients c = solver.coefficients();
  const double residual = solver.history().empty() ? 0.0 : solver.history().back().residual[0];
  std::printf("solve: %d iterations (%s), density residual %.3e (%.2f orders), CL %.5f, CD %.5f, CM %.5f (%.2f s)\n",
              report.iterations, report.stop_reason.c_str(), residual, report.orders, c.cl, c.cd, c.cm,
              report.seconds);

  std::filesystem::create_directories(out_dir);
  MeshFields fields;
  add_solution_fields(fields, solver.primitive(), config);
  std::vector<double> h(meshed.mesh2.points.size());
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = meshed.size->size(meshed.mesh2.points[i]);
  fields.point_fields.push_back(Field::scalar("h", std::move(h)));
  fields.cell_fields.push_back(Field::scalar("sigma", triangle_sigma(meshed.mesh2)));
  write_vtu(out_dir / "solution.vtu", meshed.mesh2, fields);
  write_solver_history(out_dir / "history.csv", solver.history());
  if (config.output.previews)
    write_solution_preview(out_dir / "solution.png", meshed.mesh2, solver.primitive(), config,
                           fmt::format("{}: {} points, {} = colour, CL {:.4f}, CD {:.4f}", config.name,
                                       meshed.mesh2.num_points(), config.output.preview_field, c.cl, c.cd));
  std::printf("  -> %s, %s\n", (out_dir / "solution.vtu").string().c_str(), (out_dir / "history.csv").string().c_str());
  if (interrupted()) {
    std::fprintf(stderr, "rebay: interrupted; the outputs hold the state reached\n");
    return 130;
  }
  return 0;
}

}  // namespace

void register_solve(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<SolveArgs>();
  CLI::App* sub = app.add_subcommand("solve", "Mesh a case and solve the Euler equations on it, without adapting");
  sub->add_option("CASE_DIR", args->input, "case directory (with case.toml)")->required();
  sub->add_option("-o,--output", args->output, "output directory (default: the case's output.directory)");
  sub->add_option("--set", args->overrides, "override a key: SECTION.KEY=VALUE (TOML value), repeatable");
  sub->add_option("--max-cells", args->max_cells, "refuse size fields that predict more cells (default 5e7)");
  commands.add(sub, [args] { return run_solve(*args); });
}

}  // namespace rebay::app
