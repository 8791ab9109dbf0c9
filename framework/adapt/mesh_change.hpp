// What changed between two meshes of the adaptive loop, by exact vertex positions: which points of
// the new mesh were kept (a point of the old mesh at the same place) or added, which points of the
// old mesh were removed, and the kept fraction (the locality figure of issue 6): the triangles of
// the new mesh whose three vertices are at the positions of the three vertices of one old triangle,
// over the new mesh's triangles. Works for any pair of meshes (local re-insertion or regeneration).
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh2.hpp"

namespace rebay {

struct MeshChange {
  std::vector<std::uint8_t> new_status;   // per point of the new mesh: 0 kept, 1 added
  std::vector<std::uint8_t> old_removed;  // per point of the old mesh: 1 if the new mesh lacks it
  std::int64_t kept = 0, added = 0, removed = 0;
  double kept_triangle_fraction = 0.0;    // new triangles carried over unchanged / new triangles
};

MeshChange compare_meshes(const Mesh2& old_mesh, const Mesh2& new_mesh);

}  // namespace rebay
