#include "config/case_config.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "config/case_sections.hpp"
#include "config/toml_params.hpp"
#include "core/error.hpp"
#include "io/mesh_formats.hpp"
#include "io/poly_reader.hpp"
#include "io/selig_reader.hpp"

namespace rebay {

namespace {

using S = ParamSpec;
using T = ParamType;

const std::vector<std::string>& section_names() {
  static const std::vector<std::string> names = {"case",   "geometry", "size",     "mesher",
                                                 "output", "flow",     "boundary", "solver",
                                                 "adaptation"};
  return names;
}

Vec2 get_vec2(const ParamTable& t, const std::string& key) {
  const std::vector<double>& v = t.get_doubles(key);
  if (v.size() != 2) t.fail(key, "expected two numbers [x, y], got " + std::to_string(v.size()));
  return Vec2(v[0], v[1]);
}
Vec2 get_vec2(const ParamTable& t, const std::string& key, const Vec2& fallback) {
  return t.contains(key) ? get_vec2(t, key) : fallback;
}

std::vector<std::string> curve_markers(const ParamTable& c, const std::string& name, std::size_t per_edge) {
  if (c.contains("markers")) {
    const std::vector<std::string>& m = c.get_strings("markers");
    if (m.size() != 1 && m.size() != per_edge)
      c.fail("markers", "give 1 marker or " + std::to_string(per_edge) + " (one per edge), got " +
                            std::to_string(m.size()));
    return m;
  }
  return {c.get_string("marker", name)};
}

// Rotation by angle (degrees, positive = clockwise / nose up) about `origin`, then scaling.
std::vector<Vec2> place(const std::vector<Vec2>& pts, double chord, const Vec2& origin, double angle_deg) {
  const double c = std::cos(-angle_deg * M_PI / 180.0), s = std::sin(-angle_deg * M_PI / 180.0);
  std::vector<Vec2> out;
  for (const Vec2& p : pts) {
    const Vec2 q = chord * p;
    out.push_back(origin + Vec2(c * q.x() - s * q.y(), s * q.x() + c * q.y()));
  }
  return out;
}

BoundaryLoop build_curve(const ParamTable& c, std::size_t index, const std::filesystem::path& base) {
  static const std::vector<std::string> types = {"polygon", "rectangle", "circle", "ellipse", "naca4", "selig"};
  const std::string type = c.get_string("type");
  const std::string name = c.get_string("name", "curve_" + std::to_string(index + 1));
  std::vector<ParamSpec> specs = {S::required_param("type", T::String, "curve kind"),
                                  S::optional_param("name", T::String, "curve name"),
                                  S::optional_param("marker", T::String, "boundary marker"),
                                  S::optional_param("markers", T::StringList, "markers per edge")};
  auto add = [&](std::initializer_list<ParamSpec> more) { specs.insert(specs.end(), more); };
  if (type == "polygon") {
    add({S::required_param("points", T::DoubleList, "[[x, y], ...]")});
  } else if (type == "rectangle") {
    add({S::required_param("lower", T::DoubleList, "[x, y]"), S::required_param("upper", T::DoubleList, "[x, y]")});
  } else if (type == "circle") {
    add({S::required_param("center", T::DoubleList, "[x, y]"), S::required_param("radius", T::Double, "radius")});
  } else if (type == "ellipse") {
    add({S::required_param("center", T::DoubleList, "[x, y]"), S::required_param("radii", T::DoubleList, "[a, b]"),
         S::optional_param("angle", T::Double, "rotation in degrees")});
  } else if (type == "naca4" || type == "selig") {
    add({type == "naca4" ? S::required_param("digits", T::String, "e.g. \"0012\"")
                         : S::required_param("file", T::String, "Selig .dat file"),
         S::optional_param("chord", T::Double, "chord length"), S::optional_param("origin", T::DoubleList, "[x, y]"),
         S::optional_param("angle", T::Double, "incidence in degrees, nose up")});
  } else {
    std::string allowed;
    for (const auto& t : types) allowed += (allowed.empty() ? "" : ", ") + t;
    const std::string near = closest_match(type, types);
    c.fail("type", "unknown curve type '" + type + "'; allowed: " + allowed +
                       (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
  c.validate(specs);
  try {
    if (type == "polygon") {
      const std::vector<double>& v = c.get_doubles("points");
      if (v.size() % 2 != 0 || v.size() < 6) c.fail("points", "expected at least three rows [x, y]");
      std::vector<Vec2> pts;
      for (std::size_t i = 0; i + 1 < v.size(); i += 2) pts.emplace_back(v[i], v[i + 1]);
      return make_polygon(name, pts, curve_markers(c, name, pts.size()));
    }
    if (type == "rectangle") return make_rectangle(name, get_vec2(c, "lower"), get_vec2(c, "upper"), curve_markers(c, name, 4));
    if (type == "circle") {
      BoundaryLoop loop = make_circle(name, get_vec2(c, "center"), c.get_positive("radius"));
      loop.pieces[0].marker = curve_markers(c, name, 1)[0];
      return loop;
    }
    if (type == "ellipse") {
      const Vec2 r = get_vec2(c, "radii");
      if (!(r.x() > 0 && r.y() > 0)) c.fail("radii", "both radii must be > 0");
      BoundaryLoop loop = make_ellipse(name, get_vec2(c, "center"), r.x(), r.y(), c.get_double("angle", 0.0));
      loop.pieces[0].marker = curve_markers(c, name, 1)[0];
      return loop;
    }
    const double chord = c.get_positive("chord", 1.0);
    const Vec2 origin = get_vec2(c, "origin", Vec2(0, 0));
    const double angle = c.get_double("angle", 0.0);
    BoundaryLoop loop;
    if (type == "naca4") {
      loop = make_naca4(name, c.get_string("digits"), chord, origin, angle);
    } else {
      const SeligAirfoil foil = read_selig_file(c.get_existing_file("file", base));
      loop = make_closed_curve(name, place(foil.points, chord, origin, angle));
    }
    loop.pieces[0].marker = curve_markers(c, name, 1)[0];
    return loop;
  } catch (const Error& e) {
    const std::string message = e.what();
    // Errors from the curve builders name the curve; add the place in the case file.
    if (message.find(".toml") != std::string::npos) throw;
    c.fail_table(message);
  }
}

const std::vector<ParamSpec>& mesher_specs() {
  static const std::vector<ParamSpec> specs = {
      S::with_default("method", std::int64_t{2}, "1 = Voronoi vertex (section 5), 2 = Voronoi segment (section 6)"),
      S::with_default("delta", 1.3, "acceptance ratio of section 6.3"),
      S::with_default("smoothing", true, "Laplacian smoothing (section 7.1)"),
      S::with_default("smoothing_passes", std::int64_t{3}, "smoothing sweeps"),
      S::with_default("protection", std::string("constrained"), "constrained | paper"),
      S::with_default("front_order", std::string("relative"), "relative | circumradius"),
      S::with_default("max_points", std::int64_t{0}, "refuse meshes with more points (0 = no limit)")};
  return specs;
}

MesherOptions build_mesher(const ParamTable& m) {
  m.validate(mesher_specs());
  MesherOptions o;
  const std::int64_t method = m.get_integer("method", 2);
  if (method != 1 && method != 2) m.fail("method", "must be 1 or 2, got " + std::to_string(method));
  o.method = method == 1 ? MeshMethod::kVoronoiVertex : MeshMethod::kVoronoiSegment;
  o.delta = m.get_double("delta", 1.3);
  if (!(o.delta >= 1.0 && o.delta <= 4.0)) m.fail("delta", "must be in [1, 4]");
  const std::int64_t passes = m.get_integer("smoothing_passes", 3);
  if (passes < 0 || passes > 100) m.fail("smoothing_passes", "must be in [0, 100]");
  o.smoothing_passes = m.get_bool("smoothing", true) ? static_cast<int>(passes) : 0;
  const std::string protection = m.get_string("protection", "constrained");
  if (protection != "constrained" && protection != "paper") m.fail("protection", "must be \"constrained\" or \"paper\"");
  o.protection = protection == "paper" ? BoundaryProtection::kDiscardPoint : BoundaryProtection::kConstrainedCavity;
  const std::string order = m.get_string("front_order", "relative");
  if (order != "relative" && order != "circumradius") m.fail("front_order", "must be \"relative\" or \"circumradius\"");
  o.front_order = order == "circumradius" ? FrontOrder::kCircumradius : FrontOrder::kRelativeCircumradius;
  o.max_points = m.get_integer("max_points", 0);
  if (o.max_points < 0) m.fail("max_points", "must be >= 0");
  return o;
}

const std::vector<ParamSpec>& output_specs() {
  static const std::vector<ParamSpec> specs = {
      S::with_default("directory", std::string("output"), "output directory, relative to the case"),
      S::optional_param("formats", T::StringList, "vtu, su2, msh (Gmsh 4.1 ASCII), msh-binary, msh22"),
      S::with_default("previews", true, "PNG previews"),
      S::optional_param("fields", T::StringList, "solution point arrays to write"),
      S::with_default("preview_field", std::string("mach"), "the colour map of solution previews"),
      S::optional_param("preview_view", T::DoubleList, "[xmin, ymin, xmax, ymax] shown in previews"),
      S::with_default("preview_width", std::int64_t{1200}, "preview width in pixels")};
  return specs;
}

OutputOptions build_output(const ParamTable& o, const std::filesystem::path& case_dir) {
  o.validate(output_specs());
  OutputOptions out;
  const std::filesystem::path dir = o.get_string("directory", "output");
  out.directory = dir.is_absolute() ? dir : case_dir / dir;
  if (o.contains("formats")) {
    out.formats = o.get_strings("formats");
    try {
      parse_mesh_formats(out.formats);
    } catch (const Error& e) {
      o.fail("formats", e.what());
    }
  }
  out.previews = o.get_bool("previews", true);
  if (o.contains("fields")) {
    out.fields = o.get_strings("fields");
    for (const std::string& f : out.fields) config::one_of(o, "fields", f, known_solution_fields(), "field");
  }
  out.preview_field =
      config::one_of(o, "preview_field", o.get_string("preview_field", "mach"), known_solution_fields(), "field");
  if (out.preview_field == "velocity") o.fail("preview_field", "must be a scalar field, not velocity");
  if (o.contains("preview_view")) {
    out.preview_view = o.get_doubles("preview_view");
    const auto& v = out.preview_view;
    if (v.size() != 4 || !(v[0] < v[2] && v[1] < v[3]))
      o.fail("preview_view", "expected [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax");
  }
  out.preview_width = config::int_in_range(o, "preview_width", o.get_integer("preview_width", 1200), 100, 8000);
  return out;
}

const std::vector<ParamSpec>& geometry_specs() {
  static const std::vector<ParamSpec> specs = {
      S::optional_param("boundary", T::TableList, "curves: the first is the outer boundary, the rest holes"),
      S::optional_param("poly", T::String, "a Triangle .poly file"),
      S::optional_param("poly_markers", T::Table, "segment marker -> boundary marker name")};
  return specs;
}

const std::vector<ParamSpec>& case_specs() {
  static const std::vector<ParamSpec> specs = {S::optional_param("name", T::String, "case name"),
                                               S::with_default("dimension", std::int64_t{2}, "2 or 3")};
  return specs;
}

// Applies "section.key=value" (value in TOML syntax) to the parsed file, before any validation.
void apply_override(ParamTable& root, const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  const std::string path = assignment.substr(0, eq);
  const std::size_t dot = path.find('.');
  REBAY_CHECK(eq != std::string::npos && dot != std::string::npos && dot > 0 && dot + 1 < path.size(),
              "--set " << assignment << ": expected SECTION.KEY=VALUE, e.g. --set adaptation.cycles=2");
  auto trim = [](std::string t) {
    t.erase(0, t.find_first_not_of(" \t"));
    t.erase(t.find_last_not_of(" \t") + 1);
    return t;
  };
  const std::string section = trim(path.substr(0, dot)), key = trim(path.substr(dot + 1));
  const ParamTable parsed = parse_toml_text("v = " + assignment.substr(eq + 1), "--set " + assignment);
  const ParamTable::Entry* value = parsed.find("v");
  REBAY_CHECK(value, "--set " << assignment << ": no value");
  const std::vector<std::string> sections = section_names();
  if (std::find(sections.begin(), sections.end(), section) == sections.end()) {
    const std::string near = closest_match(section, sections);
    REBAY_FAIL("--set " << assignment << ": unknown section '" << section << "'"
                        << (near.empty() ? "" : "; did you mean '" + near + "'?"));
  }
  ParamTable table = root.contains(section) ? root.get_table(section) : ParamTable(section);
  table.set(key, value->value, SourceLocation{"--set " + assignment, 0, 0});
  const SourceLocation where = root.contains(section) ? root.location_of(section) : SourceLocation{};
  root.set(section, std::move(table), where);
}

std::vector<std::string> geometry_markers(const Domain& domain) {
  std::vector<std::string> markers;
  for (const BoundaryLoop& loop : domain.loops)
    for (const CurvePiece& piece : loop.pieces)
      if (std::find(markers.begin(), markers.end(), piece.marker) == markers.end()) markers.push_back(piece.marker);
  return markers;
}

}  // namespace

Domain build_domain(const ParamTable& g, const std::filesystem::path& base_dir) {
  g.validate(geometry_specs());
  Domain domain;
  if (g.contains("poly")) {
    if (g.contains("boundary")) g.fail("poly", "give either geometry.poly or [[geometry.boundary]] curves, not both");
    std::map<long long, std::string> names;
    if (g.contains("poly_markers")) {
      const ParamTable& pm = g.get_table("poly_markers");
      for (const auto& e : pm.entries()) {
        long long id = 0;
        try {
          id = std::stoll(e.key);
        } catch (...) {
          pm.fail(e.key, "keys must be segment marker numbers, e.g. 1 = \"wall\"");
        }
        names[id] = pm.get_string(e.key);
      }
    }
    const std::filesystem::path path = g.get_existing_file("poly", base_dir);
    return poly_to_domain(read_poly_file(path), path.string(), names);
  }
  if (!g.contains("boundary")) g.fail_table("needs [[geometry.boundary]] curves or geometry.poly");
  const auto& curves = g.get_tables("boundary");
  for (std::size_t i = 0; i < curves.size(); ++i) domain.loops.push_back(build_curve(*curves[i], i, base_dir));
  return domain;
}

const ParamTable& CaseConfig::section(const std::string& section_name) const {
  static const ParamTable empty;
  return root.contains(section_name) ? root.get_table(section_name) : empty;
}

std::vector<std::string> known_sections() { return section_names(); }

std::vector<std::string> known_keys(const std::string& section) {
  auto keys = [](const std::vector<ParamSpec>& specs) {
    std::vector<std::string> out;
    for (const ParamSpec& s : specs) out.push_back(s.key);
    return out;
  };
  if (section == "case") return keys(case_specs());
  if (section == "geometry") {
    std::vector<std::string> out = keys(geometry_specs());
    for (const char* k : {"type", "name", "marker", "markers", "points", "lower", "upper", "center", "radius",
                          "radii", "angle", "digits", "file", "chord", "origin"})
      out.push_back(k);
    return out;
  }
  if (section == "mesher") return keys(mesher_specs());
  if (section == "output") return keys(output_specs());
  if (section == "flow") return keys(config::flow_specs());
  if (section == "solver") return keys(config::solver_specs());
  if (section == "adaptation") return keys(config::adaptation_specs());
  if (section == "boundary") return {"type", "monitor", "vortex"};
  return {};  // size: the providers' keys (SizeFieldRegistry)
}

void require_flow_case(const CaseConfig& config) {
  REBAY_CHECK(config.flow.present, config.file.string() << ": this case has no [flow] section; solving needs "
                                                        << "at least [flow] mach = ... and a [boundary] condition "
                                                        << "for every marker");
  const std::vector<std::string> markers = geometry_markers(config.domain);
  for (const std::string& m : markers) {
    const bool found = std::any_of(config.boundary.conditions.begin(), config.boundary.conditions.end(),
                                   [&](const BoundaryConditionOption& c) { return c.marker == m; });
    if (!found) {
      const ParamTable& b = config.section("boundary");
      const std::string where = to_string(config.root.contains("boundary") ? b.location() : SourceLocation{config.file.string(), 0, 0});
      REBAY_FAIL(where << ": boundary: the marker '" << m << "' has no boundary condition; add for example "
                       << m << " = \"slip_wall\" (allowed: slip_wall, symmetry, far_field, supersonic_inflow, "
                       << "supersonic_outflow)");
    }
  }
}

CaseConfig load_case(const std::filesystem::path& case_dir_or_file, const std::vector<std::string>& overrides) {
  CaseConfig config;
  std::error_code ec;
  const std::filesystem::path given = std::filesystem::absolute(case_dir_or_file, ec);
  if (std::filesystem::is_directory(given, ec)) {
    config.directory = given;
    config.file = given / "case.toml";
  } else {
    config.file = given;
    config.directory = given.parent_path();
  }
  REBAY_CHECK(std::filesystem::is_regular_file(config.file, ec),
              config.file.string() << ": no case file here (a case is a directory with a case.toml)");
  config.root = parse_toml_file(config.file);
  for (const std::string& assignment : overrides) apply_override(config.root, assignment);
  const ParamTable& root = config.root;
  std::vector<ParamSpec> sections;
  for (const std::string& s : section_names()) sections.push_back(S::optional_param(s, T::Table, s));
  root.validate(sections);

  const ParamTable& c = config.section("case");
  c.validate(case_specs());
  config.name = c.get_string("name", config.directory.filename().string());
  config.dimension = static_cast<int>(c.get_integer("dimension", 2));
  if (config.dimension != 2 && config.dimension != 3) c.fail("dimension", "must be 2 or 3");
  if (!root.contains("geometry")) root.fail_table("a case needs a [geometry] section");
  if (config.dimension == 2) config.domain = build_domain(config.section("geometry"), config.directory);
  if (!root.contains("size")) root.fail_table("a case needs a [size] section (for example: type = \"uniform\", h = 0.1)");
  config.size = config.section("size");
  config.mesher = build_mesher(config.section("mesher"));
  config.output = build_output(config.section("output"), config.directory);
  config.flow = config::build_flow(config.section("flow"));
  config.flow.present = root.contains("flow");
  config.boundary = config::build_boundary(config.section("boundary"), geometry_markers(config.domain));
  config.solver = config::build_solver(config.section("solver"));
  if (root.contains("adaptation")) config.adaptation = config::build_adaptation(config.section("adaptation"));
  if (root.contains("boundary") || root.contains("solver") || root.contains("adaptation")) require_flow_case(config);
  return config;
}

}  // namespace rebay
