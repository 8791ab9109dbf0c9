// The 3D triangulation (tetrahedralisation): flat arrays with int32 indices, the counterpart of
// mesh/triangulation.hpp.
//
// THE CONVENTION (written once; every file under tet/ relies on it)
//   * Tetrahedron t has vertices tet2vert[4t + 0..3], positively oriented:
//     orient3d(v0, v1, v2, v3) > 0 (v3 sees v0, v1, v2 counter-clockwise).
//   * Face k of t is the face opposite vertex k; tet2tet[4t + k] is the neighbour across it.
//     kTetFace[k] lists its three vertex slots in the order that is counter-clockwise seen from
//     OUTSIDE t (normal pointing away from v_k): orient3d(face k, v_k) < 0, and a point p is
//     strictly beyond face k iff orient3d(face k, p) > 0. Replacing v_k by any point on v_k's side
//     of face k keeps the tetrahedron positive (Bowyer-Watson's star uses this).
//   * The convex hull is closed by *ghost* tetrahedra that use the infinite vertex kInfinite, always
//     in slot 3: a ghost (a, b, c, kInfinite) lies beyond hull face (a, b, c), which is
//     counter-clockwise seen from outside the hull; the real tetrahedron across its face 3 has that
//     face as one of its own faces. With ghosts every tetrahedron has four neighbours; kNone appears
//     in tet2tet only in a dead (free) slot.
//   * Vertex permutations: only even permutations of a tetrahedron's four slots keep it positive
//     (the code rotates ghosts with them so that kInfinite stays in slot 3).
//   * A dead slot has tet2vert[4t] == kNone and is on the free list; num_tets() counts slots.
//   * tet2flags (optional, one byte per tetrahedron): bit k (kConstrainedFaceFlag[k]) marks face k
//     as constrained (a surface triangle Bowyer-Watson must not cross), kTetExteriorFlag marks a
//     tetrahedron outside the meshed domain. Empty for plain Delaunay work.
//   * vert2tet (optional, see build_vert2tet()) gives one live tetrahedron incident to each vertex.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "mesh/triangulation.hpp"  // kInfinite

namespace rebay {

inline constexpr int kTetFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

inline constexpr std::uint8_t kConstrainedFaceFlag[4] = {1u, 2u, 4u, 8u};
inline constexpr std::uint8_t kConstrainedFacesMask = 15u;
inline constexpr std::uint8_t kTetExteriorFlag = 16u;

class Tetrahedralisation {
 public:
  std::vector<Vec3> points;             // vertex coordinates
  std::vector<Index> tet2vert;          // 4 per slot, positive; kInfinite in slot 3 of ghosts
  std::vector<Index> tet2tet;           // 4 per slot; neighbour k opposite vertex k
  std::vector<std::uint8_t> tet2flags;  // optional; see the convention above
  std::vector<Index> vert2tet;          // optional; see build_vert2tet()
  std::vector<Index> free_tets;         // dead slots available for reuse

  Index num_vertices() const { return static_cast<Index>(points.size()); }
  Index num_tets() const { return static_cast<Index>(tet2vert.size() / 4); }  // slots

  Index vertex(Index t, int k) const { return tet2vert[4 * t + k]; }
  Index neighbour(Index t, int k) const { return tet2tet[4 * t + k]; }
  bool is_dead(Index t) const { return tet2vert[4 * t] == kNone; }
  bool is_ghost(Index t) const { return tet2vert[4 * t + 3] == kInfinite; }
  bool is_real(Index t) const { return !is_dead(t) && !is_ghost(t); }
  bool has_flags() const { return !tet2flags.empty(); }
  bool is_exterior(Index t) const { return has_flags() && (tet2flags[t] & kTetExteriorFlag); }
  bool is_constrained(Index t, int k) const {
    return has_flags() && (tet2flags[t] & kConstrainedFaceFlag[k]);
  }
  // Real and not exterior: a tetrahedron of the meshed domain.
  bool is_interior(Index t) const { return is_real(t) && !is_exterior(t); }

  // Slot (0..3) of vertex v in t, or -1.
  int slot_of_vertex(Index t, Index v) const {
    const Index* tv = &tet2vert[4 * t];
    return tv[0] == v ? 0 : tv[1] == v ? 1 : tv[2] == v ? 2 : tv[3] == v ? 3 : -1;
  }
  // Slot (0..3) of t's face that faces neighbour n, or -1.
  int slot_of_neighbour(Index t, Index n) const {
    const Index* tn = &tet2tet[4 * t];
    return tn[0] == n ? 0 : tn[1] == n ? 1 : tn[2] == n ? 2 : tn[3] == n ? 3 : -1;
  }
  // The vertices of face k of t, counter-clockwise seen from outside t.
  void face_vertices(Index t, int k, Index out[3]) const {
    for (int i = 0; i < 3; ++i) out[i] = tet2vert[4 * t + kTetFace[k][i]];
  }

  // Takes a slot from the free list or appends one; the slot's contents are undefined.
  Index allocate_tet();
  // Marks t dead and puts it on the free list.
  void free_tet(Index t);
  void set_tet(Index t, const Index v[4], const Index n[4]) {
    for (int i = 0; i < 4; ++i) tet2vert[4 * t + i] = v[i], tet2tet[4 * t + i] = n[i];
  }

  Index num_real_tets() const;
  void enable_flags();     // allocates tet2flags (all zero) if absent
  void build_vert2tet();   // one live real tetrahedron per vertex where there is one, else a ghost
  // Live real tetrahedra (no ghosts), compacted: 4 vertex ids each. Optionally skips exterior ones.
  std::vector<Index> real_tets(bool skip_exterior = false) const;
};

struct TetValidateOptions {
  bool check_delaunay = false;  // every face locally Delaunay by the exact insphere predicate
  bool constrained_ok = true;   // with check_delaunay: constrained faces are exempt
};

// Checks every invariant of the convention: live slots have valid vertex ids (four distinct ones),
// real tetrahedra are strictly positive (exact orient3d), ghosts have kInfinite in slot 3 only,
// adjacency is symmetric and neighbours share the face with opposite orientation, constraint bits
// agree on both sides of a face, free slots are dead, and optionally the empty-sphere property
// (local Delaunay across every face, hull convexity across ghost faces). Returns an empty string
// when valid, else the first violation found.
std::string validate(const Tetrahedralisation& tet, const TetValidateOptions& options = {});

// Links tetrahedra that share faces: sets tet2tet for the live slots from their vertices alone
// (faces matched by their vertex sets; a face with no partner gets kNone). For building a
// tetrahedralisation from a list of tetrahedra (the initial tetrahedron and its ghosts, tests).
void link_tets_by_faces(Tetrahedralisation& tet);

// Does tetrahedron t have the (unordered) face {a, b, c}? Returns its slot (0..3) or -1.
int find_face_slot(const Tetrahedralisation& tet, Index t, Index a, Index b, Index c);

}  // namespace rebay
