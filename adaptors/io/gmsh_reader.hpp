// Gmsh .msh input: MSH 2.2 (ASCII and binary) and 4.1 (ASCII and binary).
//
// read_gmsh() gives the file's content in rebay's terms (nodes, 2-node lines, 3-node triangles,
// 4-node tetrahedra with their physical groups, the physical names, $NodeData / $ElementData views);
// the functions below turn it into
//   * a boundary (geometry input): the 1D elements as closed curves, each edge with the marker of its
//     physical curve (gmsh -1 on a .geo with Physical Curve("wall") = {...});
//   * a Mesh2 / Mesh3 with boundary markers and the views as fields (a background mesh with a size
//     view, or a mesh to convert).
// Point elements are ignored. Bad input is an Error naming the file and the line (or, in a binary
// section, the byte offset): unknown or unsupported element types (quadrangles, second order), counts
// that do not match the data, nodes that do not exist, a truncated file, a version other than 2.x/4.1,
// and, where a boundary is asked for, a file without 1D elements.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "mesh/mesh2.hpp"
#include "mesh/mesh3.hpp"
#include "mesh/mesh_fields.hpp"

namespace rebay {

struct GmshElements {
  std::vector<Index> elem2vert;           // node indices (into GmshMesh::nodes)
  std::vector<int> elem2physical;         // physical tag, 0 if none
  std::vector<int> elem2entity;           // elementary entity tag
  std::vector<std::int64_t> elem2tag;     // element tag in the file
  std::size_t size(int per) const { return elem2vert.size() / static_cast<std::size_t>(per); }
};

struct GmshPhysicalName {
  int dim = 0;
  int tag = 0;
  std::string name;
};

struct GmshView {
  std::string name;
  bool on_nodes = true;                  // $NodeData; false: $ElementData
  int components = 1;
  std::vector<std::int64_t> tags;        // node or element tags
  std::vector<double> values;            // components per tag
};

struct GmshMesh {
  std::filesystem::path path;
  double version = 0.0;
  bool binary = false;
  std::vector<Vec3> nodes;
  std::vector<std::int64_t> node_tags;   // the file's tag of each node
  GmshElements lines, triangles, tets;   // 2-node lines, 3-node triangles, 4-node tetrahedra
  std::vector<GmshPhysicalName> physical_names;
  std::vector<GmshView> views;           // the last time step of each view, in file order
  int elements_line = 0;                 // line of $Elements, for messages

  // The name of physical group (dim, tag); for tag 0 (no group) "<kind>_<entity>", else
  // "physical_<tag>" when the file gives no name.
  std::string marker_name(int dim, int physical, int entity) const;
};

GmshMesh read_gmsh(const std::filesystem::path& path);

// Closed boundary curves from the 1D elements. Points are those on the curves (z must be 0);
// loop k runs through loop2vert[k] (closed: its last point connects to its first) following the
// file's chain of edges, loop_edge2marker[k][i] is the marker of edge (v[i], v[i+1]). The
// orientation is the file's; the PSLG builder orients loops for the mesher.
struct BoundaryCurves2 {
  std::vector<Vec2> points;
  std::vector<std::vector<Index>> loop2vert;
  std::vector<std::vector<Index>> loop_edge2marker;
  std::vector<std::string> marker_names;
  Index num_edges() const {
    Index n = 0;
    for (const auto& l : loop2vert) n += static_cast<Index>(l.size());
    return n;
  }
};

BoundaryCurves2 gmsh_boundary_curves(const GmshMesh& msh);
BoundaryCurves2 read_gmsh_boundary(const std::filesystem::path& path);

// A 2D (3D) mesh from the triangles (tetrahedra); boundary edges (faces) from the lines (triangles)
// with their physical names as markers (derived from the cells, marker "boundary", if the file has
// none). Nodes not used by a cell are dropped. Views become point / cell fields if `fields` is given.
Mesh2 gmsh_to_mesh2(const GmshMesh& msh, MeshFields* fields = nullptr);
Mesh3 gmsh_to_mesh3(const GmshMesh& msh, MeshFields* fields = nullptr);

}  // namespace rebay
