#include "tet/delaunay3.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "delaunay/spatial_sort.hpp"
#include "geometry/predicates.hpp"
#include "tet/bowyer_watson3.hpp"

namespace rebay {

namespace {

// Exactly collinear: the three coordinate projections are all collinear.
bool collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  for (int axis = 0; axis < 3; ++axis) {
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    if (orient2d(Vec2(a[i], a[j]), Vec2(b[i], b[j]), Vec2(c[i], c[j])) != 0) return false;
  }
  return true;
}

std::vector<std::pair<Index, Index>> find_duplicates_by_sorting(const std::vector<Vec3>& points) {
  std::vector<Index> ids(points.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<Index>(i);
  auto less = [&](Index a, Index b) {
    const Vec3& p = points[a];
    const Vec3& q = points[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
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

}  // namespace

void make_initial_tet(Tetrahedralisation& tet, Index a, Index b, Index c, Index d) {
  const int o = orient3d(tet.points[a], tet.points[b], tet.points[c], tet.points[d]);
  REBAY_CHECK(o != 0, "make_initial_tet: the four points are coplanar");
  if (o < 0) std::swap(c, d);
  const Index first = tet.allocate_tet();
  const Index v[4] = {a, b, c, d};
  const Index none[4] = {kNone, kNone, kNone, kNone};
  tet.set_tet(first, v, none);
  for (int k = 0; k < 4; ++k) {
    // Ghost beyond face k: the face counter-clockwise seen from outside, then the infinite vertex.
    const Index g = tet.allocate_tet();
    const Index gv[4] = {v[kTetFace[k][0]], v[kTetFace[k][1]], v[kTetFace[k][2]], kInfinite};
    tet.set_tet(g, gv, none);
  }
  link_tets_by_faces(tet);
}

TetDelaunayResult delaunay_tetrahedralise(std::vector<Vec3> points) {
  TetDelaunayResult result;
  const Index n = static_cast<Index>(points.size());
  // Insert in BRIO order, with the points stored in that order while tetrahedralising so that
  // consecutive insertions touch neighbouring memory; vertex ids are mapped back at the end.
  const std::vector<Index> order = brio_order(std::span<const Vec3>(points));
  Tetrahedralisation& tet = result.tet;
  tet.points.resize(points.size());
  for (Index i = 0; i < n; ++i) tet.points[i] = points[order[i]];

  // The first four points in insertion order that span a tetrahedron.
  Index i1 = kNone, i2 = kNone, i3 = kNone;
  for (Index i = 1; i < n && i1 == kNone; ++i)
    if (tet.points[i] != tet.points[0]) i1 = i;
  for (Index i = (i1 == kNone ? n : i1 + 1); i < n && i2 == kNone; ++i)
    if (!collinear(tet.points[0], tet.points[i1], tet.points[i])) i2 = i;
  for (Index i = (i2 == kNone ? n : i2 + 1); i < n && i3 == kNone; ++i)
    if (orient3d(tet.points[0], tet.points[i1], tet.points[i2], tet.points[i]) != 0) i3 = i;
  if (i3 == kNone) {
    result.dimension = i1 == kNone ? 0 : i2 == kNone ? 1 : 2;
    tet.points = std::move(points);
    result.duplicates = find_duplicates_by_sorting(tet.points);
    return result;
  }
  // About 6.5 tetrahedra per point, plus the ghosts.
  const std::size_t expected = 7 * static_cast<std::size_t>(n) + 64;
  tet.tet2vert.reserve(4 * expected);
  tet.tet2tet.reserve(4 * expected);
  make_initial_tet(tet, 0, i1, i2, i3);
  TetInserter inserter(tet);
  Index hint = 0;
  for (Index i = 1; i < n; ++i) {
    if (i == i1 || i == i2 || i == i3) continue;
    const InsertResult r = inserter.insert(i, hint);
    if (r.status == InsertStatus::kDuplicate) {
      result.duplicates.emplace_back(order[i], order[r.other]);
    } else {
      hint = inserter.last_tet();
    }
  }
  for (Index& v : tet.tet2vert)
    if (v >= 0) v = order[v];
  tet.points = std::move(points);
  std::sort(result.duplicates.begin(), result.duplicates.end());
  return result;
}

}  // namespace rebay
