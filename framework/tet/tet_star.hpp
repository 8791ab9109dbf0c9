// The star of a vertex (the tetrahedra around it) under the convention of tetrahedralisation.hpp,
// and finding edges and faces through it. Needs tet.vert2tet.
#pragma once

#include <algorithm>
#include <array>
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

// The faces of a tetrahedralisation by their vertex sets, for many lookups at once (the surface
// triangles): one pass over the tetrahedra, then O(1) per query. With `hull_only`, just the convex
// hull's faces (from the ghosts): a small table for the commonest case, a box's surface. A snapshot:
// not updated by later insertions.
class FaceTable {
 public:
  explicit FaceTable(const Tetrahedralisation& tet, bool hull_only = false) : tet_(tet) {
    std::size_t faces = 0;
    for (Index t = 0; t < tet.num_tets(); ++t)
      faces += tet.is_dead(t) ? 0 : hull_only ? (tet.is_ghost(t) ? 1 : 0) : 2;
    std::size_t size = 16;
    while (size < 2 * faces) size *= 2;
    slots_.assign(size, Entry{{kNone, kNone, kNone}, kNone, 0});
    for (Index t = 0; t < tet.num_tets(); ++t) {
      if (tet.is_dead(t) || (hull_only && !tet.is_ghost(t))) continue;
      for (int k = hull_only ? 3 : 0; k < 4; ++k) {
        // Each face once: from its lower-numbered side, or from the ghost for the hull.
        if (!hull_only && tet.tet2tet[4 * t + k] < t) continue;
        Index f[3];
        tet.face_vertices(t, k, f);
        Entry e{sorted(f[0], f[1], f[2]), t, static_cast<std::int8_t>(k)};
        std::size_t h = hash(e.v) & (size - 1);
        while (slots_[h].t != kNone) h = (h + 1) & (size - 1);
        slots_[h] = e;
      }
    }
  }

  // A tetrahedron with face {a, b, c} and that face's slot in it, or kNone. With `oriented`, the one
  // that has (a, b, c) counter-clockwise seen from outside it.
  Index find(Index a, Index b, Index c, int& slot, bool oriented) const {
    const std::array<Index, 3> key = sorted(a, b, c);
    std::size_t h = hash(key) & (slots_.size() - 1);
    while (slots_[h].t != kNone && slots_[h].v != key) h = (h + 1) & (slots_.size() - 1);
    if (slots_[h].t == kNone) return kNone;
    Index t = slots_[h].t;
    int k = slots_[h].k;
    if (oriented) {
      Index f[3];
      tet_.face_vertices(t, k, f);
      const bool same = (f[0] == a && f[1] == b && f[2] == c) || (f[1] == a && f[2] == b && f[0] == c) ||
                        (f[2] == a && f[0] == b && f[1] == c);
      if (!same) {
        const Index n = tet_.tet2tet[4 * t + k];
        k = tet_.slot_of_neighbour(n, t);
        t = n;
      }
    }
    slot = k;
    return t;
  }

 private:
  struct Entry {
    std::array<Index, 3> v;
    Index t;
    std::int8_t k;
  };
  static std::array<Index, 3> sorted(Index a, Index b, Index c) {
    std::array<Index, 3> v{a, b, c};
    std::sort(v.begin(), v.end());
    return v;
  }
  static std::size_t hash(const std::array<Index, 3>& v) {
    std::uint64_t x = static_cast<std::uint32_t>(v[0]) * 0x9E3779B97F4A7C15ull;
    x ^= (static_cast<std::uint32_t>(v[1]) + 0x632BE59BD9B4E019ull) * 0xBF58476D1CE4E5B9ull;
    x ^= (static_cast<std::uint32_t>(v[2]) + 0x94D049BB133111EBull) * 0xC2B2AE3D27D4EB4Full;
    x ^= x >> 31, x *= 0xBF58476D1CE4E5B9ull, x ^= x >> 27;  // mix the high bits down (splitmix64)
    return static_cast<std::size_t>(x);
  }
  const Tetrahedralisation& tet_;
  std::vector<Entry> slots_;
};

}  // namespace rebay
