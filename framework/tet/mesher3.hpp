// Rebay's generators in 3D (paper section 7.4: "a straightforward generalization of the second
// method") on a boundary tetrahedralisation (tet/boundary_tetrahedralisation.hpp).
//
//   method 1  Voronoi vertex: insert the circumcentre of the interior tetrahedron with the largest
//             alpha = rho / f(circumcentre); stop when every alpha < 1 (section 5).
//   method 2  Voronoi segment (the default): accepted / active / waiting tetrahedra; the active one
//             with the largest (relative) circumradius gets a point on the Voronoi segment dual to
//             its smallest face shared with an accepted or exterior neighbour, placed so that the
//             tetrahedron on that face has the prescribed circumradius (section 6 in 3D; the
//             derivation is in mesher3.cpp).
// f is the prescribed circumradius: f = h sqrt(6) / 4 (the regular tetrahedron of edge h).
#pragma once

#include <cstdint>
#include <functional>

#include "mesh/mesh3.hpp"
#include "rebay/mesher.hpp"  // MeshMethod, BoundaryProtection, FrontOrder
#include "size/size_field.hpp"
#include "tet/boundary_tetrahedralisation.hpp"

namespace rebay {

struct TetMesherOptions {
  MeshMethod method = MeshMethod::kVoronoiSegment;
  BoundaryProtection protection = BoundaryProtection::kConstrainedCavity;
  FrontOrder front_order = FrontOrder::kRelativeCircumradius;
  // Section 6.3: a new tetrahedron is accepted when rho_i / f(M_i) < delta, M_i the centroid of the
  // face opposite the new point (NOTES.md's reading of the transcription).
  double delta = 1.3;
  // Refuse a new point closer than this fraction of the local h to a vertex of its cavity (0 = off).
  // The paper has no such rule; it keeps Delaunay refinement from making short edges near the front.
  double min_vertex_distance = 0.5;
  // The front's order: keys (relative circumradii, or alpha for method 1) equal up to this ratio count
  // as equal, and among them the most recent comes first (locality: the front then advances like a
  // wave instead of jumping across the domain, which keeps the memory traffic down; measured on the
  // 10^6 cube: 30% less time per tetrahedron, sigma >= 0.95 down from 16.8% to 13.9%). 1 = exact keys.
  double front_bucket = 1.3;
  std::int64_t max_points = 0;  // 0 = no limit
  std::function<void(std::int64_t points)> progress;
};

struct TetMesherStats {
  std::int64_t inserted = 0;
  std::int64_t rejected = 0;         // candidates refused (protection, distance, outside)
  std::int64_t fallback_vertex = 0;  // method 2 points placed at the Voronoi vertex instead
  double seconds = 0;
};

// Runs the chosen generator on vm in place (interior points only; the surface is protected).
TetMesherStats generate_volume(VolumeMesh& vm, const SizeField& size, const TetMesherOptions& options);

// The interior tetrahedra as a compact Mesh3 (vertices renumbered in order of first use; the surface
// triangles as boundary faces with their markers). `old2new`, if given, receives the renumbering.
Mesh3 to_mesh3(const VolumeMesh& vm, std::vector<Index>* old2new = nullptr);

}  // namespace rebay
