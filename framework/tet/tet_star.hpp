// The star of a vertex (the tetrahedra around it) under the convention of tetrahedralisation.hpp,
// and finding edges and faces through it. Needs tet.vert2tet.
#pragma once

#include <cstdint>
#include <vector>

#include "tet/tetrahedralisation.hpp"

namespace rebay {

class VertexStars {
 public:
  explicit VertexStars(const Tetrahedralisation& tet) : tet_(tet) {}

  // The live tetrahedra (ghosts included) that have vertex v: a search from vert2tet[v] across the
  // faces through v. The result is valid until the next call.
  const std::vector<Index>& around(Index v) {
    if (mark_.size() < static_cast<std::size_t>(tet_.num_tets()))
      mark_.resize(static_cast<std::size_t>(tet_.num_tets()) * 3 / 2 + 64, 0);
    if (++stamp_ == 0) {
      std::fill(mark_.begin(), mark_.end(), 0u);
      stamp_ = 1;
    }
    star_.clear();
    const Index start = tet_.vert2tet[v];
    if (start == kNone || tet_.is_dead(start)) return star_;
    mark_[start] = stamp_;
    star_.push_back(start);
    for (std::size_t i = 0; i < star_.size(); ++i) {
      const Index t = star_[i];
      const int s = tet_.slot_of_vertex(t, v);
      for (int k = 0; k < 4; ++k) {
        if (k == s) continue;  // the face opposite v does not contain it
        const Index n = tet_.tet2tet[4 * t + k];
        if (mark_[n] != stamp_) {
          mark_[n] = stamp_;
          star_.push_back(n);
        }
      }
    }
    return star_;
  }

  bool has_edge(Index a, Index b) {
    for (Index t : around(a))
      if (tet_.slot_of_vertex(t, b) >= 0) return true;
    return false;
  }

  // A tetrahedron with face {a, b, c}, and in `slot` that face's index in it. With `oriented`, the
  // one that has (a, b, c) counter-clockwise seen from outside it (the other one sees it reversed).
  Index find_face(Index a, Index b, Index c, int& slot, bool oriented = true) {
    for (Index t : around(a)) {
      const int sb = tet_.slot_of_vertex(t, b), sc = tet_.slot_of_vertex(t, c);
      if (sb < 0 || sc < 0) continue;
      const int sa = tet_.slot_of_vertex(t, a);
      const int k = 6 - sa - sb - sc;  // the fourth slot
      if (oriented) {
        const int* f = kTetFace[k];
        // (a, b, c) must be a rotation of face k's order.
        const bool same = (f[0] == sa && f[1] == sb && f[2] == sc) || (f[1] == sa && f[2] == sb && f[0] == sc) ||
                          (f[2] == sa && f[0] == sb && f[1] == sc);
        if (!same) continue;
      }
      slot = k;
      return t;
    }
    return kNone;
  }

 private:
  const Tetrahedralisation& tet_;
  std::vector<Index> star_;
  std::vector<std::uint32_t> mark_;
  std::uint32_t stamp_ = 0;
};

}  // namespace rebay
