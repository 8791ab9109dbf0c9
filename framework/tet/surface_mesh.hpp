// The surface of a 3D domain as a triangle mesh: what the tetrahedral mesher starts from (paper
// section 7.4: "a boundary tetrahedronization obtained by connecting a surface distribution of
// boundary points").
//
// Convention: a triangle (a, b, c) is counter-clockwise seen from OUTSIDE the domain (its normal
// (b - a) x (c - a) points out of the domain), as Mesh3's boundary faces. So the outer boundary's
// triangles face away from the domain and a hole's triangles face into the hole.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace rebay {

struct SurfaceMesh {
  std::vector<Vec3> points;
  std::vector<Index> tri2vert;    // 3 per triangle, normal out of the domain
  std::vector<Index> tri2marker;  // index into marker_names
  std::vector<std::string> marker_names;

  Index num_points() const { return static_cast<Index>(points.size()); }
  Index num_triangles() const { return static_cast<Index>(tri2vert.size() / 3); }
  // The id of `name` in marker_names, added if absent.
  Index marker_id(const std::string& name);
};

// Reads an OFF file (Geomview; "OFF" header, counts, vertices, faces with 3 or more vertices, which
// are fanned into triangles). Every triangle gets `marker`. Errors name the file and line.
SurfaceMesh read_off(const std::filesystem::path& path, const std::string& marker);
// Writes `surface` as OFF (17 significant digits) through a temporary file and a rename.
void write_off(const std::filesystem::path& path, const SurfaceMesh& surface);

// Appends `part` to `into` (points and triangles renumbered, markers merged by name); with
// `flip`, the part's triangles are reversed.
void append_surface(SurfaceMesh& into, const SurfaceMesh& part, bool flip);

// 6 x the volume enclosed by the triangles (positive when they face outwards of what they enclose).
double enclosed_volume6(const SurfaceMesh& surface);

// Checks that the surface is a closed, consistently oriented 2-manifold without repeated points:
// every directed edge appears once and its reverse once. Throws rebay::Error naming `what` and a
// place otherwise.
void check_closed_surface(const SurfaceMesh& surface, const std::string& what);

// A triangulated sphere: the icosahedron with each face split into n x n triangles, projected onto
// the sphere (n >= 1). Normals point outwards (away from the centre).
SurfaceMesh make_icosphere(const Vec3& centre, double radius, int n, const std::string& marker);

}  // namespace rebay
