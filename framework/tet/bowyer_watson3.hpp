// Bowyer-Watson point insertion in 3D (paper section 3), the same named steps as the 2D kernel
// (delaunay/bowyer_watson.hpp, whose CavityRule / InsertStatus / InsertResult it shares):
//   locate        remembering stochastic visibility walk from a hint to a tetrahedron containing the
//                 point (or a ghost beyond the hull);
//   find_cavity   depth-first search over neighbours for every tetrahedron whose circumsphere holds
//                 the point (tet/conflict.hpp);
//   retriangulate the star: each cavity face joined to the point (the face's inner tetrahedron with
//                 the opposite vertex replaced by the point), neighbours among the new tetrahedra
//                 matched by their shared cavity edge in a small stamped hash table.
// All scratch memory (cavity, boundary faces, marks, hash table) is owned by the inserter and reused:
// no allocation per insertion once warm.
//
// Cavity rules:
//   kDelaunay           plain Delaunay insertion (the cavity is star-shaped by the Delaunay property:
//                       a boundary face between a conflicting and a non-conflicting tetrahedron always
//                       has the point strictly on the conflicting side);
//   kStopAtConstraints  the cavity never crosses a constrained face (the protected surface). It need
//                       not be star-shaped then: tetrahedra whose cavity face the point does not see
//                       strictly are dropped from the cavity (it shrinks, and stays connected to the
//                       tetrahedron holding the point); a point outside the domain, on a constrained
//                       face, or whose shrunk cavity would lose the tetrahedron holding it, is
//                       rejected;
//   kRejectExterior     the paper's rule: a point whose cavity would delete an exterior tetrahedron is
//                       rejected.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "delaunay/bowyer_watson.hpp"
#include "tet/tetrahedralisation.hpp"

namespace rebay {

class TetInserter {
 public:
  explicit TetInserter(Tetrahedralisation& tet) : tet_(tet) {}

  // A live tetrahedron containing p (closed), or a ghost whose hull face p lies strictly beyond.
  // Starts at `hint` (any live slot; kNone picks one).
  Index locate(const Vec3& p, Index hint);

  // Inserts vertex v (tet.points[v] must exist) with the search starting at `hint`.
  InsertResult insert(Index v, Index hint, CavityRule rule = CavityRule::kDelaunay);

  // After an insertion: the deleted tetrahedra (their slots are reused by the new ones first) and
  // the new ones, all incident to the new vertex.
  std::span<const Index> deleted_tets() const { return cavity_; }
  std::span<const Index> new_tets() const { return new_tets_; }
  Index last_tet() const { return new_tets_.empty() ? kNone : new_tets_.front(); }

  // Cavity only (the tetrahedralisation is unchanged): false if the rule rejects p. `seed` must
  // contain p (a locate() result). Fills deleted_tets().
  bool find_cavity(const Vec3& p, Index seed, CavityRule rule);
  // Replaces the cavity of the last successful find_cavity() with the star of vertex v
  // (tet.points[v] must be the point the cavity was found for).
  void retriangulate_cavity(Index v);

 private:
  struct CavityFace {
    Index v[4];     // the inner tetrahedron's vertices (slot k becomes the new point)
    Index outside;  // the tetrahedron across the face (kept)
    std::int8_t k;  // the face's slot in the inner tetrahedron (and in the new one)
    std::int8_t outside_slot;
    bool constrained;
  };
  struct EdgeEntry {     // 16 bytes: the cavity edge, its insertion's stamp, 4 * tet + slot
    std::uint64_t key;
    std::uint32_t stamp;
    Index face;
  };
  void grow_marks();
  void next_stamp();
  bool is_in(Index t) const { return mark_[t] == stamp_in_; }
  void collect_faces();                        // boundary_ from cavity_ and the marks
  bool shrink_to_star(const Vec3& p, Index seed);
  void link_new(Index t, int slot, Index a, Index b);

  Tetrahedralisation& tet_;
  std::vector<Index> cavity_;
  std::vector<Index> new_tets_;
  std::vector<Index> stack_;
  std::vector<Index> scratch_;
  std::vector<CavityFace> boundary_;
  std::vector<std::uint32_t> mark_;       // per tetrahedron: stamp_in_ / _candidate_ / _out_
  std::vector<std::uint32_t> vmark_;      // per vertex, for the no-interior-vertex check
  std::uint32_t stamp_in_ = 0, stamp_candidate_ = 0, stamp_out_ = 0, vstamp_ = 0;
  std::vector<EdgeEntry> edges_;          // open addressing, size a power of two
  std::uint32_t edge_stamp_ = 0;
  std::uint32_t rng_ = 0x9E3779B9u;
};

}  // namespace rebay
