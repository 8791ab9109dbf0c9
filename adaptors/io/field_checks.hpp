// Checks on MeshFields shared by the writers and readers: sizes that match the mesh, names that are
// unique, and the lookup of a required array with an error that lists what the file does have.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "mesh/mesh_fields.hpp"

namespace rebay::io {

// Throws rebay::Error naming `file` if a field is empty-named, duplicated, has 0 or more than 9
// components, or does not hold exactly num_points (num_cells) tuples.
void check_fields(const MeshFields& fields, Index num_points, Index num_cells,
                  const std::filesystem::path& file);

// The point field `name`, or an Error: "<file> has no point array 'h'; its point arrays are: a, b
// (cell arrays: c)".
const Field& require_point_field(const MeshFields& fields, std::string_view name,
                                 const std::filesystem::path& file);
const Field& require_cell_field(const MeshFields& fields, std::string_view name,
                                const std::filesystem::path& file);

// "a, b, c" or "none".
std::string list_field_names(const std::vector<Field>& fields);

}  // namespace rebay::io
