#include "mesh_case_3d.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/mesh_formats.hpp"
#include "pipeline/mesh_case.hpp"
#include "tet/quality3.hpp"
#include "terminal.hpp"
#include "vtk/vtu_writer.hpp"

namespace rebay::app {

namespace {

using S = ParamSpec;
using T = ParamType;

Vec3 get_vec3(const ParamTable& t, const std::string& key) {
  const std::vector<double>& v = t.get_doubles(key);
  if (v.size() != 3) t.fail(key, "expected three numbers [x, y, z], got " + std::to_string(v.size()));
  return Vec3(v[0], v[1], v[2]);
}

SurfaceMesh read_surface(const ParamTable& t, const std::filesystem::path& base, const std::string& marker) {
  const std::filesystem::path path = t.get_existing_file("file", base);
  if (path.extension() != ".off" && path.extension() != ".OFF")
    t.fail("file", "a surface is read from an OFF file (.off), got '" + path.filename().string() + "'");
  try {
    return read_off(path, marker);
  } catch (const Error& e) {
    t.fail("file", e.what());
  }
}

// Samples h on a 9^3 grid over the box: positive and finite everywhere, or an error naming [size].
void check_size_field_3d(const SizeField& size, const Vec3& lo, const Vec3& hi, const ParamTable& table) {
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j)
      for (int k = 0; k <= 8; ++k) {
        const Vec3 x = lo + Vec3(i / 8.0 * (hi.x() - lo.x()), j / 8.0 * (hi.y() - lo.y()), k / 8.0 * (hi.z() - lo.z()));
        const double h = size.size3(x);
        if (!(h > 0 && std::isfinite(h))) {
          std::ostringstream o;
          o << "the size field '" << size.name() << "' is " << h << " at (" << x.x() << ", " << x.y() << ", "
            << x.z() << "); h must be positive and finite in the domain";
          table.fail_table(o.str());
        }
      }
}

// About 1.2 / V_regular(h) tetrahedra per unit volume (a Delaunay mesh of edge h has ~20% more than
// the regular tetrahedra of that edge would fill).
double predicted_tets(const SizeField& size, const Vec3& lo, const Vec3& hi) {
  const int n = 16;
  const Vec3 d = (hi - lo) / n;
  double count = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double h = size.size3(lo + Vec3((i + 0.5) * d.x(), (j + 0.5) * d.y(), (k + 0.5) * d.z()));
        count += d.prod() * 1.2 * 6.0 * std::sqrt(2.0) / (h * h * h);
      }
  return count;
}

}  // namespace

TetDomain read_tet_geometry(const ParamTable& g, const std::filesystem::path& base_dir) {
  static const std::vector<ParamSpec> specs = {
      S::required_param("type", T::String, "box | surface: the outer boundary"),
      S::optional_param("lower", T::DoubleList, "box: [x, y, z]"),
      S::optional_param("upper", T::DoubleList, "box: [x, y, z]"),
      S::optional_param("markers", T::StringList, "box: 1 marker or 6 (xmin, xmax, ymin, ymax, zmin, zmax)"),
      S::optional_param("file", T::String, "surface: a closed triangulated surface (.off)"),
      S::optional_param("marker", T::String, "surface: its boundary marker"),
      S::optional_param("holes", T::TableList, "closed surfaces inside: [{type = \"surface\", file = ...}]")};
  g.validate(specs);
  TetDomain domain;
  const std::string type = g.get_string("type");
  if (type == "box") {
    if (!g.contains("lower") || !g.contains("upper")) g.fail_table("a box needs 'lower' and 'upper' ([x, y, z])");
    if (g.contains("file")) g.fail("file", "applies to type = \"surface\", not to a box");
    BoxGeometry box;
    box.lower = get_vec3(g, "lower");
    box.upper = get_vec3(g, "upper");
    if (!((box.lower.array() < box.upper.array()).all()))
      g.fail("upper", "must be above 'lower' in x, y and z");
    if (g.contains("markers")) {
      const std::vector<std::string>& m = g.get_strings("markers");
      if (m.size() != 1 && m.size() != 6)
        g.fail("markers", "give 1 marker or 6 (xmin, xmax, ymin, ymax, zmin, zmax), got " + std::to_string(m.size()));
      for (int i = 0; i < 6; ++i) box.markers[static_cast<std::size_t>(i)] = m[m.size() == 1 ? 0 : static_cast<std::size_t>(i)];
    }
    domain.box = box;
  } else if (type == "surface") {
    for (const char* key : {"lower", "upper", "markers"})
      if (g.contains(key)) g.fail(key, "applies to type = \"box\", not to a surface");
    if (!g.contains("file")) g.fail_table("a surface needs 'file' (an .off file)");
    domain.outer = read_surface(g, base_dir, g.get_string("marker", "wall"));
  } else {
    g.fail("type", "unknown 3D geometry type '" + type + "'; allowed: box, surface");
  }
  if (g.contains("holes")) {
    static const std::vector<ParamSpec> hole_specs = {
        S::required_param("type", T::String, "surface"), S::required_param("file", T::String, ".off file"),
        S::optional_param("marker", T::String, "boundary marker")};
    const auto& holes = g.get_tables("holes");
    for (std::size_t i = 0; i < holes.size(); ++i) {
      const ParamTable& h = *holes[i];
      h.validate(hole_specs);
      if (h.get_string("type") != "surface")
        h.fail("type", "unknown hole type '" + h.get_string("type") + "'; allowed: surface");
      domain.holes.push_back(read_surface(h, base_dir, h.get_string("marker", "hole_" + std::to_string(i + 1))));
    }
  }
  return domain;
}

int mesh_case_3d(const CaseConfig& config, const Mesh3dRequest& request) {
  // Unknown or clashing output formats are refused before meshing.
  const std::vector<MeshFormat> formats =
      parse_mesh_formats(request.formats.empty() ? config.output.formats : request.formats);
  const ParamTable& geometry = config.section("geometry");
  const TetDomain domain = read_tet_geometry(geometry, config.directory);
  Vec3 lo, hi;
  if (domain.box) {
    lo = domain.box->lower, hi = domain.box->upper;
  } else {
    lo = hi = domain.outer.points.at(0);
    for (const Vec3& p : domain.outer.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  // The size field: any provider; its 2D checks run over the box's xy extent, ours over the box.
  ParamTable size_table = config.size;
  if (request.uniform_size > 0) size_table = ParamTable("size").set("type", "uniform").set("h", request.uniform_size);
  if (size_table.contains("gradation") && size_table.get_double("gradation") != 0.0)
    size_table.fail("gradation", "size gradation is 2D only; remove it (or set 0) in a 3D case");
  SizeFieldContext context;
  context.base_dir = config.directory;
  Box2 box2;
  box2.extend(Vec2(lo.x(), lo.y()));
  box2.extend(Vec2(hi.x(), hi.y()));
  context.domain_box = box2;
  const SizeFieldRegistry registry = make_registry();
  const SizeFieldPtr size = registry.create(size_table, context);
  check_size_field_3d(*size, lo, hi, size_table);
  const double predicted = predicted_tets(*size, lo, hi);
  if (predicted > request.max_cells) {
    std::ostringstream o;
    o << "the size field predicts about " << predicted << " tetrahedra, more than --max-cells " << request.max_cells
      << "; coarsen it or raise the limit";
    size_table.fail_table(o.str());
  }

  TetMeshOptions options;
  options.surface = config.mesher;
  options.volume.method = config.mesher.method;
  options.volume.delta = config.mesher.delta;
  options.volume.protection = config.mesher.protection;
  options.volume.front_order = config.mesher.front_order;
  options.volume.max_points = config.mesher.max_points;
  options.slivers.smoothing_passes = config.mesher.smoothing_passes;  // 0 when smoothing = false
  Progress progress("meshing");
  options.volume.progress = [&progress](std::int64_t points) { progress.update(std::to_string(points) + " points"); };
  TetMeshResult r = [&] {
    try {
      return mesh_tet_domain(domain, *size, options);
    } catch (const Error& e) {  // geometry errors name the case file, as in 2D
      const std::string what = e.what();
      if (what.find(config.file.string()) != std::string::npos) throw;
      throw Error(config.file.string() + ": " + what);
    }
  }();
  progress.finish();
  const std::string err = validate(r.volume.tet);
  REBAY_CHECK(err.empty(), "internal: the tetrahedral mesh failed validation: " << err);
  const std::string conformity = check_surface_conformity(r.volume);
  REBAY_CHECK(conformity.empty(), "internal: " << conformity);

  const std::filesystem::path out_dir = request.out_dir.empty() ? config.output.directory : request.out_dir;
  std::filesystem::create_directories(out_dir);
  MeshFields fields;
  fields.cell_fields.push_back(Field::scalar("quality", tet_sigma_field(r.mesh)));
  fields.cell_fields.push_back(Field::scalar("min_dihedral", tet_min_dihedral_field(r.mesh)));
  std::vector<double> h(r.mesh.points.size());
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = size->size3(r.mesh.points[i]);
  fields.point_fields.push_back(Field::scalar("h", std::move(h)));
  const auto written = write_mesh_files(out_dir, "mesh", r.mesh, fields, formats);
  const TetQualityReport q = measure_tet_quality(r.mesh, size.get());
  std::ostringstream extra;
  extra.precision(6);
  extra << "\"min_dihedral_deg_before_sliver_removal\": " << r.sliver_stats.min_dihedral_before
        << ",\n  \"method\": " << static_cast<int>(options.volume.method) << ",\n  \"surface_triangles\": "
        << r.surface_triangles << ",\n  \"surface_recovery_points\": " << r.volume.recovery_points
        << ",\n  \"seconds\": {\"total\": " << r.seconds << ", \"surface\": " << r.seconds_surface
        << ", \"boundary\": " << r.seconds_boundary << ", \"volume\": " << r.seconds_volume
        << ", \"slivers\": " << r.seconds_slivers << "}";
  atomic_write_stream(out_dir / "quality.json", [&](std::ostream& out) { out << tet_quality_json(q, extra.str()); });
  std::printf("points %ld, tetrahedra %ld, meshing %.3f s (surface %.3f, boundary %.3f, volume %.3f, slivers %.3f); "
              "sigma >= 0.95: %.2f%%, mean sigma %.3f, dihedral %.1f..%.1f deg (before sliver removal %.1f), "
              "edge/h %.3f +- %.3f\n",
              q.points, q.cells, r.seconds, r.seconds_surface, r.seconds_boundary, r.seconds_volume,
              r.seconds_slivers, 100.0 * q.fraction_sigma_095, q.mean_sigma, q.min_dihedral_deg, q.max_dihedral_deg,
              r.sliver_stats.min_dihedral_before, q.edge_ratio_mean, q.edge_ratio_std);
  for (const auto& path : written) std::printf("  -> %s\n", path.string().c_str());
  return 0;
}

}  // namespace rebay::app
