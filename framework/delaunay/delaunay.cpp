#include "delaunay/delaunay.hpp"

#include <algorithm>

#include "delaunay/bowyer_watson.hpp"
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

// values[i] <- values[order[i]] (gather), in place by following the permutation's cycles.
void gather_in_place(std::vector<Vec2>& values, const std::vector<Index>& order) {
  std::vector<bool> done(values.size(), false);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (done[i]) continue;
    const Vec2 first = values[i];
    std::size_t j = i;
    while (true) {
      done[j] = true;
      const std::size_t k = static_cast<std::size_t>(order[j]);
      if (k == i) {
        values[j] = first;
        break;
      }
      values[j] = values[k];
      j = k;
    }
  }
}

// values[order[i]] <- values[i] (scatter): the inverse of gather_in_place.
void scatter_in_place(std::vector<Vec2>& values, const std::vector<Index>& order) {
  std::vector<bool> done(values.size(), false);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (done[i]) continue;
    Vec2 carried = values[i];
    std::size_t j = static_cast<std::size_t>(order[i]);
    done[i] = true;
    while (true) {
      const Vec2 next = values[j];
      values[j] = carried;
      if (done[j]) break;
      done[j] = true;
      carried = next;
      j = static_cast<std::size_t>(order[j]);
    }
  }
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
  gather_in_place(tri.points, order);

  // The first three points in insertion order that span a triangle.
  Index i1 = kNone, i2 = kNone;
  for (Index i = 1; i < n && i1 == kNone; ++i)
    if (tri.points[i] != tri.points[0]) i1 = i;
  for (Index i = (i1 == kNone ? n : i1 + 1); i < n && i2 == kNone; ++i)
    if (orient2d(tri.points[0], tri.points[i1], tri.points[i]) != 0) i2 = i;
  if (i2 == kNone) {
    scatter_in_place(tri.points, order);
    result.dimension = (i1 == kNone) ? 0 : 1;
    result.duplicates = find_duplicates_by_sorting(tri.points);
    return result;
  }

  // Euler: about 2n triangles with the ghosts.
  tri.tri2vert.reserve(6 * static_cast<std::size_t>(n) + 16);
  tri.tri2tri.reserve(6 * static_cast<std::size_t>(n) + 16);
  make_initial_triangle(tri, 0, i1, i2);
  BowyerWatson inserter(tri);
  Index hint = 0;
  for (Index i = 1; i < n; ++i) {
    if (i == i1 || i == i2) continue;
    const InsertResult r = inserter.insert(i, hint);
    if (r.status == InsertStatus::kDuplicate) {
      result.duplicates.emplace_back(order[i], order[r.other]);
    } else {
      hint = inserter.last_triangle();
    }
  }
  for (Index& v : tri.tri2vert)
    if (v >= 0) v = order[v];
  scatter_in_place(tri.points, order);
  std::sort(result.duplicates.begin(), result.duplicates.end());
  return result;
}

}  // namespace rebay
