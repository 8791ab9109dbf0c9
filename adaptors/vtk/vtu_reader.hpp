// VTU input (VTK's vtkXMLUnstructuredGridReader): any .vtu with triangles (a 2D mesh, points in the
// plane z = 0) or tetrahedra (a 3D mesh), with its point and cell arrays.
//
// Markers: a file written by write_vtu() gives back its exact boundary and marker names (field data).
// For any other file the boundary is derived from the cells (edges or faces used once), with markers
// from a `boundary_marker` point array if present, else one marker "boundary". Line cells in a 2D
// file (triangles in a 3D file) are taken as boundary edges (faces) with marker 0; vertex cells are
// ignored; other cell types are an Error. Cell arrays are kept for the domain cells only.
// Real arrays are read as double, integer arrays as int32; `boundary_marker` is not returned (it is
// derived from the mesh).
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

#include "mesh/mesh2.hpp"
#include "mesh/mesh3.hpp"
#include "mesh/mesh_fields.hpp"

namespace rebay {

struct VtuMesh {
  int dim = 2;  // 2: mesh2 is filled; 3: mesh3 is filled
  Mesh2 mesh2;
  Mesh3 mesh3;
  MeshFields fields;
};

VtuMesh read_vtu(const std::filesystem::path& path);

// A background mesh: a 2D VTU and one scalar point array (default "h"). A missing array is an Error
// naming the file and the array and listing the arrays present.
struct VtuPointScalar {
  Mesh2 mesh;
  std::vector<double> values;  // one per point
};
VtuPointScalar read_vtu_point_scalar(const std::filesystem::path& path, std::string_view name = "h");

}  // namespace rebay
