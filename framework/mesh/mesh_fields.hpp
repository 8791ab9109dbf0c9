// MeshFields: named arrays carried with a mesh to the writers and back from the readers
// (solution fields, the target size h, error indicators, point-status flags).
//
// A Field has one tuple per point (point fields) or per cell (cell fields: triangles of a Mesh2,
// tetrahedra of a Mesh3), `components` values per tuple (1 = scalar, 2 or 3 = vector), stored
// tuple-major: values[i * components + c]. Values are either real (double) or integer (int32).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/types.hpp"

namespace rebay {

struct Field {
  std::string name;
  int components = 1;
  std::variant<std::vector<double>, std::vector<std::int32_t>> values;

  bool is_integer() const { return values.index() == 1; }
  const std::vector<double>& real() const { return std::get<0>(values); }
  const std::vector<std::int32_t>& integer() const { return std::get<1>(values); }
  std::size_t num_values() const {
    return std::visit([](const auto& v) { return v.size(); }, values);
  }
  std::size_t num_tuples() const { return components > 0 ? num_values() / components : 0; }
  // Value c of tuple i as a double (integers converted).
  double as_double(std::size_t i, int c = 0) const {
    const std::size_t k = i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c);
    return is_integer() ? static_cast<double>(integer()[k]) : real()[k];
  }

  static Field scalar(std::string name, std::vector<double> v) {
    return Field{std::move(name), 1, std::move(v)};
  }
  static Field integers(std::string name, std::vector<std::int32_t> v) {
    return Field{std::move(name), 1, std::move(v)};
  }
  static Field vectors(std::string name, const std::vector<Vec2>& v) {
    std::vector<double> flat;
    flat.reserve(2 * v.size());
    for (const Vec2& x : v) flat.insert(flat.end(), {x.x(), x.y()});
    return Field{std::move(name), 2, std::move(flat)};
  }
  static Field vectors(std::string name, const std::vector<Vec3>& v) {
    std::vector<double> flat;
    flat.reserve(3 * v.size());
    for (const Vec3& x : v) flat.insert(flat.end(), {x.x(), x.y(), x.z()});
    return Field{std::move(name), 3, std::move(flat)};
  }
};

struct MeshFields {
  std::vector<Field> point_fields;
  std::vector<Field> cell_fields;

  bool empty() const { return point_fields.empty() && cell_fields.empty(); }
  // nullptr if absent.
  const Field* find_point_field(std::string_view name) const { return find(point_fields, name); }
  const Field* find_cell_field(std::string_view name) const { return find(cell_fields, name); }

 private:
  static const Field* find(const std::vector<Field>& fields, std::string_view name) {
    for (const Field& f : fields)
      if (f.name == name) return &f;
    return nullptr;
  }
};

}  // namespace rebay
