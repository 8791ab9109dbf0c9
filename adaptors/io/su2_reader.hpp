// SU2 native mesh input (.su2); the format is described in io/su2_writer.hpp.
//
// Accepts 0-based indices with or without the trailing index column, an NPOIN line with a second
// count, '%' comments, and ignores other "KEY= value" lines (FFD boxes). Triangles (2D) and
// tetrahedra (3D) with line / triangle markers; quadrilaterals and other element types, a count
// that does not match the lines that follow, an index out of range or a truncated file are an Error
// naming the file and the line. The result follows the Mesh2 / Mesh3 orientation conventions.
#pragma once

#include <filesystem>

#include "mesh/mesh2.hpp"
#include "mesh/mesh3.hpp"

namespace rebay {

struct Su2Mesh {
  int dim = 2;  // 2: mesh2 is filled; 3: mesh3 is filled
  Mesh2 mesh2;
  Mesh3 mesh3;
};

Su2Mesh read_su2(const std::filesystem::path& path);

}  // namespace rebay
