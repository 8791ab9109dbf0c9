// The surface of a box [lower, upper] meshed face by face with rebay's 2D mesher (paper section 7.4:
// "a surface distribution of boundary points constructed by means of the two-dimensional method").
//
// Each of the 12 edges is discretised once by the 3D size field (equal steps of the integral of
// ds / h), and each face is meshed in its own plane as a polygon whose vertices are exactly those
// edge points, with the size field restricted to the face. So faces match along shared edges by
// construction: the same points, and the 2D mesher keeps boundary points and never splits an edge
// of a convex polygon. The face mesh is checked to keep its boundary (an error otherwise).
#pragma once

#include <array>
#include <string>

#include "rebay/mesher.hpp"
#include "tet/surface_mesh.hpp"

namespace rebay {

struct BoxSurfaceStats {
  double seconds = 0;
  Index face_triangles = 0;
};

// Markers in the order xmin, xmax, ymin, ymax, zmin, zmax. Triangles face out of the box.
SurfaceMesh mesh_box_surface(const Vec3& lower, const Vec3& upper, const SizeField& size,
                             const MesherOptions& options_2d, const std::array<std::string, 6>& markers,
                             BoxSurfaceStats* stats = nullptr);

}  // namespace rebay
