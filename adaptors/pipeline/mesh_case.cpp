#include "pipeline/mesh_case.hpp"

#include <chrono>
#include <cstdio>
#include <sstream>

#include "core/atomic_file.hpp"
#include "io/mesh_formats.hpp"
#include "preview/mesh_png.hpp"
#include "size/cell_estimate.hpp"
#include "size/register_size_fields.hpp"
#include "vtk/vtu_writer.hpp"

namespace rebay {

SizeFieldContext size_context(const Domain& domain, const std::filesystem::path& base_dir) {
  SizeFieldContext context;
  context.base_dir = base_dir;
  Box2 box;
  for (const BoundaryLoop& loop : domain.loops) {
    for (const CurvePiece& piece : loop.pieces) {
      BoundaryPolyline line{piece.marker, {}, false};
      const int samples = piece.straight ? 1 : 128;
      for (int i = 0; i <= samples; ++i) {
        line.points.push_back(piece.eval(static_cast<double>(i) / samples));
        box.extend(line.points.back());
      }
      context.boundaries.push_back(std::move(line));
    }
  }
  context.domain_box = box;
  return context;
}

SizeFieldRegistry make_registry() {
  SizeFieldRegistry registry;
  register_builtin_size_fields(registry);
  return registry;
}

std::vector<BoundaryPolyline> domain_polygons(const Domain& domain) {
  std::vector<BoundaryPolyline> loops;
  for (const BoundaryLoop& loop : domain.loops) {
    BoundaryPolyline polygon{loop.name, {}, true};
    for (const CurvePiece& piece : loop.pieces) {
      const int samples = piece.straight ? 1 : 128;
      for (int i = 0; i < samples; ++i) polygon.points.push_back(piece.eval(static_cast<double>(i) / samples));
    }
    loops.push_back(std::move(polygon));
  }
  return loops;
}

MeshedDomain mesh_domain(const Domain& domain, const ParamTable& size_table, const std::filesystem::path& base_dir,
                         const MesherOptions& options, double max_cells) {
  MeshedDomain out;
  const SizeFieldRegistry registry = make_registry();
  const SizeFieldContext context = size_context(domain, base_dir);
  out.size = create_size_field(size_table, context, registry);
  check_predicted_cell_count(*out.size, *context.domain_box, domain_polygons(domain), max_cells);
  const auto t0 = std::chrono::steady_clock::now();
  out.mesh = generate_mesh(domain, *out.size, options, &out.stats);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.mesh2 = to_mesh2(out.mesh);
  out.quality = measure_quality(out.mesh2, out.size.get());
  return out;
}

std::vector<std::filesystem::path> write_mesh_outputs(const std::filesystem::path& out_dir, const MeshedDomain& meshed,
                                                      const std::vector<std::string>& formats, bool previews) {
  std::filesystem::create_directories(out_dir);
  MeshFields fields;
  fields.cell_fields.push_back(Field::scalar("quality", triangle_sigma(meshed.mesh2)));
  std::vector<double> h(meshed.mesh2.points.size());
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = meshed.size->size(meshed.mesh2.points[i]);
  fields.point_fields.push_back(Field::scalar("h", std::move(h)));
  auto written = write_mesh_files(out_dir, "mesh", meshed.mesh2, fields, parse_mesh_formats(formats));
  if (previews) {
    PreviewOptions preview;
    preview.title = std::to_string(meshed.mesh2.num_triangles()) + " triangles";
    write_mesh_png(out_dir / "mesh.png", meshed.mesh2, preview);
  }
  atomic_write_stream(out_dir / "quality.json", [&](std::ostream& out) { out << quality_json(meshed.quality); });
  return written;
}

std::string mesh_summary(const MeshedDomain& m) {
  char line[512];
  std::snprintf(line, sizeof line,
                "points %ld, triangles %ld, meshing %.3f s (boundary %.3f, insertion %.3f, smoothing %.3f); "
                "sigma >= 0.95: %.2f%%, min sigma %.3f, angles %.1f..%.1f deg, edge/h %.3f +- %.3f (%.1f%% in [0.7, 1.4])",
                m.quality.points, m.quality.cells, m.seconds, m.stats.seconds_boundary, m.stats.seconds_insert,
                m.stats.seconds_smooth, 100.0 * m.quality.fraction_sigma_095, m.quality.min_sigma,
                m.quality.min_angle_deg, m.quality.max_angle_deg, m.quality.edge_ratio_mean,
                m.quality.edge_ratio_std, 100.0 * m.quality.edge_ratio_within);
  return line;
}

}  // namespace rebay
