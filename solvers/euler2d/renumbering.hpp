// Vertex renumbering for the solver's memory locality: reverse Cuthill-McKee (RCM) on the edge graph
// of the mesh. The mesher numbers points in insertion order, which scatters the neighbours of a vertex
// over the arrays; RCM gives the edge loops, the gathers and the block ILU(0) of the implicit scheme
// (whose fill pattern and elimination order follow the numbering) neighbours that are close in memory
// and a small matrix bandwidth. Deterministic: ties broken by vertex id.
#pragma once

#include <vector>

#include "core/types.hpp"
#include "mesh/mesh2.hpp"

namespace rebay::euler2d {

// new2old[k] = the vertex of `mesh` that becomes vertex k. Starts from a pseudo-peripheral vertex
// (of every connected component), visits neighbours by increasing degree, then reverses.
std::vector<Index> reverse_cuthill_mckee(const Mesh2& mesh);

// The same mesh with vertex k = mesh vertex new2old[k]; triangles and boundary edges keep their
// order and orientation.
Mesh2 renumber_vertices(const Mesh2& mesh, const std::vector<Index>& new2old);

// An ordering of a graph (CSR: neighbours of v in adj[offset[v] .. offset[v+1])) for a block ILU(0)
// that factors and sweeps on two threads: reverse Cuthill-McKee, then split by one level set of the
// breadth-first search (levels touch only their neighbours) into domain A = [0, a_end), domain B =
// [a_end, b_end) and their separator [b_end, n). No edge joins A and B, so ILU(0) in this order
// treats A and B independently and only the separator rows see both. Each part keeps its RCM order;
// the split balances the two domains. The order does not depend on any thread count.
struct DomainOrdering {
  std::vector<Index> new2old;
  Index a_end = 0, b_end = 0;
};
DomainOrdering two_domain_ordering(const std::vector<Index>& offset, const std::vector<Index>& adj);

// Matrix bandwidth of the vertex graph: max |a - b| over the edges (for checks and the benchmark).
Index vertex_bandwidth(const Mesh2& mesh);

}  // namespace rebay::euler2d
