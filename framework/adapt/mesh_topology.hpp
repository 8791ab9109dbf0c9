// Nodal topology and measures of a Mesh2 that the estimators and the solution transfer need: the
// vertex graph (edges of the triangulation), lumped (median-dual) vertex areas, boundary vertices
// and the mean edge length around each vertex (the current local size).
#pragma once

#include <span>
#include <vector>

#include "core/types.hpp"
#include "mesh/mesh2.hpp"

namespace rebay {

// Compressed adjacency: the neighbours of vertex v are neighbours[offsets[v] .. offsets[v + 1]),
// sorted by index. Isolated vertices have none.
struct VertexGraph {
  std::vector<Index> offsets;
  std::vector<Index> neighbours;

  std::span<const Index> of(Index v) const {
    return {neighbours.data() + offsets[v], static_cast<std::size_t>(offsets[v + 1] - offsets[v])};
  }
};

VertexGraph vertex_graph(const Mesh2& mesh);

// A third of the area of every incident triangle (the median-dual area); sums to the mesh area.
std::vector<double> lumped_areas(const Mesh2& mesh);

// 1 for the vertices of boundary edges.
std::vector<char> boundary_vertices(const Mesh2& mesh);

// The mean length of the edges at each vertex (0 for an isolated vertex).
std::vector<double> mean_edge_lengths(const Mesh2& mesh, const VertexGraph& graph);

// The area of triangle t (positive for CCW).
double triangle_area(const Mesh2& mesh, Index t);

}  // namespace rebay
