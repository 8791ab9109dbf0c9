// `rebay mesh CASE_DIR` for a case with [case] dimension = 3: the tetrahedral mesher (framework/tet).
//
// The [geometry] keys of a 3D case (cases/README.md documents them):
//   type     = "box" | "surface"                  the outer boundary
//   lower    = [x, y, z], upper = [x, y, z]         box: its corners
//   markers  = ["xmin", "xmax", "ymin", "ymax", "zmin", "zmax"]   box: 1 marker or one per face
//   file     = "outer.off", marker = "wall"         surface: a closed triangulated surface (OFF)
//   holes    = [{type = "surface", file = "sphere.off", marker = "sphere"}, ...]
//              closed triangulated surfaces strictly inside the outer boundary
// [size] is any size-field provider (size3: uniform and formula know z; others are constant in z);
// gradation is 2D only and refused. [mesher]: method, delta, protection, front_order and max_points
// drive the volume generator; smoothing / smoothing_passes both the 2D meshes of the box faces and
// the smart Laplacian passes of the tetrahedra (framework/tet/sliver_removal.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "config/case_config.hpp"
#include "tet/tet_domain.hpp"

namespace rebay::app {

struct Mesh3dRequest {
  std::filesystem::path out_dir;     // empty: the case's output directory
  double uniform_size = 0;           // > 0: replace [size] by a uniform h
  double max_cells = 5e7;            // refuse size fields that predict more tetrahedra
  std::vector<std::string> formats;  // empty: the case's output.formats
};

// The 3D [geometry] section as a TetDomain; errors name the file, line and key.
TetDomain read_tet_geometry(const ParamTable& geometry, const std::filesystem::path& base_dir);

// Meshes the case, checks the result (validate() and surface conformity), writes mesh.vtu (and the
// other formats), quality.json, and prints a summary. Returns the exit code.
int mesh_case_3d(const CaseConfig& config, const Mesh3dRequest& request);

}  // namespace rebay::app
