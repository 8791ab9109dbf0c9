// Mesh3: the compact, solver-ready 3D mesh (the counterpart of Mesh2), exchanged with the writers
// (VTU, SU2, Gmsh) and readers until the 3D mesher exists.
//
// Tetrahedra are positively oriented (orient3d(v0, v1, v2, v3) > 0). A boundary face (a, b, c) is
// counter-clockwise seen from outside the domain (its normal points out).
#pragma once

#include <string>
#include <vector>

#include "core/types.hpp"

namespace rebay {

struct Mesh3 {
  std::vector<Vec3> points;
  std::vector<Index> tet2vert;         // 4 per tetrahedron
  std::vector<Index> bface2vert;       // 3 per boundary triangle, normal pointing out of the domain
  std::vector<Index> bface2marker;     // per boundary face: index into marker_names
  std::vector<std::string> marker_names;

  Index num_points() const { return static_cast<Index>(points.size()); }
  Index num_tets() const { return static_cast<Index>(tet2vert.size() / 4); }
  Index num_boundary_faces() const { return static_cast<Index>(bface2vert.size() / 3); }

  // Point data for writers: marker of a boundary point (the first face touching it), -1 inside.
  std::vector<Index> point_markers() const;
};

}  // namespace rebay
