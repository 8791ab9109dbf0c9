// DualMesh: the median-dual metrics of a triangulation, built once per mesh.
//
// The Euler solver is vertex-centred and edge-based (as SU2): the control volume of vertex i is its
// median-dual cell, bounded by the segments joining edge midpoints to triangle centroids. For each
// mesh edge (i, j), i < j, the dual face between the two cells is summarised by its integrated
// normal n_ij (length = face length, pointing from i towards j). Each boundary edge (a, b) is split
// at its midpoint into two boundary faces, one per end vertex, with the integrated outward normal of
// its half. For every vertex, sum_j +-n_ij + sum of boundary normals = 0 (closed cells) up to
// round-off, and the dual areas add up to the mesh area exactly as each triangle gives a third of
// its area to each of its vertices.
#pragma once

#include <vector>

#include "core/types.hpp"
#include "mesh/mesh2.hpp"

namespace rebay::euler2d {

struct DualMesh {
  Index num_vertices = 0;

  // Edges: sorted by (first, second) vertex, first < second.
  std::vector<Index> edge2vert;  // 2 per edge
  std::vector<Vec2> edge_normal;  // integrated dual-face normal, from edge2vert[2e] to [2e+1]

  std::vector<double> dual_area;  // per vertex

  // Per vertex, its incident edges in increasing edge order (CSR).
  std::vector<Index> vert2edge_offset;  // num_vertices + 1
  std::vector<Index> vert2edge;

  // Boundary faces: two per boundary edge of the Mesh2 (bface 2k and 2k+1 belong to edge k, at its
  // first and second vertex).
  std::vector<Index> bface2vert;
  std::vector<Vec2> bface_normal;  // integrated, outward from the domain
  std::vector<Index> bface2marker;
  // Per vertex, its boundary faces in increasing order (CSR).
  std::vector<Index> vert2bface_offset;  // num_vertices + 1
  std::vector<Index> vert2bface;

  Index num_edges() const { return static_cast<Index>(edge2vert.size() / 2); }
  Index num_bfaces() const { return static_cast<Index>(bface2vert.size()); }
  // The other end of edge e seen from vertex v.
  Index other(Index e, Index v) const {
    return edge2vert[2 * e] == v ? edge2vert[2 * e + 1] : edge2vert[2 * e];
  }
};

// The vertex adjacency of a dual mesh in CSR: the edge neighbours of v are
// adj[offset[v] .. offset[v+1]), in the order of v's incident edges (vert2edge).
struct VertexAdjacency {
  std::vector<Index> offset;  // num_vertices + 1
  std::vector<Index> adj;
};
VertexAdjacency vertex_adjacency(const DualMesh& dual);

// Builds the dual metrics and checks the mesh the solver relies on: triangles counter-clockwise and
// non-degenerate (exact orient2d), each edge in at most two triangles, the boundary edges exactly the
// edges with one triangle, with the domain on their left, and valid marker indices. Throws
// rebay::Error naming the triangle or edge and its position.
DualMesh build_dual_mesh(const Mesh2& mesh);

}  // namespace rebay::euler2d
