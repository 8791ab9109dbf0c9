#include "io/field_checks.hpp"

#include <set>

#include "core/error.hpp"

namespace rebay::io {

namespace {

void check_list(const std::vector<Field>& fields, Index count, const char* kind, const char* per,
                const std::filesystem::path& file) {
  std::set<std::string> seen;
  for (const Field& f : fields) {
    REBAY_CHECK(!f.name.empty(), "writing '" << file.string() << "': a " << kind
                                             << " array has an empty name");
    REBAY_CHECK(seen.insert(f.name).second, "writing '" << file.string() << "': two " << kind
                                                        << " arrays are named '" << f.name << "'");
    REBAY_CHECK(f.components >= 1 && f.components <= 9,
                "writing '" << file.string() << "': " << kind << " array '" << f.name << "' has "
                            << f.components << " components; 1 to 9 are allowed");
    REBAY_CHECK(f.num_values() == static_cast<std::size_t>(count) * f.components,
                "writing '" << file.string() << "': " << kind << " array '" << f.name << "' has "
                            << f.num_values() << " values; " << count << " " << per << " x "
                            << f.components << " components = " << count * f.components
                            << " are needed");
  }
}

const Field& require(const std::vector<Field>& fields, const MeshFields& all, std::string_view name,
                     const char* kind, const std::filesystem::path& file) {
  for (const Field& f : fields)
    if (f.name == name) return f;
  REBAY_FAIL("'" << file.string() << "' has no " << kind << " array '" << name << "'; its point arrays are: "
                 << list_field_names(all.point_fields)
                 << "; its cell arrays are: " << list_field_names(all.cell_fields));
}

}  // namespace

void check_fields(const MeshFields& fields, Index num_points, Index num_cells,
                  const std::filesystem::path& file) {
  check_list(fields.point_fields, num_points, "point", "points", file);
  check_list(fields.cell_fields, num_cells, "cell", "cells", file);
}

const Field& require_point_field(const MeshFields& fields, std::string_view name,
                                 const std::filesystem::path& file) {
  return require(fields.point_fields, fields, name, "point", file);
}

const Field& require_cell_field(const MeshFields& fields, std::string_view name,
                                const std::filesystem::path& file) {
  return require(fields.cell_fields, fields, name, "cell", file);
}

std::string list_field_names(const std::vector<Field>& fields) {
  if (fields.empty()) return "none";
  std::string out;
  for (const Field& f : fields) {
    if (!out.empty()) out += ", ";
    out += f.name;
  }
  return out;
}

}  // namespace rebay::io
