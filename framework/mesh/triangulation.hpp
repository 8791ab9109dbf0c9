// The 2D triangulation: flat arrays with int32 indices.
//
// THE CONVENTION (written once; every file relies on it)
//   * Triangle t has vertices tri2vert[3t + 0..2], in counter-clockwise order.
//   * Edge k of triangle t is the edge opposite vertex k: (v[k+1], v[k+2]), indices mod 3.
//     tri2tri[3t + k] is the neighbour across edge k.
//   * The convex hull is closed by *ghost* triangles that use the infinite vertex kInfinite, always
//     in slot 2: a ghost (a, b, kInfinite) lies on the outer side of hull edge a->b, so the real
//     triangle across its edge 2 has that edge as b->a. With ghosts every triangle has three
//     neighbours; kNone appears in tri2tri only in a dead (free) slot.
//   * A dead slot has tri2vert[3t] == kNone and is on the free list; num_triangles() counts slots.
//   * tri2flags (optional, one byte per triangle) carries per-edge constraint bits (bit k: edge k is a
//     constrained, i.e. boundary, edge that Bowyer-Watson must not cross) and kExteriorFlag for
//     triangles outside the meshed domain (paper section 4). It is empty for plain Delaunay work.
//   * vert2tri (optional, built on demand) gives one live triangle incident to each vertex.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace rebay {

inline constexpr Index kInfinite = -2;  // the infinite vertex of ghost triangles

inline constexpr int next3(int k) { return k == 2 ? 0 : k + 1; }
inline constexpr int prev3(int k) { return k == 0 ? 2 : k - 1; }

inline constexpr std::uint8_t kConstrainedEdgeFlag[3] = {1u, 2u, 4u};
inline constexpr std::uint8_t kConstrainedEdgesMask = 7u;
inline constexpr std::uint8_t kExteriorFlag = 8u;

class Triangulation {
 public:
  std::vector<Vec2> points;          // vertex coordinates
  std::vector<Index> tri2vert;       // 3 per triangle slot, CCW; kInfinite in slot 2 of ghosts
  std::vector<Index> tri2tri;        // 3 per triangle slot; neighbour k opposite vertex k
  std::vector<std::uint8_t> tri2flags;  // optional; see the convention above
  std::vector<Index> vert2tri;       // optional; see build_vert2tri()
  std::vector<Index> free_tris;      // dead slots available for reuse

  Index num_vertices() const { return static_cast<Index>(points.size()); }
  Index num_triangles() const { return static_cast<Index>(tri2vert.size() / 3); }  // slots

  Index vertex(Index t, int k) const { return tri2vert[3 * t + k]; }
  Index neighbour(Index t, int k) const { return tri2tri[3 * t + k]; }
  bool is_dead(Index t) const { return tri2vert[3 * t] == kNone; }
  bool is_ghost(Index t) const { return tri2vert[3 * t + 2] == kInfinite; }
  bool is_real(Index t) const { return !is_dead(t) && !is_ghost(t); }
  bool has_flags() const { return !tri2flags.empty(); }
  bool is_exterior(Index t) const { return has_flags() && (tri2flags[t] & kExteriorFlag); }
  bool is_constrained(Index t, int k) const {
    return has_flags() && (tri2flags[t] & kConstrainedEdgeFlag[k]);
  }

  // Slot (0..2) of vertex v in triangle t, or -1.
  int slot_of_vertex(Index t, Index v) const {
    const Index* tv = &tri2vert[3 * t];
    return tv[0] == v ? 0 : tv[1] == v ? 1 : tv[2] == v ? 2 : -1;
  }
  // Slot (0..2) of t's edge that faces neighbour n, or -1.
  int slot_of_neighbour(Index t, Index n) const {
    const Index* tn = &tri2tri[3 * t];
    return tn[0] == n ? 0 : tn[1] == n ? 1 : tn[2] == n ? 2 : -1;
  }

  // Takes a slot from the free list or appends one; the slot's contents are undefined.
  Index allocate_triangle();
  // Marks t dead and puts it on the free list.
  void free_triangle(Index t);
  // Sets vertices and neighbours of slot t in one go.
  void set_triangle(Index t, Index v0, Index v1, Index v2, Index n0, Index n1, Index n2) {
    Index* tv = &tri2vert[3 * t];
    Index* tn = &tri2tri[3 * t];
    tv[0] = v0, tv[1] = v1, tv[2] = v2;
    tn[0] = n0, tn[1] = n1, tn[2] = n2;
  }

  Index num_real_triangles() const;
  void enable_flags();        // allocates tri2flags (all zero) if absent
  void build_vert2tri();      // one live real triangle per vertex where there is one, else ghost
  // Live real triangles (no ghosts), compacted: 3 vertex ids each. Optionally skips exterior ones.
  std::vector<Index> real_triangles(bool skip_exterior = false) const;
};

struct ValidateOptions {
  bool check_delaunay = false;      // every edge locally Delaunay by the exact incircle predicate
  bool constrained_ok = true;       // with check_delaunay: constrained edges are exempt
};

// Checks every invariant of the convention: live slots have valid vertex ids, real triangles are
// strictly CCW (exact orient2d), ghosts have kInfinite in slot 2, adjacency is symmetric and
// neighbours share the edge with opposite orientation, free slots are dead, and optionally the
// empty-circumcircle property. Returns an empty string when valid, else the first violation found.
std::string validate(const Triangulation& tri, const ValidateOptions& options = {});

}  // namespace rebay
