#include "delaunay/delaunay.hpp"

#include <algorithm>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "core/error.hpp"
#include "delaunay/spatial_sort.hpp"
#include "geometry/predicates.hpp"

namespace rebay {

namespace {

// Duplicates among points when there is no triangulation to find them (degenerate input).
std::vector<std::pair<Index, Index>> find_duplicates_by_sorting(const std::vector<Vec2>& points) {
  std::vector<Index> ids(points.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<Index>(i);
  auto less = [&](Index a, Index b) {
    const Vec2& p = points[a];
    const Vec2& q = points[b];
    return p.x() < q.x() || (p.x() == q.x() && (p.y() < q.y() || (p.y() == q.y() && a < b)));
  };
  std::sort(ids.begin(), ids.end(), less);
  std::vector<std::pair<Index, Index>> out;
  for (std::size_t i = 1, first = 0; i < ids.size(); ++i) {
    if (points[ids[i]] == points[ids[first]]) {
      out.emplace_back(ids[i], ids[first]);
    } else {
      first = i;
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Asks for transparent huge pages on a reserved but untouched vector's storage: the insertion
// reads the triangle and point arrays at random over their whole extent, and with 4 KiB pages
// most of those reads would also miss the TLB. A hint only; without it nothing changes.
template <class T>
void advise_huge_pages(const std::vector<T>& v) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t end = begin + v.capacity() * sizeof(T);
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1), last = end & ~(kHuge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)v;
#endif
}

// values[i] <- values[order[i]] (gather). Out of place: nothing else is allocated yet, and the
// independent reads overlap their cache misses (following the permutation's cycles would not).
void gather(std::vector<Vec2>& values, const std::vector<Index>& order) {
  std::vector<Vec2> out;
  out.reserve(values.size());
  advise_huge_pages(out);
  out.resize(values.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = values[static_cast<std::size_t>(order[i])];
  values.swap(out);
}

// values[order[i]] <- values[i] (scatter): the inverse of gather(). By then the triangulation is
// allocated, so the scratch is one coordinate (8 bytes) per point, not a second copy: x goes to the
// scratch, y to the even (x) slots, then from there to its place in the odd slots, then x back.
void scatter(std::vector<Vec2>& values, const std::vector<Index>& order) {
  const std::size_t n = values.size();
  if (n == 0) return;                 // data() is null: no member call on it (UBSan, fuzz_mesher)
  double* d = values.data()->data();  // x0 y0 x1 y1 ... (Vec2 is two packed doubles)
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[static_cast<std::size_t>(order[i])] = d[2 * i];
  for (std::size_t i = 0; i < n; ++i) d[2 * i] = d[2 * i + 1];
  for (std::size_t i = 0; i < n; ++i) d[2 * static_cast<std::size_t>(order[i]) + 1] = d[2 * i];
  for (std::size_t i = 0; i < n; ++i) d[2 * i] = x[i];
}

// The first real triangle and its three ghosts (see the convention in triangulation.hpp).
void make_initial_triangle(Triangulation& tri, Index a, Index b, Index c) {
  if (orient2d(tri.points[a], tri.points[b], tri.points[c]) < 0) std::swap(b, c);
  const Index t = tri.allocate_triangle();
  const Index g0 = tri.allocate_triangle(), g1 = tri.allocate_triangle(), g2 = tri.allocate_triangle();
  tri.set_triangle(t, a, b, c, g0, g1, g2);
  tri.set_triangle(g0, c, b, kInfinite, g2, g1, t);  // outside edge (b, c)
  tri.set_triangle(g1, a, c, kInfinite, g0, g2, t);  // outside edge (c, a)
  tri.set_triangle(g2, b, a, kInfinite, g1, g0, t);  // outside edge (a, b)
}

// Bowyer-Watson insertion (paper section 3) specialised for triangulating a point set. The
// triangulation is exactly Delaunay after every insertion (exact predicates), which allows:
//   * a plain visibility walk: on a Delaunay triangulation it terminates with any choice of exit
//     edge (Edelsbrunner 1990), so no random choice is needed;
//   * a cavity search without marks: the cavity is a disk with every vertex on its boundary, so its
//     triangles form a tree under adjacency. A depth-first search that enters each triangle by one
//     edge and continues over the other two in CCW order meets every cavity triangle once and lists
//     the boundary edges as one CCW loop, in order: the star's neighbours are the loop's neighbours;
//   * a cavity of c triangles has c + 2 boundary edges: the star reuses the c slots and appends 2,
//     so slots are allocated in insertion (spatial) order.
// The general BowyerWatson (constraints, rules, free lists) is in bowyer_watson.hpp.
class DelaunayInserter {
 public:
  explicit DelaunayInserter(Triangulation& tri) : tri_(tri) {
    cavity_.reserve(64), boundary_.reserve(64), stack_.reserve(64);
  }

  // Inserts vertex v with the walk starting at the last star; returns kNone, or the vertex that v
  // duplicates (then nothing changes).
  Index insert(Index v) {
    const double* p = point(v);
    const Index t = locate(p, hint_);
    const Index* tv = &tri_.tri2vert[3 * static_cast<std::size_t>(t)];
    for (int k = 0; k < 3; ++k) {
      if (tv[k] >= 0 && point(tv[k])[0] == p[0] && point(tv[k])[1] == p[1]) return tv[k];
    }
    find_cavity(p, t);
    retriangulate(v);
    return kNone;
  }

 private:
  static constexpr int kNext3[3] = {1, 2, 0};  // next3() as a table: no branch
  struct Edge {
    Index a, b;     // in the cavity's CCW order
    Index outside;  // the kept triangle across the edge
    int outside_slot;
  };

  const double* point(Index v) const { return tri_.points[static_cast<std::size_t>(v)].data(); }

  // A live triangle containing p (closed), or the ghost whose hull edge p lies strictly beyond.
  Index locate(const double* p, Index t) const {
    const Index* V = tri_.tri2vert.data();
    const Index* N = tri_.tri2tri.data();
    if (V[3 * t + 2] == kInfinite) t = N[3 * t + 2];
    Index from = kNone;
    // The step cap only guards against a corrupted structure.
    for (std::int64_t step = 0, cap = 16 + 4 * std::int64_t{tri_.num_triangles()}; step < cap; ++step) {
      const Index* v = V + 3 * t;
      if (v[2] == kInfinite) return t;
      const Index* n = N + 3 * t;
      // The next triangle is one of the neighbours: start loading their vertices now.
      for (int k = 0; k < 3; ++k) __builtin_prefetch(V + 3 * n[k]);
      const double* a = point(v[0]);
      const double* b = point(v[1]);
      const double* c = point(v[2]);
      Index next;
      if (n[0] != from && orient2d(b, c, p) < 0) {
        next = n[0];
      } else if (n[1] != from && orient2d(c, a, p) < 0) {
        next = n[1];
      } else if (n[2] != from && orient2d(a, b, p) < 0) {
        next = n[2];
      } else {
        return t;
      }
      from = t;
      t = next;
    }
    REBAY_FAIL("Delaunay: the walk did not terminate (corrupted triangulation?)");
  }

  // Is p strictly inside the circumcircle of triangle w (for a ghost: beyond its hull edge, or on
  // the open hull edge)? Same rule as BowyerWatson::in_conflict.
  bool in_conflict(const Index* w, const double* p) const {
    const double* a = point(w[0]);
    const double* b = point(w[1]);
    if (w[2] != kInfinite) return incircle(a, b, point(w[2]), p) > 0;
    const int o = orient2d(a, b, p);
    if (o != 0) return o > 0;
    auto less = [](const double* u, const double* q) {
      return u[0] < q[0] || (u[0] == q[0] && u[1] < q[1]);
    };
    return (less(a, p) && less(p, b)) || (less(b, p) && less(p, a));
  }

  // The cavity of p grown from `seed` (which contains p, so is in conflict), boundary in CCW order.
  void find_cavity(const double* p, Index seed) {
    const Index* V = tri_.tri2vert.data();
    const Index* N = tri_.tri2tri.data();
    cavity_.clear();
    boundary_.clear();
    stack_.clear();
    for (int k = 0; k < 3; ++k) {
      __builtin_prefetch(V + 3 * N[3 * seed + k]);
      __builtin_prefetch(N + 3 * N[3 * seed + k]);
    }
    cavity_.push_back(seed);
    stack_.push_back({seed, 2}), stack_.push_back({seed, 1}), stack_.push_back({seed, 0});
    while (!stack_.empty()) {
      const auto [t, k] = stack_.back();
      stack_.pop_back();
      const Index n = N[3 * t + k];
      const Index* nn = N + 3 * n;
      // t's slot in n, and the slots after it; without branches (they would be mispredicted).
      const int j = (nn[1] == t) | ((nn[2] == t) << 1);
      const int j1 = kNext3[j], j2 = kNext3[j1];
      if (in_conflict(V + 3 * n, p)) {
        // Its two other neighbours are tested next: start loading their rows.
        for (const int i : {j1, j2}) {
          __builtin_prefetch(V + 3 * nn[i]);
          __builtin_prefetch(N + 3 * nn[i]);
        }
        cavity_.push_back(n);
        stack_.push_back({n, j2});
        stack_.push_back({n, j1});  // popped first: the CCW order
      } else {
        const int k1 = kNext3[k];
        boundary_.push_back({V[3 * t + k1], V[3 * t + kNext3[k1]], n, j});
      }
    }
  }

  void retriangulate(Index v) {
    const std::size_t m = boundary_.size();
    REBAY_CHECK(m == cavity_.size() + 2,
                "Delaunay: a cavity of " << cavity_.size() << " triangles has " << m << " boundary edges");
    const Index first_new = tri_.num_triangles();
    tri_.tri2vert.resize(tri_.tri2vert.size() + 6);
    tri_.tri2tri.resize(tri_.tri2tri.size() + 6);
    cavity_.push_back(first_new), cavity_.push_back(first_new + 1);
    const Index* slot = cavity_.data();
    Index* N = tri_.tri2tri.data();
    for (std::size_t i = 0; i < m; ++i) {
      const Edge& e = boundary_[i];
      const Index t = slot[i];
      const Index n_bv = slot[i + 1 == m ? 0 : i + 1];  // across (b, v)
      const Index n_va = slot[i == 0 ? m - 1 : i - 1];  // across (v, a)
      // (a, b, v); ghosts rotated so that the infinite vertex sits in slot 2.
      if (e.a == kInfinite) {
        tri_.set_triangle(t, e.b, v, e.a, n_va, e.outside, n_bv);
      } else if (e.b == kInfinite) {
        tri_.set_triangle(t, v, e.a, e.b, e.outside, n_bv, n_va);
      } else {
        tri_.set_triangle(t, e.a, e.b, v, n_bv, n_va, e.outside);
      }
      N[3 * e.outside + e.outside_slot] = t;
    }
    hint_ = slot[0];
  }

  struct Pending {
    Index t;
    int k;
  };
  Triangulation& tri_;
  Index hint_ = 0;
  std::vector<Index> cavity_;
  std::vector<Edge> boundary_;
  std::vector<Pending> stack_;
};

}  // namespace

DelaunayResult delaunay_triangulate(std::vector<Vec2> points) {
  DelaunayResult result;
  Triangulation& tri = result.tri;
  tri.points = std::move(points);
  const Index n = tri.num_vertices();
  // Insert in BRIO order, with the points themselves stored in that order while triangulating so
  // that consecutive insertions touch neighbouring memory (the input order is often random).
  // Vertex ids are mapped back to input ids at the end.
  const std::vector<Index> order = brio_order(tri.points);
  gather(tri.points, order);

  // The first three points in insertion order that span a triangle.
  Index i1 = kNone, i2 = kNone;
  for (Index i = 1; i < n && i1 == kNone; ++i)
    if (tri.points[i] != tri.points[0]) i1 = i;
  for (Index i = (i1 == kNone ? n : i1 + 1); i < n && i2 == kNone; ++i)
    if (orient2d(tri.points[0], tri.points[i1], tri.points[i]) != 0) i2 = i;
  if (i2 == kNone) {
    scatter(tri.points, order);
    result.dimension = (i1 == kNone) ? 0 : 1;
    result.duplicates = find_duplicates_by_sorting(tri.points);
    return result;
  }

  // Euler: about 2n triangles with the ghosts.
  tri.tri2vert.reserve(6 * static_cast<std::size_t>(n) + 16);
  tri.tri2tri.reserve(6 * static_cast<std::size_t>(n) + 16);
  advise_huge_pages(tri.tri2vert);
  advise_huge_pages(tri.tri2tri);
  make_initial_triangle(tri, 0, i1, i2);
  DelaunayInserter inserter(tri);
  for (Index i = 1; i < n; ++i) {
    if (i == i1 || i == i2) continue;
    const Index other = inserter.insert(i);
    if (other != kNone) result.duplicates.emplace_back(order[i], order[other]);
  }
  for (Index& v : tri.tri2vert)
    if (v >= 0) v = order[v];
  scatter(tri.points, order);
  std::sort(result.duplicates.begin(), result.duplicates.end());
  return result;
}

}  // namespace rebay
