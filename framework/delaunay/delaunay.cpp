#include "delaunay/delaunay.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>


#include "core/error.hpp"
#include "delaunay/spatial_sort.hpp"
#include "geometry/bounded_predicates.hpp"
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

// values[i] <- values[order[i]] (gather), through `stage` (at least 4 words per point, contents
// overwritten): the independent reads overlap their cache misses (following the permutation's
// cycles would not), and the copy back is sequential. The stage is a triangle array that is not
// filled yet, so no new pages are touched.
void gather(std::vector<Vec2>& values, const std::vector<Index>& order, std::span<Index> stage) {
  const std::size_t n = values.size();
  if (n == 0) return;
  double* d = values.data()->data();  // x0 y0 x1 y1 ... (Vec2 is two packed doubles)
  auto* out = reinterpret_cast<std::byte*>(stage.data());
  // Reads at random over the input: prefetch a few iterations ahead (more misses in flight).
  constexpr std::size_t kAhead = 16;
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) __builtin_prefetch(d + 2 * static_cast<std::size_t>(order[i + kAhead]));
    std::memcpy(out + 16 * i, d + 2 * static_cast<std::size_t>(order[i]), 16);
  }
  std::memcpy(d, out, 16 * n);
}

// values[order[i]] <- values[i] (scatter): the inverse of gather(). By then the triangulation is
// allocated, so the scratch is one coordinate (8 bytes) per point, not a second copy: x goes to the
// scratch, y to the even (x) slots, then from there to its place in the odd slots, then x back.
void scatter(std::vector<Vec2>& values, const std::vector<Index>& order) {
  const std::size_t n = values.size();
  if (n == 0) return;                 // data() is null: no member call on it (UBSan, fuzz_mesher)
  double* d = values.data()->data();  // x0 y0 x1 y1 ... (Vec2 is two packed doubles)
  std::vector<double> x(n);
  constexpr std::size_t kAhead = 16;  // the writes go at random: prefetch them a few iterations ahead
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) __builtin_prefetch(x.data() + order[i + kAhead], 1);
    x[static_cast<std::size_t>(order[i])] = d[2 * i];
  }
  for (std::size_t i = 0; i < n; ++i) d[2 * i] = d[2 * i + 1];
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) __builtin_prefetch(d + 2 * static_cast<std::size_t>(order[i + kAhead]) + 1, 1);
    d[2 * static_cast<std::size_t>(order[i]) + 1] = d[2 * i];
  }
  for (std::size_t i = 0; i < n; ++i) d[2 * i] = x[i];
}

// The first real triangle and its three ghosts in slots 0-3 (see the convention in
// triangulation.hpp).
void make_initial_triangle(Triangulation& tri, Index a, Index b, Index c) {
  if (orient2d(tri.points[a], tri.points[b], tri.points[c]) < 0) std::swap(b, c);
  const Index t = 0, g0 = 1, g1 = 2, g2 = 3;
  tri.set_triangle(t, a, b, c, g0, g1, g2);
  tri.set_triangle(g0, c, b, kInfinite, g2, g1, t);  // outside edge (b, c)
  tri.set_triangle(g1, a, c, kInfinite, g0, g2, t);  // outside edge (c, a)
  tri.set_triangle(g2, b, a, kInfinite, g1, g0, t);  // outside edge (a, b)
}

// The predicates of the inner loop: predicates.hpp's in general, bounded_predicates.hpp's cheaper
// filter when every coordinate is tame (the usual case). Both give exact signs.
struct GeneralPredicates {
  static int orient(const double* a, const double* b, const double* c) { return orient2d(a, b, c); }
  static int incircle(const double* a, const double* b, const double* c, const double* d) {
    return rebay::incircle(a, b, c, d);
  }
  static void incircle_pair(const double* a1, const double* b1, const double* c1, const double* a2,
                            const double* b2, const double* c2, const double* d, int sign[2]) {
    sign[0] = rebay::incircle(a1, b1, c1, d);
    sign[1] = rebay::incircle(a2, b2, c2, d);
  }
};
struct TamePredicates {
  static int orient(const double* a, const double* b, const double* c) { return orient2d_tame(a, b, c); }
  static int incircle(const double* a, const double* b, const double* c, const double* d) {
    return incircle_tame(a, b, c, d);
  }
  static void incircle_pair(const double* a1, const double* b1, const double* c1, const double* a2,
                            const double* b2, const double* c2, const double* d, int sign[2]) {
    incircle_tame_pair(a1, b1, c1, a2, b2, c2, d, sign);
  }
};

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
// While inserting, tri2tri holds neighbour *edges*: 4 n + j for the neighbour n whose edge j faces
// back. A step across an edge then knows the edge it entered by without reading the neighbour's
// row, which takes a load off the critical path of both the walk and the cavity search;
// finish() turns the entries back into triangle ids. The arrays are sized for the final triangle
// count up front and used through raw pointers.
// The general BowyerWatson (constraints, rules, free lists) is in bowyer_watson.hpp.
template <class Pred>
class DelaunayInserter {
 public:
  // tri holds the first triangle and its ghosts (4 slots, plain neighbour ids) and has room for
  // `capacity` slots.
  DelaunayInserter(Triangulation& tri, Index used, Index capacity)
      : P_(tri.points.data()->data()), V_(tri.tri2vert.data()), N_(tri.tri2tri.data()),
        used_(used), capacity_(capacity) {
    REBAY_CHECK(capacity <= (Index{1} << 29), "Delaunay: " << capacity / 2
                                                  << " points are more than the 32-bit edge ids allow (at most "
                                                  << (Index{1} << 28) << ")");
    for (Index t = 0; t < used; ++t)
      for (int k = 0; k < 3; ++k) {
        const Index n = N_[3 * t + k];
        int j = 0;
        while (N_[3 * n + j] != t) ++j;
        edge_[3 * t + k] = 4 * n + j;
      }
    for (Index i = 0; i < 3 * used; ++i) N_[i] = edge_[i];
    grow(64);
  }

  // The used slot count; tri2tri back to triangle ids.
  Index finish() {
    for (std::size_t i = 0, m = 3 * static_cast<std::size_t>(used_); i < m; ++i) N_[i] >>= 2;
    return used_;
  }

  // Inserts vertex v with the walk starting at the last star; returns kNone, or the vertex that v
  // duplicates (then nothing changes).
  Index insert(Index v, const double* next) {
    const double* p = point(v);
    const Index t = locate(p, hint_);
    const Index* tv = V_ + 3 * t;
    for (int k = 0; k < 3; ++k) {
      if (tv[k] >= 0 && point(tv[k])[0] == p[0] && point(tv[k])[1] == p[1]) return tv[k];
    }
    find_cavity(p, t);
    retriangulate(v, next);
    return kNone;
  }

 private:
  static constexpr Index kNext3[3] = {1, 2, 0};  // next3() as a table: no branch
  static constexpr Index kFirstOther[3] = {1, 0, 0}, kSecondOther[3] = {2, 2, 1};  // the edges != k
  struct Edge {
    Index a, b;     // in the cavity's CCW order
    Index outside;  // the kept triangle's edge across it, 4 n + j
  };
  struct Pending {
    Index t, k;
    bool conflict;  // is the triangle across edge k of t in conflict?
  };

  const double* point(Index v) const { return P_ + 2 * static_cast<std::ptrdiff_t>(v); }

  // Scratch for cavities of up to n triangles (a cavity can hold any number of them).
  void grow(std::size_t n) {
    cavity_.resize(n + 3), boundary_.resize(n + 3), stack_.resize(n + 3);
    scratch_ = n;
  }

  // A live triangle containing p (closed), or the ghost whose hull edge p lies strictly beyond.
  // Edges are tried in slot order, the one entered by skipped. After the first triangle that leaves
  // two: both orientations are computed (independent work) and the step is chosen without a branch
  // on their signs, which are close to random.
  Index locate(const double* p, Index t) const {
    const Index* V = V_;
    const Index* N = N_;
    if (V[3 * t + 2] == kInfinite) t = N[3 * t + 2] >> 2;
    Index from;
    {
      const Index* v = V + 3 * t;
      const Index* n = N + 3 * t;
      const double* a = point(v[0]);
      const double* b = point(v[1]);
      const double* c = point(v[2]);
      const int o0 = Pred::orient(b, c, p), o1 = Pred::orient(c, a, p), o2 = Pred::orient(a, b, p);
      if ((o0 >= 0) & (o1 >= 0) & (o2 >= 0)) return t;
      const Index next = o0 < 0 ? n[0] : (o1 < 0 ? n[1] : n[2]);
      t = next >> 2, from = next & 3;
    }
    // The step cap only guards against a corrupted structure.
    for (std::int64_t step = 0, cap = 16 + 4 * std::int64_t{used_}; step < cap; ++step) {
      const Index* v = V + 3 * t;
      if (v[2] == kInfinite) return t;
      const Index* n = N + 3 * t;
      const Index k1 = kFirstOther[from], k2 = kSecondOther[from];  // k1 < k2, both != from
      // The next triangle is one of the two neighbours: start loading their vertices now.
      __builtin_prefetch(V + 3 * (n[k1] >> 2));
      __builtin_prefetch(V + 3 * (n[k2] >> 2));
      // Edge k is (v[k + 1], v[k + 2]); p is beyond it if that edge and p turn clockwise.
      const int o1 = Pred::orient(point(v[kNext3[k1]]), point(v[kNext3[kNext3[k1]]]), p);
      const int o2 = Pred::orient(point(v[kNext3[k2]]), point(v[kNext3[kNext3[k2]]]), p);
      if ((o1 >= 0) & (o2 >= 0)) return t;
      const Index take2 = -static_cast<Index>(o1 >= 0);  // all ones: cross edge k2
      const Index next = (n[k1] & ~take2) | (n[k2] & take2);
      t = next >> 2, from = next & 3;
    }
    REBAY_FAIL("Delaunay: the walk did not terminate (corrupted triangulation?)");
  }

  // Is p strictly inside the circumcircle of triangle w (for a ghost: beyond its hull edge, or on
  // the open hull edge)? Same rule as BowyerWatson::in_conflict.
  bool in_conflict(const Index* w, const double* p) const {
    const double* a = point(w[0]);
    const double* b = point(w[1]);
    if (w[2] != kInfinite) [[likely]]
      return Pred::incircle(a, b, point(w[2]), p) > 0;
    const int o = Pred::orient(a, b, p);
    if (o != 0) return o > 0;
    auto less = [](const double* u, const double* q) {
      return u[0] < q[0] || (u[0] == q[0] && u[1] < q[1]);
    };
    return (less(a, p) && less(p, b)) || (less(b, p) && less(p, a));
  }

  // in_conflict for two triangles at once (real ones share one SIMD evaluation).
  void in_conflict_pair(const Index* w1, const Index* w2, const double* p, bool& c1, bool& c2) const {
    if ((w1[2] == kInfinite) | (w2[2] == kInfinite)) [[unlikely]] {
      c1 = in_conflict(w1, p), c2 = in_conflict(w2, p);
      return;
    }
    int sign[2];
    Pred::incircle_pair(point(w1[0]), point(w1[1]), point(w1[2]), point(w2[0]), point(w2[1]), point(w2[2]), p,
                        sign);
    c1 = sign[0] > 0, c2 = sign[1] > 0;
  }

  // The cavity of p grown from `seed` (which contains p, so is in conflict), boundary in CCW order.
  // The two outward neighbours of a cavity triangle are tested together when it joins the cavity
  // (independent work the processor overlaps), and the search then branches on known results.
  void find_cavity(const double* p, Index seed) {
    const Index* V = V_;
    const Index* N = N_;
    std::size_t nc = 1, nb = 0, ns = 3;
    Index ghost = 0;  // negative if a boundary edge has the infinite vertex
    Index* cavity = cavity_.data();
    Edge* boundary = boundary_.data();
    Pending* stack = stack_.data();
    cavity[0] = seed;
    const Index* sn = N + 3 * seed;
    bool c0, c1;
    in_conflict_pair(V + 3 * (sn[0] >> 2), V + 3 * (sn[1] >> 2), p, c0, c1);
    const bool c2 = in_conflict(V + 3 * (sn[2] >> 2), p);
    // The item at hand stays in registers; only the second edge of an expanded triangle waits on
    // the stack (its first edge is the next item).
    stack[0] = {seed, 2, c2}, stack[1] = {seed, 1, c1};
    ns = 2;
    Pending top = {seed, 0, c0};
    for (;;) {
      if (nc + 2 > scratch_) [[unlikely]] {
        grow(2 * scratch_);
        cavity = cavity_.data(), boundary = boundary_.data(), stack = stack_.data();
      }
      const Index t = top.t, k = top.k;
      const Index e = N[3 * t + k];
      if (top.conflict) {
        const Index n = e >> 2;
        // Its two other edges are followed next (the one after the entry edge first: CCW order).
        const Index j1 = kNext3[e & 3], j2 = kNext3[j1];
        const Index* nn = N + 3 * n;
        bool d1, d2;
        in_conflict_pair(V + 3 * (nn[j1] >> 2), V + 3 * (nn[j2] >> 2), p, d1, d2);
        cavity[nc++] = n;
        stack[ns++] = {n, j2, d2};
        top = {n, j1, d1};
      } else {
        const Index k1 = kNext3[k];
        const Index a = V[3 * t + k1], b = V[3 * t + kNext3[k1]];
        boundary[nb++] = {a, b, e};
        ghost |= a | b;
        if (ns == 0) break;
        top = stack[--ns];
      }
    }
    num_cavity_ = nc;
    num_boundary_ = nb;
    hull_ = ghost < 0;
  }

  // The star of v over the cavity's boundary loop: triangle i is (a_i, b_i, v) with the slot of
  // edge (a_i, b_i) at o_i = 2, or rotated so that kInfinite sits in slot 2 (o_i = 1 if a_i is
  // infinite, 0 if b_i is); its edge (b_i, v) at o_i + 1 faces triangle i + 1's edge (v, a_{i+1})
  // at o_{i+1} + 2 (slots mod 3).
  void retriangulate(Index v, const double* q) {
    const std::size_t m = num_boundary_;
    REBAY_CHECK(m == num_cavity_ + 2,
                "Delaunay: a cavity of " << num_cavity_ << " triangles has " << m << " boundary edges");
    REBAY_CHECK(used_ + 2 <= capacity_, "Delaunay: more triangles than the point count allows");
    Index* slot = cavity_.data();
    slot[m - 2] = used_, slot[m - 1] = used_ + 1, slot[m] = slot[0];
    used_ += 2;
    Edge* boundary = boundary_.data();
    boundary[m] = boundary[0];
    Index* V = V_;
    Index* N = N_;
    if (!hull_) [[likely]] {
      // No ghost in the star: every o_i is 2, so triangle i is (a_i, b_i, v) with neighbours
      // (i + 1 across (b_i, v) at its slot 1, i - 1 across (v, a_i) at its slot 0, the outside).
      // The next walk starts in the star triangle whose wedge at v holds the next point q (a
      // plain floating-point test, without branches: any start is correct, this one is usually
      // the closest, which halves the walk).
      const double* pv = point(v);
      const double qx = q[0] - pv[0], qy = q[1] - pv[1];
      auto left_of = [&](Index a) -> Index {  // 1 if q is on or left of the ray v -> a
        const double* pa = point(a);
        return static_cast<Index>((pa[0] - pv[0]) * qy - (pa[1] - pv[1]) * qx >= 0.0);
      };
      Index hint = slot[0];
      Index left_a = left_of(boundary[0].a);
      Index t_prev = slot[m - 1];
      for (std::size_t i = 0; i < m; ++i) {
        const Edge& e = boundary[i];
        const Index t = slot[i], t_next = slot[i + 1];
        Index* tv = V + 3 * t;
        Index* tn = N + 3 * t;
        tv[0] = e.a, tv[1] = e.b, tv[2] = v;
        tn[0] = 4 * t_next + 1, tn[1] = 4 * t_prev, tn[2] = e.outside;
        N[3 * (e.outside >> 2) + (e.outside & 3)] = 4 * t + 2;
        const Index left_b = left_of(e.b);  // e.b is the next edge's a
        const Index pick = -(left_a & (1 - left_b));  // all ones or 0
        left_a = left_b;
        hint = (t & pick) | (hint & ~pick);
        t_prev = t;
      }
      hint_ = hint;
      return;
    }
    auto out_slot = [](const Edge& e) -> Index {
      return 2 - (e.a == kInfinite) - 2 * (e.b == kInfinite);
    };
    Index o_prev = out_slot(boundary[m - 1]);
    Index o = out_slot(boundary[0]);
    Index t_prev = slot[m - 1];
    for (std::size_t i = 0; i < m; ++i) {
      const Edge& e = boundary[i];
      const Index t = slot[i], t_next = slot[i + 1];
      const Index o_next = out_slot(boundary[i + 1]);
      const Index o1 = kNext3[o], o2 = kNext3[o1];
      Index* tv = V + 3 * t;
      Index* tn = N + 3 * t;
      tv[o] = v, tv[o1] = e.a, tv[o2] = e.b;
      tn[o] = e.outside;
      tn[o1] = 4 * t_next + kNext3[kNext3[o_next]];  // across (b, v)
      tn[o2] = 4 * t_prev + kNext3[o_prev];          // across (v, a)
      N[3 * (e.outside >> 2) + (e.outside & 3)] = 4 * t + o;
      t_prev = t, o_prev = o, o = o_next;
    }
    hint_ = slot[0];
  }

  const double* P_;
  Index* V_;
  Index* N_;
  Index used_, capacity_;
  Index hint_ = 0;
  std::size_t scratch_ = 0, num_cavity_ = 0, num_boundary_ = 0;
  bool hull_ = false;  // does the last cavity's boundary touch the infinite vertex?
  Index edge_[12] = {};
  std::vector<Index> cavity_;
  std::vector<Edge> boundary_;
  std::vector<Pending> stack_;
};

template <class Pred>
void insert_all(Triangulation& tri, Index i1, Index i2, const std::vector<Index>& order,
                DelaunayResult& result) {
  const Index n = tri.num_vertices();
  DelaunayInserter<Pred> inserter(tri, 4, tri.num_triangles());
  for (Index i = 1; i < n; ++i) {
    if (i == i1 || i == i2) continue;
    const Index other = inserter.insert(i, tri.points[i + 1 < n ? i + 1 : i].data());
    if (other != kNone) result.duplicates.emplace_back(order[i], order[other]);
  }
  const Index used = inserter.finish();
  tri.tri2vert.resize(3 * static_cast<std::size_t>(used));
  tri.tri2tri.resize(3 * static_cast<std::size_t>(used));
}

}  // namespace

DelaunayResult delaunay_triangulate(std::vector<Vec2> points) {
  DelaunayResult result;
  Triangulation& tri = result.tri;
  tri.points = std::move(points);
  const Index n = tri.num_vertices();
  // With the ghosts: 4 slots for the first triangle, 2 more per inserted point (a cavity of c
  // triangles becomes a star of c + 2). Sized up front (trimmed to the used count at the end) and
  // lent first to the spatial sort and the gather as their working memory (6 words per point
  // each), so that the pages touched are about the peak: 48 bytes per point for the triangles, 4
  // for the order, 8 for the scatter's scratch.
  // No transparent huge pages (MADV_HUGEPAGE, tried): on the benchmark machine their faults (2 MiB
  // zeroed, compaction) cost more system time than the TLB misses they save. 1e7 points: 1.6-1.8 s
  // of system time with them, 0.5 s without, total CPU 5.6 s against 4.3 s (medians of 3); at 1e6
  // the difference was within 5% either way.
  const std::size_t slots = n >= 3 ? 4 + 2 * static_cast<std::size_t>(n - 3) : 0;
  tri.tri2vert.resize(3 * slots);
  tri.tri2tri.resize(3 * slots);
  // Insert in BRIO order, with the points themselves stored in that order while triangulating so
  // that consecutive insertions touch neighbouring memory (the input order is often random).
  // Vertex ids are mapped back to input ids at the end.
  const std::vector<Index> order = brio_order(tri.points, tri.tri2vert);
  if (n >= 3) gather(tri.points, order, tri.tri2tri);

  // The first three points in insertion order that span a triangle.
  Index i1 = kNone, i2 = kNone;
  for (Index i = 1; i < n && i1 == kNone; ++i)
    if (tri.points[i] != tri.points[0]) i1 = i;
  for (Index i = (i1 == kNone ? n : i1 + 1); i < n && i2 == kNone; ++i)
    if (orient2d(tri.points[0], tri.points[i1], tri.points[i]) != 0) i2 = i;
  if (i2 == kNone) {
    std::vector<Index>().swap(tri.tri2vert);
    std::vector<Index>().swap(tri.tri2tri);
    if (n >= 3) scatter(tri.points, order);
    result.dimension = (i1 == kNone) ? 0 : 1;
    result.duplicates = find_duplicates_by_sorting(tri.points);
    return result;
  }
  make_initial_triangle(tri, 0, i1, i2);
  const double* coords = tri.points.data()->data();
  if (tame_coordinates({coords, 2 * static_cast<std::size_t>(n)})) {
    insert_all<TamePredicates>(tri, i1, i2, order, result);
  } else {
    insert_all<GeneralPredicates>(tri, i1, i2, order, result);
  }
  for (Index& v : tri.tri2vert)
    if (v >= 0) v = order[v];
  scatter(tri.points, order);
  std::sort(result.duplicates.begin(), result.duplicates.end());
  return result;
}

}  // namespace rebay
