// Gradation of a nodal size on a mesh: the largest h_g <= h with |h_g(x) - h_g(y)| <= g |x - y| for
// the piecewise-linear interpolant (exactly: every triangle's gradient has norm <= g). The estimated
// size fields are graded this way before the registry sees them, so the registry's gradation modifier
// (size/gradation.hpp, which samples a field on a quadtree) finds the bound already met and is free.
//
// Method: Dijkstra-like propagation h_i = min(h_i, h_j + g_e |x_i - x_j|) along the mesh edges (exact
// for the graph metric), with g_e = g first; an edge bound allows a triangle gradient up to about
// 2 g / sqrt(3) (more on poor triangles), so while the largest triangle gradient L exceeds g the
// propagation is redone from the input with g_e scaled by g / L.
#pragma once

#include <span>
#include <vector>

#include "adapt/mesh_topology.hpp"

namespace rebay {

// Returns the graded sizes; g <= 0 returns h unchanged.
std::vector<double> grade_nodal_sizes(const Mesh2& mesh, const VertexGraph& graph, std::span<const double> h,
                                      double g);

// The largest norm of the gradient of the P1 interpolant of h over the triangles.
double max_triangle_gradient(const Mesh2& mesh, std::span<const double> h);

}  // namespace rebay
