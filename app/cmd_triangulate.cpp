// rebay triangulate POINTS -o OUT.vtu [--json]: the Delaunay triangulation of a point file (issue 2).
#include <chrono>
#include <cstdio>

#include "commands.hpp"
#include "delaunay/delaunay.hpp"
#include "io/points_reader.hpp"
#include "vtk/vtu_writer.hpp"

namespace rebay::app {

namespace {

struct TriangulateArgs {
  std::string points;
  std::string output;
  bool json = false;
};

int run_triangulate(const TriangulateArgs& args) {
  std::vector<Vec2> points = read_points_file(args.points);
  const auto n = static_cast<long>(points.size());
  const auto t0 = std::chrono::steady_clock::now();
  DelaunayResult result = delaunay_triangulate(std::move(points));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  Mesh2 mesh;
  mesh.points = std::move(result.tri.points);
  mesh.tri2vert = result.tri.real_triangles();
  // The convex hull as the one boundary marker.
  mesh.marker_names = {"hull"};
  for (Index t = 0; t < result.tri.num_triangles(); ++t) {
    if (result.tri.is_dead(t) || !result.tri.is_ghost(t)) continue;
    mesh.bedge2vert.push_back(result.tri.vertex(t, 1));  // ghost (a, b, inf): the hull edge b -> a
    mesh.bedge2vert.push_back(result.tri.vertex(t, 0));
    mesh.bedge2marker.push_back(0);
  }
  write_vtu(args.output, mesh);
  const long triangles = mesh.num_triangles();
  const long duplicates = static_cast<long>(result.duplicates.size());
  if (args.json) {
    std::printf("{\"points\": %ld, \"triangles\": %ld, \"duplicates\": %ld, \"seconds\": %.6f}\n", n, triangles,
                duplicates, seconds);
  } else {
    std::printf("points %ld, triangles %ld, duplicates skipped %ld, triangulation %.3f s -> %s\n", n, triangles,
                duplicates, seconds, args.output.c_str());
    for (std::size_t i = 0; i < result.duplicates.size() && i < 10; ++i)
      std::printf("  duplicate: point %d repeats point %d\n", result.duplicates[i].first, result.duplicates[i].second);
    if (result.dimension < 2) std::printf("  all points are collinear or coincide: no triangles\n");
  }
  return 0;
}

}  // namespace

void register_triangulate(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<TriangulateArgs>();
  CLI::App* sub = app.add_subcommand("triangulate", "Delaunay triangulation of a point file, written as VTU");
  sub->add_option("POINTS", args->points, "text file: 'x y' per line; blank lines and # comments allowed")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--output", args->output, "output .vtu file")->required();
  sub->add_flag("--json", args->json, "print points, triangles, duplicates and seconds as one JSON object");
  commands.add(sub, [args] { return run_triangulate(*args); });
}

}  // namespace rebay::app
