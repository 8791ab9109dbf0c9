// rebay mesh CASE_DIR [-o OUT_DIR]       mesh a case directory (case.toml)
// rebay mesh FILE.poly --size H [-o DIR] mesh a Triangle .poly file with uniform edge length H
#include <cstdio>

#include "commands.hpp"
#include "config/case_config.hpp"
#include "core/error.hpp"
#include "io/mesh_formats.hpp"
#include "io/poly_reader.hpp"
#include "mesh_case_3d.hpp"
#include "pipeline/mesh_case.hpp"
#include "terminal.hpp"
#include "size/cell_estimate.hpp"

namespace rebay::app {

namespace {

struct MeshArgs {
  std::string input;
  std::string output;
  double size = 0;
  double max_cells = kDefaultMaxCells;
  std::vector<std::string> formats;
};

int run_mesh(const MeshArgs& args) {
  const std::filesystem::path input = args.input;
  Domain domain;
  ParamTable size_table("size");
  std::filesystem::path base_dir, out_dir, source = input;
  MesherOptions options;
  std::vector<std::string> formats{"vtu"};
  bool previews = true;
  if (input.extension() == ".poly") {
    REBAY_CHECK(args.size > 0, "rebay mesh " << args.input << ": give the edge length with --size H (H > 0)");
    domain = poly_to_domain(read_poly_file(input), input.string());
    size_table.set("type", "uniform").set("h", args.size);
    base_dir = input.parent_path();
    out_dir = args.output.empty() ? base_dir / "output" : std::filesystem::path(args.output);
  } else {
    CaseConfig config = load_case(input);
    if (config.dimension == 3) return mesh_case_3d(config, {args.output, args.size, args.max_cells, args.formats});
    domain = std::move(config.domain);
    size_table = config.size;
    if (args.size > 0) size_table = ParamTable("size").set("type", "uniform").set("h", args.size);
    base_dir = config.directory;
    source = config.file;
    options = config.mesher;
    formats = config.output.formats;
    previews = config.output.previews;
    out_dir = args.output.empty() ? config.output.directory : std::filesystem::path(args.output);
  }
  if (!args.formats.empty()) formats = args.formats;
  parse_mesh_formats(formats);  // refuse unknown or clashing formats before meshing
  Progress progress("meshing");
  options.progress = [&progress](std::int64_t points) { progress.update(std::to_string(points) + " points"); };
  const MeshedDomain meshed = [&] {
    try {
      return mesh_domain(domain, size_table, base_dir, options, args.max_cells);
    } catch (const Error& e) {  // geometry, size field and --max-cells errors name the input file
      const std::string what = e.what();
      if (what.find(source.string()) != std::string::npos) throw;
      throw Error(source.string() + ": " + what);
    }
  }();
  progress.finish();
  std::string err = validate(meshed.mesh.tri);
  REBAY_CHECK(err.empty(), "internal: the mesh failed validation: " << err);
  const auto written = write_mesh_outputs(out_dir, meshed, formats, previews);
  std::printf("%s\n", mesh_summary(meshed).c_str());
  for (const auto& path : written) std::printf("  -> %s\n", path.string().c_str());
  return 0;
}

}  // namespace

void register_mesh(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<MeshArgs>();
  CLI::App* sub = app.add_subcommand("mesh", "Mesh a case directory, or a Triangle .poly file with --size");
  sub->add_option("INPUT", args->input, "case directory (with case.toml), or a .poly file")->required();
  sub->add_option("-o,--output", args->output, "output directory (default: CASE_DIR/output)");
  sub->add_option("--size", args->size, "uniform target edge length h (required for .poly input)");
  sub->add_option("--max-cells", args->max_cells, "refuse size fields that predict more cells (default 5e7)");
  sub->add_option("--format", args->formats, "output formats: vtu, su2, msh, msh-binary, msh22 (default: the case's output.formats)");
  commands.add(sub, [args] { return run_mesh(*args); });
}

}  // namespace rebay::app
