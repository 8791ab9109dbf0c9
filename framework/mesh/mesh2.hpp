// Mesh2: the compact, solver-ready 2D mesh that leaves the mesher.
//
// It is what the flow solver, the writers (VTU, SU2, Gmsh) and the readers exchange: no ghosts, no
// dead slots, boundary edges with their marker. Triangles are CCW. A boundary edge (a, b) has the
// domain on its left (so the outer boundary runs CCW and holes run CW).
#pragma once

#include <string>
#include <vector>

#include "core/types.hpp"

namespace rebay {

struct Mesh2 {
  std::vector<Vec2> points;
  std::vector<Index> tri2vert;         // 3 per triangle, CCW
  std::vector<Index> bedge2vert;       // 2 per boundary edge, domain on the left
  std::vector<Index> bedge2marker;     // per boundary edge: index into marker_names
  std::vector<std::string> marker_names;

  Index num_points() const { return static_cast<Index>(points.size()); }
  Index num_triangles() const { return static_cast<Index>(tri2vert.size() / 3); }
  Index num_boundary_edges() const { return static_cast<Index>(bedge2vert.size() / 2); }

  // Point data for writers: marker of a boundary point (the first edge touching it), -1 inside.
  std::vector<Index> point_markers() const;
};

}  // namespace rebay
