// VTU output (VTK XML unstructured grid, written by VTK's vtkXMLUnstructuredGridWriter): the mesh and
// its named point and cell arrays, opened by ParaView and VTK's readers.
//
// The main file holds only the domain cells (triangles of a Mesh2, tetrahedra of a Mesh3), so that
// cell arrays line up with the cells. Besides the caller's fields it carries
//   point data  boundary_marker   (int) Mesh2/Mesh3::point_markers(): marker index, -1 inside;
//   field data  marker_names      (string array) the marker names, indexed by marker;
//               boundary_edge2vert / boundary_edge2marker (2D)  or
//               boundary_face2vert / boundary_face2marker (3D)   the exact boundary with markers,
// so read_vtu() gets the markers back exactly. write_boundary_vtu() writes the boundary itself as
// line (triangle) cells with a cell array `marker`, for viewing.
// Data are binary, appended and zlib-compressed by default. Written through atomic_file.
#pragma once

#include <filesystem>

#include "mesh/mesh2.hpp"
#include "mesh/mesh3.hpp"
#include "mesh/mesh_fields.hpp"

namespace rebay {

struct VtuOptions {
  bool compress = true;  // zlib
  bool ascii = false;    // ASCII data instead of binary appended (for debugging only)
};

void write_vtu(const std::filesystem::path& path, const Mesh2& mesh, const MeshFields& fields = {},
               const VtuOptions& options = {});
void write_vtu(const std::filesystem::path& path, const Mesh3& mesh, const MeshFields& fields = {},
               const VtuOptions& options = {});

// The boundary edges (faces) as cells, with cell array `marker` and field data `marker_names`.
void write_boundary_vtu(const std::filesystem::path& path, const Mesh2& mesh,
                        const VtuOptions& options = {});
void write_boundary_vtu(const std::filesystem::path& path, const Mesh3& mesh,
                        const VtuOptions& options = {});

}  // namespace rebay
