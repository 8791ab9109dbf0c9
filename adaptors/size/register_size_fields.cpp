#include "size/register_size_fields.hpp"

#include <algorithm>
#include <cctype>

#include "core/error.hpp"
#include "openvdb/vdb_size_field.hpp"
#include "plugin/plugin_loader.hpp"
#include "size/background_mesh.hpp"
#include "size/builtin_fields.hpp"
#include "size/formula_size_field.hpp"
#include "vtk/vtu_reader.hpp"

namespace rebay {

namespace {

bool has_extension(const std::filesystem::path& file, std::string_view extension) {
  std::string e = file.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e == extension;
}

SizeFieldPtr make_background_mesh(const ParamTable& p, const SizeFieldContext& context,
                                  const SizeFieldRegistry&) {
  const bool has_points = p.contains("points"), has_file = p.contains("file");
  if (has_points == has_file)
    p.fail_table("a background mesh needs its back-points either inline ('points') or from a file "
                 "('file'), exactly one of the two");
  BackPoints back;
  if (has_points) {
    try {
      back = back_points_from_list(p.get_doubles("points"));
    } catch (const Error& e) {
      p.fail("points", e.what());
    }
  } else {
    const std::filesystem::path file = p.get_existing_file("file", context.base_dir);
    try {
      if (has_extension(file, ".vtu")) {
        VtuPointScalar vtu = read_vtu_point_scalar(file, p.get_string("array"));
        back.points = std::move(vtu.mesh.points);
        back.h = std::move(vtu.values);
      } else {
        if (p.contains("array") && p.find("array")->location.line > 0)
          p.fail("array", "applies to a .vtu file only; a text file holds 'x y h' per line");
        back = read_back_points_text(file);
      }
    } catch (const Error& e) {
      p.fail("file", e.what());
    }
  }
  try {
    return std::make_shared<BackgroundMeshSizeField>(std::move(back.points), std::move(back.h));
  } catch (const Error& e) {
    p.fail(has_points ? "points" : "file", e.what());
  }
}

SizeFieldPtr make_formula(const ParamTable& p, const SizeFieldContext& context,
                          const SizeFieldRegistry&) {
  const std::string& expression = p.get_string("expr");
  std::shared_ptr<FormulaSizeField> field;
  try {
    field = std::make_shared<FormulaSizeField>(expression);
  } catch (const FormulaError& e) {
    // Point at the character: the key's location is the value's opening quote.
    SourceLocation at = p.location_of("expr");
    if (at.column > 0) at.column += 1 + e.position();
    const std::string where = to_string(at);
    REBAY_FAIL((where.empty() ? "" : where + ": ")
               << p.qualified("expr") << ": the formula does not parse: " << e.what()
               << "\n    " << expression << "\n    "
               << std::string(static_cast<std::size_t>(std::max(0, e.position())), ' ') << "^");
  }
  if (const auto box = context.box()) check_size_field_on_box(*field, *box, p, "expr");
  return field;
}

SizeFieldPtr make_openvdb(const ParamTable& p, const SizeFieldContext& context,
                          const SizeFieldRegistry&) {
  const std::filesystem::path file = p.get_existing_file("file", context.base_dir);
  try {
    return read_vdb_size_field(file, p.get_string("grid"));
  } catch (const Error& e) {
    p.fail("file", e.what());
  }
}

}  // namespace

void register_builtin_size_fields(SizeFieldRegistry& registry) {
  register_framework_size_fields(registry);
  registry.add(
      {"background_mesh",
       "nodal sizes on a Delaunay triangulation of back-points, linear in each triangle (paper "
       "section 5); outside it, the value at the nearest point of its boundary",
       {ParamSpec::optional_param("points", ParamType::DoubleList,
                                  "inline back-points: a flat list x0, y0, h0, x1, y1, h1, ..."),
        ParamSpec::optional_param("file", ParamType::String,
                                  "a .vtu (any 2D mesh with a point array) or a text file of "
                                  "'x y h' lines"),
        ParamSpec::with_default("array", std::string("h"), "the VTU point array holding h")},
       make_background_mesh});
  registry.add({"formula",
                "h(x, y) as a muParser expression, e.g. \"0.02 + 0.1 * sqrt(x^2 + y^2)\"",
                {ParamSpec::required_param("expr", ParamType::String,
                                           "the expression in x and y (muParser syntax)")},
                make_formula});
  registry.add({"openvdb",
                "a FloatGrid of sizes from a .vdb file, sampled trilinearly at z = 0 "
                "(write one with `rebay vdb`)",
                {ParamSpec::required_param("file", ParamType::String, "the .vdb file"),
                 ParamSpec::with_default("grid", std::string("h"), "the grid's name in the file")},
                make_openvdb});
  register_plugin_size_field(registry);
}

}  // namespace rebay
