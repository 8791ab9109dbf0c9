// rebay vdb CASE_DIR -o size.vdb [--h0 H] [--growth G] [--hmax H] [--dmin D] [--boundaries M...]
//   writes an OpenVDB FloatGrid of h = min(hmax, h0 + growth * max(0, d - dmin)), d the distance to the
//   case's boundary curves (issue 4), for the `openvdb` size field or any OpenVDB tool.
// The law's defaults come from the case's [size] section when it is a `distance` field; the command
// line overrides them.
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "commands.hpp"
#include "config/case_config.hpp"
#include "core/error.hpp"
#include "openvdb/vdb_size_writer.hpp"
#include "pipeline/mesh_case.hpp"

namespace rebay::app {

namespace {

constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

struct VdbArgs {
  std::string input;
  std::string output;
  double h0 = kUnset, growth = kUnset, hmax = kUnset, dmin = kUnset, voxel = 0.0;
  std::vector<std::string> boundaries;
  std::string grid = "h";
  std::vector<std::string> overrides;
};

int run_vdb(const VdbArgs& args) {
  REBAY_CHECK(std::filesystem::path(args.output).extension() == ".vdb",
              args.output << ": the output of `rebay vdb` is an OpenVDB file; name it *.vdb");
  const CaseConfig config = load_case(args.input, args.overrides);
  REBAY_CHECK(config.dimension == 2, config.file.string() << ": `rebay vdb` writes grids for 2D cases (z = 0 plane)");
  const SizeFieldContext context = size_context(config.domain, config.directory);

  DistanceSizeLaw law;
  std::vector<std::string> markers = args.boundaries;
  const ParamTable& size = config.size;
  const bool from_case = size.contains("type") && size.get_string("type") == "distance";
  if (from_case) {
    law.h0 = size.get_double("h0");
    law.growth = size.get_double("growth", law.growth);
    law.hmax = size.get_double("hmax", law.hmax);
    law.dmin = size.get_double("dmin", law.dmin);
    if (markers.empty() && size.contains("boundaries")) markers = size.get_strings("boundaries");
  }
  if (!std::isnan(args.h0)) law.h0 = args.h0;
  if (!std::isnan(args.growth)) law.growth = args.growth;
  if (!std::isnan(args.hmax)) law.hmax = args.hmax;
  if (!std::isnan(args.dmin)) law.dmin = args.dmin;
  REBAY_CHECK(law.h0 > 0.0, "rebay vdb " << args.input << ": give the size on the curves with --h0 H (H > 0)"
                                          << (from_case ? "" : ", or use a [size] section of type \"distance\""));
  if (!std::isfinite(law.hmax)) {
    // The grid's background value is hmax: without one, cap at a tenth of the domain's diagonal.
    const Box2 box = bounding_box(context.boundaries);
    law.hmax = std::max(law.h0, 0.1 * box.size().norm());
    std::printf("hmax not given: using %.6g (a tenth of the domain's diagonal)\n", law.hmax);
  }
  law.check();

  VdbSizeGridOptions options;
  options.voxel_size = args.voxel;
  options.grid_name = args.grid;
  const VdbSizeGridStats stats = write_distance_size_vdb(args.output, context.boundaries, markers, law, options);
  std::string measured;
  for (const std::string& m : markers) measured += (measured.empty() ? "" : ", ") + m;
  std::printf("%s: grid '%s', %lld x %lld voxels of %.6g, %lld active; h = min(%.6g, %.6g + %.6g max(0, d - %.6g)), "
              "d to %s\n",
              args.output.c_str(), args.grid.c_str(), static_cast<long long>(stats.nx),
              static_cast<long long>(stats.ny), stats.voxel_size, static_cast<long long>(stats.active_voxels),
              law.hmax, law.h0, law.growth, law.dmin, measured.empty() ? "all boundaries" : measured.c_str());
  return 0;
}

}  // namespace

void register_vdb(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<VdbArgs>();
  CLI::App* sub = app.add_subcommand(
      "vdb", "Write an OpenVDB size grid h = min(hmax, h0 + growth max(0, d - dmin)) from a case's boundaries");
  sub->add_option("CASE_DIR", args->input, "case directory (with case.toml) or a .toml file")->required();
  sub->add_option("-o,--output", args->output, "the .vdb file to write")->required();
  sub->add_option("--h0", args->h0, "size on the curves (default: the case's distance field)");
  sub->add_option("--growth", args->growth, "growth of h per unit distance (default 0.3)");
  sub->add_option("--hmax", args->hmax, "largest size, the grid's background value (default: 1/10 of the domain)");
  sub->add_option("--dmin", args->dmin, "h = h0 up to this distance (default 0)");
  sub->add_option("--boundaries", args->boundaries, "markers of the curves to measure from (default: all)");
  sub->add_option("--voxel", args->voxel, "voxel size (default h0 / 2)");
  sub->add_option("--grid", args->grid, "name of the FloatGrid (default h)");
  sub->add_option("--set", args->overrides, "override a case key: SECTION.KEY=VALUE (TOML value), repeatable");
  commands.add(sub, [args] { return run_vdb(*args); });
}

}  // namespace rebay::app
