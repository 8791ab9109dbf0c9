// The 3D meshing pipeline (paper section 7.4 and beyond the cube): the domain's surface (a box whose
// faces rebay's 2D mesher meshes, or a closed triangulated surface) with holes (closed triangulated
// surfaces strictly inside), the boundary tetrahedralisation with surface recovery, the 3D generator
// (method 2 or 1), sliver removal, and the compact Mesh3.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh3.hpp"
#include "tet/box_surface.hpp"
#include "tet/mesher3.hpp"
#include "tet/sliver_removal.hpp"

namespace rebay {

struct BoxGeometry {
  Vec3 lower, upper;
  std::array<std::string, 6> markers{"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
};

struct TetDomain {
  std::optional<BoxGeometry> box;  // the outer boundary as a box ...
  SurfaceMesh outer;               // ... or as a closed surface (used when box is empty)
  std::vector<SurfaceMesh> holes;  // closed surfaces inside; their orientation is fixed up here
};

struct TetMeshOptions {
  MesherOptions surface;   // the 2D mesher on the box faces
  TetMesherOptions volume;
  bool remove_slivers = true;
  SliverOptions slivers;
};

struct TetMeshResult {
  VolumeMesh volume;
  Mesh3 mesh;
  TetMesherStats stats;
  SliverStats sliver_stats;
  Index surface_triangles = 0;
  double seconds_surface = 0, seconds_boundary = 0, seconds_volume = 0, seconds_slivers = 0;
  double seconds = 0;  // all of it
};

TetMeshResult mesh_tet_domain(const TetDomain& domain, const SizeField& size, const TetMeshOptions& options);

// The surface of the domain as one SurfaceMesh with the convention of surface_mesh.hpp: the outer
// boundary facing out, holes facing into the hole (reoriented if needed), every part closed, holes
// strictly inside the outer boundary's bounding box.
SurfaceMesh domain_surface(const TetDomain& domain, const SizeField& size, const MesherOptions& surface_options,
                           double* seconds = nullptr);

}  // namespace rebay
