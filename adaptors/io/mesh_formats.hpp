// One entry point for the mesh files rebay reads and writes, chosen by name or by extension:
//   .vtu  VTK XML unstructured grid (vtk/vtu_writer.hpp, vtk/vtu_reader.hpp): mesh, markers, fields
//   .su2  SU2 native (io/su2_writer.hpp): mesh and markers; fields are not part of the format
//   .msh  Gmsh MSH 4.1, ASCII or binary, or 2.2 ASCII (io/gmsh_writer.hpp); reads 2.2 and 4.1:
//         mesh, markers, views as fields
// Used by `rebay convert IN OUT` and the output formats of `rebay mesh` / `rebay run`.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh2.hpp"
#include "mesh/mesh3.hpp"
#include "mesh/mesh_fields.hpp"

namespace rebay {

enum class MeshFormat { Vtu, Su2, Gmsh, GmshBinary, Gmsh22 };

// "vtu", "su2", "msh" (= "gmsh", "msh41"), "msh-binary" (= "gmsh-binary", "msh41-binary"),
// "msh22" (MSH 2.2 ASCII); an Error listing these for anything else.
MeshFormat parse_mesh_format(std::string_view name);
// From the extension (.vtu, .su2, .msh -> ASCII MSH); an Error naming the file otherwise.
MeshFormat mesh_format_from_extension(const std::filesystem::path& path);
// The file extension of a format, with the dot.
std::string mesh_format_extension(MeshFormat format);
std::string mesh_format_name(MeshFormat format);

struct MeshData {
  int dim = 2;  // 2: mesh2 is filled; 3: mesh3 is filled
  Mesh2 mesh2;
  Mesh3 mesh3;
  MeshFields fields;
};

// Writes `mesh` with `fields` in `format` (default: from the extension). For SU2, fields are
// dropped (the format has none).
void write_mesh(const std::filesystem::path& path, const Mesh2& mesh, const MeshFields& fields = {},
                std::optional<MeshFormat> format = std::nullopt);
void write_mesh(const std::filesystem::path& path, const Mesh3& mesh, const MeshFields& fields = {},
                std::optional<MeshFormat> format = std::nullopt);
void write_mesh(const std::filesystem::path& path, const MeshData& data,
                std::optional<MeshFormat> format = std::nullopt);

// Reads a 2D or 3D mesh (by extension), with markers and whatever fields the format carries.
MeshData read_mesh(const std::filesystem::path& path);

// The formats of a list of names (parse_mesh_format), each once; an Error if two of them would write
// files with the same extension (msh and msh-binary, say), naming both.
std::vector<MeshFormat> parse_mesh_formats(const std::vector<std::string>& names);

// Writes DIR/STEM.<extension> for every format of `formats` (VTU with `fields`); returns the paths.
std::vector<std::filesystem::path> write_mesh_files(const std::filesystem::path& dir, const std::string& stem,
                                                    const Mesh2& mesh, const MeshFields& fields,
                                                    const std::vector<MeshFormat>& formats);
std::vector<std::filesystem::path> write_mesh_files(const std::filesystem::path& dir, const std::string& stem,
                                                    const Mesh3& mesh, const MeshFields& fields,
                                                    const std::vector<MeshFormat>& formats);

// read_mesh(in) then write_mesh(out, ..., format); markers and (where both formats carry them)
// fields are kept.
void convert_mesh(const std::filesystem::path& in, const std::filesystem::path& out,
                  std::optional<MeshFormat> format = std::nullopt);

}  // namespace rebay
