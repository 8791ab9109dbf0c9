// rebay convert IN OUT [--format F]   convert a mesh between VTU, SU2 and Gmsh MSH, keeping markers
#include <cstdio>
#include <string>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/mesh_formats.hpp"

namespace rebay::app {

namespace {

struct ConvertArgs {
  std::string input;
  std::string output;
  std::string format;
};

std::string marker_list(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  return list.empty() ? "none" : list;
}

int run_convert(const ConvertArgs& args) {
  const std::filesystem::path in = args.input, out = args.output;
  // Both names are checked before anything is read or written.
  const MeshFormat target = args.format.empty() ? mesh_format_from_extension(out) : parse_mesh_format(args.format);
  mesh_format_from_extension(in);
  REBAY_CHECK(std::filesystem::exists(in), in.string() << ": no such file");
  REBAY_CHECK(std::filesystem::absolute(in).lexically_normal() != std::filesystem::absolute(out).lexically_normal(),
              out.string() << ": the output would overwrite the input; choose another name");
  const MeshData data = read_mesh(in);
  write_mesh(out, data, target);
  if (data.dim == 3)
    std::printf("%s -> %s (%s): 3D, %d points, %d tetrahedra, %d boundary faces; markers: %s\n", in.string().c_str(),
                out.string().c_str(), mesh_format_name(target).c_str(), data.mesh3.num_points(), data.mesh3.num_tets(),
                data.mesh3.num_boundary_faces(), marker_list(data.mesh3.marker_names).c_str());
  else
    std::printf("%s -> %s (%s): 2D, %d points, %d triangles, %d boundary edges; markers: %s\n", in.string().c_str(),
                out.string().c_str(), mesh_format_name(target).c_str(), data.mesh2.num_points(),
                data.mesh2.num_triangles(), data.mesh2.num_boundary_edges(),
                marker_list(data.mesh2.marker_names).c_str());
  return 0;
}

}  // namespace

void register_convert(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* sub = app.add_subcommand(
      "convert", "Convert a mesh between .vtu, .su2 and .msh (Gmsh 2.2 / 4.1), keeping boundary markers");
  sub->add_option("IN", args->input, "input mesh (.vtu, .su2, .msh)")->required();
  sub->add_option("OUT", args->output, "output mesh; the format follows the extension unless --format is given")
      ->required();
  sub->add_option("--format", args->format, "output format: vtu, su2, msh (4.1 ASCII), msh-binary, msh22");
  commands.add(sub, [args] { return run_convert(*args); });
}

}  // namespace rebay::app
