#include "rebay/boundary_triangulation.hpp"

#include <cmath>
#include <deque>

#include "core/error.hpp"
#include "delaunay/bowyer_watson.hpp"
#include "delaunay/delaunay.hpp"
#include "mesh/star.hpp"

namespace rebay {

namespace {

// Vertices where two boundary edges meet at an angle below 60 degrees (inside the domain).
std::vector<std::uint8_t> find_sharp_corners(const BoundaryMesh& bm) {
  std::vector<Index> incoming(bm.points.size(), kNone);
  for (std::size_t e = 0; e < bm.edges.size(); ++e) incoming[bm.edges[e].b] = static_cast<Index>(e);
  std::vector<std::uint8_t> sharp(bm.points.size(), 0);
  for (const BoundaryEdge& out : bm.edges) {
    const BoundaryEdge& in = bm.edges[incoming[out.a]];
    const Vec2 u = (bm.points[in.a] - bm.points[out.a]).normalized();
    const Vec2 w = (bm.points[out.b] - bm.points[out.a]).normalized();
    // Interior angle from w counter-clockwise to u (the domain is on the left of out).
    double angle = std::atan2(w.x() * u.y() - w.y() * u.x(), w.dot(u));
    if (angle < 0) angle += 2 * M_PI;
    if (angle < M_PI / 3) sharp[out.a] = 1;
  }
  return sharp;
}

// Parameter on edge e's piece of the point at distance d from the edge's endpoint `from_a ? a : b`
// (bisection; the distance grows monotonically along a short edge near a corner).
double parameter_at_distance(const BoundaryMesh& bm, const BoundaryEdge& e, bool from_a, double d) {
  const CurvePiece& piece = bm.pieces[e.piece];
  const Vec2 origin = bm.points[from_a ? e.a : e.b];
  double lo = from_a ? e.s_a : e.s_b, hi = from_a ? e.s_b : e.s_a;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((piece.eval(mid) - origin).norm() < d) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

PlanarMesh triangulate_boundary(BoundaryMesh boundary) {
  PlanarMesh mesh;
  DelaunayResult dt = delaunay_triangulate(boundary.points);
  REBAY_CHECK(dt.dimension == 2, "the boundary points are collinear: the domain has no area");
  if (!dt.duplicates.empty()) {
    const Vec2& p = boundary.points[dt.duplicates[0].first];
    REBAY_FAIL("curves '" << boundary.loop_names[boundary.vert2loop[dt.duplicates[0].first]] << "' and '"
                          << boundary.loop_names[boundary.vert2loop[dt.duplicates[0].second]]
                          << "' share the point (" << p.x() << ", " << p.y() << "); boundaries must not touch");
  }
  mesh.tri = std::move(dt.tri);
  Triangulation& tri = mesh.tri;
  tri.build_vert2tri();
  mesh.boundary = std::move(boundary);
  BoundaryMesh& bm = mesh.boundary;
  std::vector<std::uint8_t> sharp = find_sharp_corners(bm);

  // Step 2: recover every missing edge by splitting it on its curve, until all are present. A split
  // point's cavity may delete an edge recovered earlier, so when the queue runs dry every edge is
  // checked again (and the queue refilled with the missing ones) until none is missing.
  BowyerWatson inserter(tri);
  std::deque<Index> work;
  for (std::size_t e = 0; e < bm.edges.size(); ++e) work.push_back(static_cast<Index>(e));
  const std::size_t max_insertions = 64 * bm.edges.size() + 10000;
  std::size_t insertions = 0;
  for (;;) {
    if (work.empty()) {
      for (std::size_t e = 0; e < bm.edges.size(); ++e) {
        int slot = 0;
        if (find_directed_edge(tri, bm.edges[e].a, bm.edges[e].b, slot) == kNone) work.push_back(static_cast<Index>(e));
      }
      if (work.empty()) break;
    }
    const Index ei = work.front();
    work.pop_front();
    const BoundaryEdge e = bm.edges[ei];
    int slot = 0;
    if (find_directed_edge(tri, e.a, e.b, slot) != kNone) continue;
    const Vec2 pa = bm.points[e.a], pb = bm.points[e.b];
    if (++insertions > max_insertions) {
      REBAY_FAIL("boundary recovery did not converge near (" << pa.x() << ", " << pa.y() << ") on curve '"
                                                             << bm.loop_names[bm.piece2loop[e.piece]]
                                                             << "'; is a boundary too close to another?");
    }
    double s = 0.5 * (e.s_a + e.s_b);
    if (sharp[e.a] != sharp[e.b]) {
      const double length = (pb - pa).norm();
      const double d = std::exp2(std::round(std::log2(0.5 * length)));
      s = parameter_at_distance(bm, e, sharp[e.a] != 0, d);
    }
    const Vec2 x = bm.pieces[e.piece].eval(s);
    REBAY_CHECK(x != pa && x != pb, "boundary recovery: edge near (" << pa.x() << ", " << pa.y()
                                                                     << ") cannot be split further");
    const Index v = tri.num_vertices();
    tri.points.push_back(x);
    bm.points.push_back(x);
    bm.vert2loop.push_back(bm.piece2loop[e.piece]);
    sharp.push_back(0);
    const InsertResult r = inserter.insert(v, tri.vert2tri[e.a]);
    REBAY_CHECK(r.status == InsertStatus::kInserted,
                "boundary recovery: the split point (" << x.x() << ", " << x.y() << ") of curve '"
                                                       << bm.loop_names[bm.piece2loop[e.piece]]
                                                       << "' coincides with another boundary point");
    bm.edges[ei] = {e.a, v, e.piece, e.s_a, s};
    bm.edges.push_back({v, e.b, e.piece, s, e.s_b});
    work.push_back(ei);
    work.push_back(static_cast<Index>(bm.edges.size()) - 1);
  }
  mesh.recovery_points = static_cast<Index>(insertions);
  mesh.vert_on_boundary.assign(tri.points.size(), 1);
  mark_boundary_and_classify(mesh);
  return mesh;
}

void mark_boundary_and_classify(PlanarMesh& mesh) {
  Triangulation& tri = mesh.tri;
  tri.tri2flags.assign(static_cast<std::size_t>(tri.num_triangles()), 0);
  for (const BoundaryEdge& e : mesh.boundary.edges) {
    int slot = 0;
    const Index t = find_directed_edge(tri, e.a, e.b, slot);
    REBAY_CHECK(t != kNone, "internal: boundary edge (" << e.a << ", " << e.b << ") is missing");
    const Index n = tri.tri2tri[3 * t + slot];
    tri.tri2flags[t] |= kConstrainedEdgeFlag[slot];
    tri.tri2flags[n] |= kConstrainedEdgeFlag[tri.slot_of_neighbour(n, t)];
  }
  // Flood fill from the ghosts (exterior); crossing a boundary edge toggles inside / outside.
  std::vector<std::int8_t> side(static_cast<std::size_t>(tri.num_triangles()), -1);
  std::vector<Index> stack;
  for (Index t = 0; t < tri.num_triangles(); ++t) {
    if (tri.is_dead(t) || !tri.is_ghost(t) || side[t] >= 0) continue;
    side[t] = 0;
    stack.push_back(t);
    while (!stack.empty()) {
      const Index u = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const Index n = tri.tri2tri[3 * u + k];
        const std::int8_t s = static_cast<std::int8_t>(side[u] ^ (tri.is_constrained(u, k) ? 1 : 0));
        if (side[n] < 0) {
          side[n] = s;
          stack.push_back(n);
        } else {
          REBAY_CHECK(side[n] == s, "internal: inconsistent inside/outside classification");
        }
      }
    }
  }
  for (Index t = 0; t < tri.num_triangles(); ++t) {
    if (tri.is_dead(t)) continue;
    if (side[t] != 1) tri.tri2flags[t] |= kExteriorFlag;
  }
  // The domain lies left of every boundary edge: the triangle there must be interior.
  for (const BoundaryEdge& e : mesh.boundary.edges) {
    int slot = 0;
    const Index t = find_directed_edge(tri, e.a, e.b, slot);
    REBAY_CHECK(!tri.is_exterior(t), "internal: boundary edge (" << e.a << ", " << e.b
                                                                  << ") has the domain on its right");
  }
}

}  // namespace rebay
