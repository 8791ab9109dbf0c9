// Gmsh MSH 4.1 output (ASCII by default, binary on request), as Gmsh, meshio and gmshToFoam read it.
//
// Each boundary marker becomes a physical group of dimension 1 (2D) or 2 (3D) named after the
// marker, with tag marker + 1, holding one model entity (a curve or surface) with the marker's
// edges (faces); the domain is a physical group of dimension 2 (3) named options.domain_name, tag
// number-of-markers + 1. Sections: $MeshFormat, $PhysicalNames, $Entities, $Nodes (all nodes in the
// domain entity), $Elements (2-node lines / 3-node triangles / 4-node tetrahedra), then one
// $NodeData per point field and one $ElementData per cell field (on the domain elements). Gmsh
// views have 1, 3 or 9 components: 2 components are written as 3, 4 to 8 as 9, padded with zeros;
// integer fields are written as reals. Written through atomic_file; ASCII numbers round-trip exactly.
// On request MSH 2.2 ASCII instead: the same physical groups (as element tags), nodes and views.
#pragma once

#include <filesystem>
#include <string>

#include "mesh/mesh2.hpp"
#include "mesh/mesh3.hpp"
#include "mesh/mesh_fields.hpp"

namespace rebay {

struct GmshWriteOptions {
  bool binary = false;
  std::string domain_name = "domain";
  bool version22 = false;  // MSH 2.2 ASCII (for older readers such as some gmshToFoam versions)
};

void write_gmsh(const std::filesystem::path& path, const Mesh2& mesh, const MeshFields& fields = {},
                const GmshWriteOptions& options = {});
void write_gmsh(const std::filesystem::path& path, const Mesh3& mesh, const MeshFields& fields = {},
                const GmshWriteOptions& options = {});

}  // namespace rebay
