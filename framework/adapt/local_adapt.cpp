#include "adapt/local_adapt.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <unordered_set>

#include "core/error.hpp"
#include "delaunay/bowyer_watson.hpp"
#include "geometry/predicates.hpp"
#include "mesh/star.hpp"
#include "delaunay/edge_flip.hpp"
#include "geometry/triangle_geometry.hpp"
#include "rebay/smoothing.hpp"

namespace rebay {

namespace {

// A triangle by its sorted vertex triple, for counting what survives a cycle.
struct TriangleKey {
  Index a, b, c;
  bool operator==(const TriangleKey&) const = default;
};
struct TriangleKeyHash {
  std::size_t operator()(const TriangleKey& k) const {
    return (static_cast<std::size_t>(k.a) * 73856093u) ^ (static_cast<std::size_t>(k.b) * 19349663u) ^
           (static_cast<std::size_t>(k.c) * 83492791u);
  }
};
TriangleKey key_of(const Triangulation& tri, Index t) {
  Index v[3] = {tri.vertex(t, 0), tri.vertex(t, 1), tri.vertex(t, 2)};
  std::sort(v, v + 3);
  return {v[0], v[1], v[2]};
}
bool interior(const Triangulation& tri, Index t) { return tri.is_real(t) && !tri.is_exterior(t); }

// ---- 1. coarsening: Delaunay removal of an interior vertex ----

// The star of v as its CCW polygon u_0..u_{d-1}; for each polygon edge (u_i, u_{i+1}) the triangle
// outside it, that triangle's slot facing it, and whether the edge is constrained.
struct Star {
  std::vector<Index> ring, outside, triangles;
  std::vector<int> outside_slot;
  std::vector<std::uint8_t> constrained;
};

// Triangle i of the star is (v, ring[i], ring[i+1]). With allow_exterior, exterior (but not ghost)
// triangles belong to the star too: the star of a boundary vertex.
bool gather_star(const Triangulation& tri, Index v, Star& star, bool allow_exterior = false) {
  star.ring.clear(), star.outside.clear(), star.outside_slot.clear(), star.constrained.clear(), star.triangles.clear();
  // Walk counter-clockwise: from (v, a, b) to the triangle across edge (v, b) (the edge opposite a).
  const Index start = tri.vert2tri[v];
  Index t = start;
  do {
    if (allow_exterior ? !tri.is_real(t) : !interior(tri, t)) return false;
    const int k = tri.slot_of_vertex(t, v);
    star.triangles.push_back(t);
    star.ring.push_back(tri.vertex(t, next3(k)));
    const Index n = tri.neighbour(t, k);
    star.outside.push_back(n);
    star.outside_slot.push_back(tri.slot_of_neighbour(n, t));
    star.constrained.push_back(tri.is_constrained(t, k) ? 1 : 0);
    t = tri.neighbour(t, next3(k));
    if (star.triangles.size() > 64) return false;  // an unusually high degree: leave it
  } while (t != start);
  return star.ring.size() >= 3;
}

// Clips `poly` (ring positions, CCW) into Delaunay ears (an ear whose circumcircle holds no other
// polygon vertex; one always exists in the star-shaped hole of a Delaunay vertex removal) appended
// to `ears`. Returns false if no valid ear sequence is found.
bool clip_ears(const Triangulation& tri, const Star& star, std::vector<std::size_t> poly,
               std::vector<std::array<std::size_t, 3>>& ears) {
  while (poly.size() > 3) {
    bool found = false;
    for (std::size_t i = 0; i < poly.size() && !found; ++i) {
      const std::size_t ia = poly[(i + poly.size() - 1) % poly.size()], ib = poly[i], ic = poly[(i + 1) % poly.size()];
      const Vec2 &a = tri.points[star.ring[ia]], &b = tri.points[star.ring[ib]], &c = tri.points[star.ring[ic]];
      if (orient2d(a, b, c) <= 0) continue;
      bool empty = true;
      for (std::size_t j : poly) {
        if (j == ia || j == ib || j == ic) continue;
        if (incircle(a, b, c, tri.points[star.ring[j]]) > 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      ears.push_back({ia, ib, ic});
      poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(i));
      found = true;
    }
    if (!found) return false;
  }
  if (orient2d(tri.points[star.ring[poly[0]]], tri.points[star.ring[poly[1]]], tri.points[star.ring[poly[2]]]) <= 0)
    return false;
  ears.push_back({poly[0], poly[1], poly[2]});
  return true;
}

// Removes v (its star in `star`, from gather_star) and retriangulates the hole by Delaunay ears.
// chord = 0: an interior vertex, the whole star polygon. chord = j > 0: a boundary vertex with
// ring[0] = y and ring[j] = x for its boundary edges x -> v -> y; the hole is split by the new
// boundary edge x -> y into the domain side (ring 0..j) and the exterior side (ring j..d-1, 0), each
// triangulated on its own, and x -> y is constrained. Returns false (nothing changed) on failure.
bool remove_vertex(Triangulation& tri, Index v, Star& star, std::size_t chord = 0) {
  const std::size_t d = star.ring.size();
  std::vector<std::array<std::size_t, 3>> ears;
  std::size_t exterior_from = d;  // ears[k] with k >= exterior_from are exterior
  if (chord == 0) {
    std::vector<std::size_t> poly(d);
    for (std::size_t i = 0; i < d; ++i) poly[i] = i;
    if (!clip_ears(tri, star, std::move(poly), ears)) return false;
  } else {
    std::vector<std::size_t> inner, outer;
    for (std::size_t i = 0; i <= chord; ++i) inner.push_back(i);
    for (std::size_t i = chord; i < d; ++i) outer.push_back(i);
    outer.push_back(0);
    // A side of a single star triangle has no ear: the chord is then that triangle's far edge.
    if (inner.size() >= 3 && !clip_ears(tri, star, std::move(inner), ears)) return false;
    exterior_from = ears.size();
    if (outer.size() >= 3 && !clip_ears(tri, star, std::move(outer), ears)) return false;
  }
  auto is_chord = [&](std::size_t p, std::size_t q) { return chord > 0 && ((p == chord && q == 0) || (p == 0 && q == chord)); };
  // d - 2 new triangles in the first star slots; the last two slots are freed.
  const std::size_t m = ears.size();
  std::vector<Index> slot(m);
  for (std::size_t e = 0; e < m; ++e) slot[e] = star.triangles[e];
  // Neighbours: polygon edges (i, i+1 mod d) face outside; the others are shared by two ears.
  for (std::size_t e = 0; e < m; ++e) {
    const auto& ear = ears[e];
    Index nbr[3];
    std::uint8_t flags = 0;
    for (int k = 0; k < 3; ++k) {
      const std::size_t p = ear[next3(k)], q = ear[prev3(k)];  // edge opposite ear[k], from p to q
      if ((p + 1) % d == q) {
        nbr[k] = star.outside[p];
        if (star.constrained[p] || is_chord(p, q)) flags = static_cast<std::uint8_t>(flags | kConstrainedEdgeFlag[k]);
      } else {
        if (is_chord(p, q)) flags = static_cast<std::uint8_t>(flags | kConstrainedEdgeFlag[k]);
        nbr[k] = kNone;
        for (std::size_t f = 0; f < m && nbr[k] == kNone; ++f) {
          if (f == e) continue;
          for (int j = 0; j < 3; ++j)
            if (ears[f][next3(j)] == q && ears[f][prev3(j)] == p) nbr[k] = slot[f];
        }
        REBAY_CHECK(nbr[k] != kNone, "internal: vertex removal left an unmatched edge");
      }
    }
    tri.set_triangle(slot[e], star.ring[ear[0]], star.ring[ear[1]], star.ring[ear[2]], nbr[0], nbr[1], nbr[2]);
    if (e >= exterior_from) flags = static_cast<std::uint8_t>(flags | kExteriorFlag);
    tri.tri2flags[slot[e]] = flags;
    for (int k = 0; k < 3; ++k) {
      const std::size_t p = ear[next3(k)], q = ear[prev3(k)];
      if ((p + 1) % d == q) {
        tri.tri2tri[3 * star.outside[p] + star.outside_slot[p]] = slot[e];
        if (is_chord(p, q)) tri.tri2flags[star.outside[p]] |= kConstrainedEdgeFlag[star.outside_slot[p]];
      }
      tri.vert2tri[star.ring[ear[k]]] = slot[e];
    }
  }
  for (std::size_t e = m; e < star.triangles.size(); ++e) tri.free_triangle(star.triangles[e]);
  tri.vert2tri[v] = kNone;
  return true;
}

std::int64_t coarsen(PlanarMesh& mesh, const std::vector<double>& h, const AdaptOptions& options,
                     std::vector<std::uint8_t>& removed, std::vector<std::uint8_t>& touched) {
  Triangulation& tri = mesh.tri;
  std::int64_t count = 0;
  Star star;
  std::vector<std::uint8_t> blocked;
  // The first sweep looks at every vertex; a later one only at the neighbours of the vertices the
  // previous sweep removed (no other star changed).
  std::vector<Index> candidates(static_cast<std::size_t>(tri.num_vertices())), next;
  for (Index v = 0; v < tri.num_vertices(); ++v) candidates[static_cast<std::size_t>(v)] = v;
  blocked.assign(tri.points.size(), 0);
  for (int sweep = 0; sweep < options.coarsen_sweeps; ++sweep) {
    std::int64_t this_sweep = 0;
    next.clear();
    for (Index v : candidates) {
      if (mesh.vert_on_boundary[v] || removed[v] || blocked[v] || tri.vert2tri[v] == kNone) continue;
      if (!gather_star(tri, v, star)) continue;
      const double limit2 = h[v] * h[v] / (options.coarsen_factor * options.coarsen_factor);
      bool too_fine = true;
      for (Index u : star.ring) too_fine = too_fine && (tri.points[u] - tri.points[v]).squaredNorm() < limit2;
      if (!too_fine) continue;
      const std::vector<Index> ring = star.ring;
      if (!remove_vertex(tri, v, star)) continue;
      removed[v] = 1;
      ++this_sweep;
      for (Index u : ring) {
        if (!blocked[u]) next.push_back(u);
        blocked[u] = 1, touched[u] = 1;  // an independent set per sweep
      }
    }
    count += this_sweep;
    if (this_sweep == 0) break;
    for (Index u : next) blocked[u] = 0;
    std::sort(next.begin(), next.end());
    candidates.swap(next);
  }
  return count;
}

// ---- 1b. coarsening on the boundary: a vertex is removed along its curve ----

// A boundary vertex v between the edges x -> v -> y of one curve piece (not a piece end or corner)
// whose two boundary edges are shorter than h / coarsen_factor is removed; x -> y becomes the boundary edge
// (its curve parameters s_x, s_y). Conditions that keep the two halves of the hole simple: the
// domain-side ring vertices lie strictly left of x -> y, the exterior-side ones strictly right, and
// no ghost triangle in the star (vertices on the convex hull, such as a
// convex outer boundary, stay). The merged edge must not be long enough to be split again.
std::int64_t coarsen_boundary(PlanarMesh& mesh, const SizeField& size, const std::vector<double>& h,
                              const AdaptOptions& options, std::vector<std::uint8_t>& removed,
                              std::vector<std::uint8_t>& touched) {
  Triangulation& tri = mesh.tri;
  BoundaryMesh& bm = mesh.boundary;
  std::int64_t count = 0;
  Star star;
  std::vector<std::uint8_t> blocked, dead_edge;
  std::vector<Index> in_edge, out_edge;
  for (int sweep = 0; sweep < options.coarsen_sweeps; ++sweep) {
    blocked.assign(tri.points.size(), 0);
    in_edge.assign(tri.points.size(), kNone);
    out_edge.assign(tri.points.size(), kNone);
    dead_edge.assign(bm.edges.size(), 0);
    for (std::size_t e = 0; e < bm.edges.size(); ++e) {
      out_edge[bm.edges[e].a] = static_cast<Index>(e);
      in_edge[bm.edges[e].b] = static_cast<Index>(e);
    }
    std::int64_t this_sweep = 0;
    for (Index v = 0; v < tri.num_vertices(); ++v) {
      if (!mesh.vert_on_boundary[v] || removed[v] || blocked[v] || tri.vert2tri[v] == kNone) continue;
      const Index ei = in_edge[v], eo = out_edge[v];
      if (ei == kNone || eo == kNone || dead_edge[ei] || dead_edge[eo]) continue;
      const BoundaryEdge a = bm.edges[ei], b = bm.edges[eo];
      if (a.piece != b.piece || a.s_b != b.s_a || a.a == b.b) continue;
      const Index x = a.a, y = b.b;
      if (blocked[x] || blocked[y]) continue;
      const double limit = h[v] / options.coarsen_factor;
      if ((tri.points[x] - tri.points[v]).norm() >= limit || (tri.points[y] - tri.points[v]).norm() >= limit) continue;
      const double s_mid = 0.5 * (a.s_a + b.s_b);
      const double h_merged = std::min({h[x], size.size(bm.pieces[a.piece].eval(s_mid)), h[y]});
      if ((tri.points[y] - tri.points[x]).norm() > 0.95 * options.split_factor * h_merged) continue;
      if (!gather_star(tri, v, star, true)) continue;
      // Rotate the star so that ring[0] = y; then ring[j] = x.
      const auto it = std::find(star.ring.begin(), star.ring.end(), y);
      if (it == star.ring.end()) continue;
      const auto shift = it - star.ring.begin();
      std::rotate(star.ring.begin(), it, star.ring.end());
      std::rotate(star.outside.begin(), star.outside.begin() + shift, star.outside.end());
      std::rotate(star.outside_slot.begin(), star.outside_slot.begin() + shift, star.outside_slot.end());
      std::rotate(star.constrained.begin(), star.constrained.begin() + shift, star.constrained.end());
      std::rotate(star.triangles.begin(), star.triangles.begin() + shift, star.triangles.end());
      const std::size_t d = star.ring.size();
      const std::size_t j = static_cast<std::size_t>(std::find(star.ring.begin(), star.ring.end(), x) - star.ring.begin());
      bool ok = true;
      for (std::size_t i = 0; i < d && ok; ++i) {
        const bool inner = i < j;  // triangle i = (v, ring[i], ring[i+1]) lies in the domain
        ok = tri.is_exterior(star.triangles[i]) != inner;
        if (ok && i != 0 && i != j) {
          const int side = orient2d(tri.points[x], tri.points[y], tri.points[star.ring[i]]);
          ok = inner ? side > 0 : side < 0;
        }
      }
      if (!ok) continue;
      const std::vector<Index> ring = star.ring;
      if (!remove_vertex(tri, v, star, j)) continue;
      removed[v] = 1;
      bm.edges[ei] = {x, y, a.piece, a.s_a, b.s_b};
      dead_edge[eo] = 1;
      in_edge[y] = ei;
      ++this_sweep;
      for (Index u : ring) blocked[u] = 1, touched[u] = 1;
    }
    std::size_t kept = 0;
    for (std::size_t e = 0; e < bm.edges.size(); ++e)
      if (!dead_edge[e]) bm.edges[kept++] = bm.edges[e];
    bm.edges.resize(kept);
    count += this_sweep;
    if (this_sweep == 0) break;
  }
  return count;
}

// ---- 2. boundary edges too long for the new size are split on their curve ----

// Interior vertices encroaching on a boundary edge a -> b (inside its diametral circle, seen as the
// vertex opposite the edge) are removed. Left in place, the triangle on the edge is obtuse with its
// circumcentre outside the domain; if the new size makes it active, section 6.2 puts the point
// close to the edge, and the resumed front runs into a cascade of ever thinner triangles. (A mesh
// made from scratch has no such triangles: the front built them at the size of the boundary.)
std::int64_t unencroach(PlanarMesh& mesh, const BoundaryEdge& e, std::vector<std::uint8_t>& removed,
                        std::vector<std::uint8_t>& touched) {
  Triangulation& tri = mesh.tri;
  const Vec2 pa = tri.points[e.a], pb = tri.points[e.b];
  Star star;
  std::int64_t count = 0;
  for (int guard = 0; guard < 32; ++guard) {
    int slot = 0;
    const Index t = find_directed_edge(tri, e.a, e.b, slot);
    if (t == kNone) break;
    const Index p = tri.vertex(t, slot);
    const Vec2 q = tri.points[p];
    if (mesh.vert_on_boundary[p] || (pa - q).dot(pb - q) >= 0.0) break;
    if (!gather_star(tri, p, star)) break;
    const std::vector<Index> ring = star.ring;
    if (!remove_vertex(tri, p, star)) break;
    removed[p] = 1;
    ++count;
    for (Index u : ring) touched[u] = 1;
  }
  return count;
}

// Edges longer than split_factor times the smallest size at their ends and middle are split at the
// curve point of their middle parameter. split_factor must stay below 2 / sqrt(3): a longer front
// edge than twice the prescribed circumradius cannot get its triangle.
std::int64_t split_boundary(PlanarMesh& mesh, const SizeField& size, std::vector<double>& h_of,
                            const AdaptOptions& options, std::vector<std::uint8_t>& removed,
                            std::vector<std::uint8_t>& touched) {
  Triangulation& tri = mesh.tri;
  BoundaryMesh& bm = mesh.boundary;
  BowyerWatson inserter(tri);
  std::deque<Index> work;
  for (std::size_t e = 0; e < bm.edges.size(); ++e) work.push_back(static_cast<Index>(e));
  std::int64_t splits = 0;
  const std::size_t max_splits = 64 * bm.edges.size() + 100000;
  while (!work.empty() && static_cast<std::size_t>(splits) < max_splits) {
    const Index ei = work.front();
    work.pop_front();
    const BoundaryEdge e = bm.edges[ei];
    const Vec2 pa = tri.points[e.a], pb = tri.points[e.b];
    const double s = 0.5 * (e.s_a + e.s_b);
    const Vec2 x_curve = bm.pieces[e.piece].eval(s);
    const double h_mid = size.size(x_curve);
    const double h = std::min({h_of[e.a], h_mid, h_of[e.b]});
    if ((pb - pa).norm() <= options.split_factor * h) continue;
    int slot = 0;
    unencroach(mesh, e, removed, touched);
    const Index inside = find_directed_edge(tri, e.a, e.b, slot);
    if (inside == kNone) continue;
    const Index outside = tri.neighbour(inside, slot);
    inserter.set_crossable_edge(e.a, e.b);
    const Index v = tri.num_vertices();
    tri.points.push_back(x_curve);
    auto cavity_ok = [&](const Vec2& x) {
      tri.points.back() = x;
      if (x == pa || x == pb || !inserter.find_cavity(x, inside, CavityRule::kStopAtConstraints)) return false;
      const auto cavity = inserter.deleted_triangles();
      return std::find(cavity.begin(), cavity.end(), inside) != cavity.end() &&
             std::find(cavity.begin(), cavity.end(), outside) != cavity.end();
    };
    bool ok = cavity_ok(x_curve);
    // On a straight piece the exterior triangle beyond the edge is flat (its circumcircle reaches the
    // domain side by less than the rounding of the curve point): the point moves outward by a few
    // ulps of the edge length, which keeps the boundary straight to 1e-12.
    const Vec2 out(pb.y() - pa.y(), pa.x() - pb.x());
    for (double eps = 1e-15; !ok && orient2d(pa, pb, x_curve) >= 0 && eps < 1e-12; eps *= 8.0)
      ok = cavity_ok(x_curve + eps * out);
    const Vec2 x = tri.points.back();
    inserter.set_crossable_edge(kNone, kNone);
    if (!ok) {
      tri.points.pop_back();
      continue;
    }
    inserter.retriangulate_cavity(v);
    h_of.push_back(x == x_curve ? h_mid : size.size(x));
    removed.push_back(0);
    touched.push_back(1);
    mesh.vert_on_boundary.push_back(1);
    bm.points.push_back(x);
    bm.vert2loop.push_back(bm.piece2loop[e.piece]);
    bm.edges[ei] = {e.a, v, e.piece, e.s_a, s};
    bm.edges.push_back({v, e.b, e.piece, s, e.s_b});
    // The two halves are constrained at once, so later cavities respect them.
    for (const auto& [a, b] : {std::pair{e.a, v}, std::pair{v, e.b}}) {
      int k = 0;
      const Index t = find_directed_edge(tri, a, b, k);
      REBAY_CHECK(t != kNone, "internal: a split boundary edge is missing");
      const Index n = tri.neighbour(t, k);
      tri.tri2flags[t] |= kConstrainedEdgeFlag[k];
      tri.tri2flags[n] |= kConstrainedEdgeFlag[tri.slot_of_neighbour(n, t)];
    }
    ++splits;
    work.push_back(ei);
    work.push_back(static_cast<Index>(bm.edges.size()) - 1);
  }
  return splits;
}

// ---- 4. smoothing (section 7.1) of the given vertices only ----

// Jacobi sweeps moving each vertex of `movable` (interior ones) to the mean of its neighbours, a
// move undone where a triangle of its star would be inverted or flat; then the Delaunay property is
// restored by flips around the moved vertices. Touches only the stars of `movable`.
void smooth_locally(PlanarMesh& mesh, const std::vector<Index>& movable, int passes, bool flip) {
  Triangulation& tri = mesh.tri;
  std::vector<Index> verts;
  for (Index v : movable)
    if (!mesh.vert_on_boundary[v] && tri.vert2tri[v] != kNone) verts.push_back(v);
  std::vector<Vec2> target(verts.size()), old(verts.size());
  std::vector<std::uint8_t> moved(verts.size());
  std::vector<Index> seeds;
  for (int pass = 0; pass < passes; ++pass) {
    for (std::size_t i = 0; i < verts.size(); ++i) {
      Vec2 sum = Vec2::Zero();
      int n = 0;
      for_each_in_star(tri, verts[i], [&](Index t, int k) {
        sum += tri.points[tri.vertex(t, next3(k))];
        ++n;
        return false;
      });
      target[i] = sum / n;
    }
    for (std::size_t i = 0; i < verts.size(); ++i) {
      old[i] = tri.points[verts[i]];
      moved[i] = target[i] != old[i];
      tri.points[verts[i]] = target[i];
    }
    // Undo moves around inverted or flat triangles until every triangle around a moved vertex is CCW.
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t i = 0; i < verts.size(); ++i) {
        if (!moved[i]) continue;
        const bool bad = for_each_in_star(tri, verts[i], [&](Index t, int) {
          return orient2d(tri.points[tri.vertex(t, 0)], tri.points[tri.vertex(t, 1)], tri.points[tri.vertex(t, 2)]) <= 0;
        });
        if (!bad) continue;
        // Undo this vertex; a moved neighbour that caused it is undone when its own star is checked.
        tri.points[verts[i]] = old[i];
        moved[i] = 0;
        changed = true;
      }
    }
    for (std::size_t i = 0; i < verts.size(); ++i)
      if (moved[i]) seeds.push_back(tri.vert2tri[verts[i]]);
  }
  if (flip && !seeds.empty()) {
    std::vector<Index> star_seeds;
    for (Index v : verts)
      for_each_in_star(tri, v, [&](Index t, int) {
        if (tri.is_real(t) && !tri.is_exterior(t)) star_seeds.push_back(t);
        return false;
      });
    restore_delaunay(tri, star_seeds);
  }
}

}  // namespace

AdaptStats adapt_mesh(PlanarMesh& mesh, const SizeField& size, const AdaptOptions& options,
                      std::vector<std::uint8_t>* vertex_status) {
  const auto t0 = std::chrono::steady_clock::now();
  Triangulation& tri = mesh.tri;
  AdaptStats stats;
  if (tri.vert2tri.size() != tri.points.size()) tri.build_vert2tri();
  std::unordered_set<TriangleKey, TriangleKeyHash> before;
  const Index old_vertices = tri.num_vertices();
  std::vector<Vec2> old_points;
  if (options.count_kept) {
    for (Index t = 0; t < tri.num_triangles(); ++t)
      if (interior(tri, t)) before.insert(key_of(tri, t));
    old_points = tri.points;
  }
  std::vector<std::uint8_t> removed(tri.points.size(), 0), touched(tri.points.size(), 0);

  auto lap = [last = t0]() mutable {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last).count();
    last = now;
    return s;
  };
  // The target at every vertex, once (the only size queries proportional to the whole mesh; a
  // nodal field answers them at its own nodes without a search).
  std::vector<double> h(tri.points.size(), 0.0);
  for (Index v = 0; v < tri.num_vertices(); ++v)
    if (tri.vert2tri[v] != kNone) h[v] = size.size(tri.points[v]);
  if (options.coarsen_boundary) stats.boundary_removed = coarsen_boundary(mesh, size, h, options, removed, touched);
  stats.removed = coarsen(mesh, h, options, removed, touched);
  stats.seconds_coarsen = lap();
  stats.boundary_splits = split_boundary(mesh, size, h, options, removed, touched);
  for (std::size_t e = 0; e < mesh.boundary.edges.size(); ++e)
    stats.removed += unencroach(mesh, mesh.boundary.edges[e], removed, touched);
  mark_boundary_and_classify(mesh);

  // Section 6, step 3, from the cached sizes: f at a triangle is that of the mean of its vertices'
  // h (for a P1 field on the old mesh exactly f at the centroid of a triangle that was there). A
  // triangle stays accepted while rho < keep_delta * f (hysteresis: keep_delta >= delta, so a
  // triangle the last cycle accepted is not redone for a small change of the target).
  std::vector<std::uint8_t> accepted(static_cast<std::size_t>(tri.num_triangles()), 0);
  std::vector<double> f(static_cast<std::size_t>(tri.num_triangles()), 0.0);
  const double keep = std::max(options.keep_delta, options.mesher.delta);
  for (Index t = 0; t < tri.num_triangles(); ++t) {
    if (!interior(tri, t)) continue;
    const Index* v = &tri.tri2vert[3 * t];
    const Vec2 &a = tri.points[v[0]], &b = tri.points[v[1]], &c = tri.points[v[2]];
    f[t] = circumradius_from_edge_length((h[v[0]] + h[v[1]] + h[v[2]]) / 3.0);
    accepted[t] = circumradius(a, b, c) < keep * f[t] ? 1 : 0;
  }
  stats.seconds_boundary = lap();

  MesherOptions refine = options.mesher;
  refine.smoothing_passes = 0;
  const MesherStats ms = generate_interior(mesh, size, refine, InitialClassification{&accepted, &f});
  stats.inserted = ms.inserted;
  stats.seconds_front = lap();

  // Smooth only what this cycle changed: the new interior vertices, the kept ones whose star lost a
  // vertex (coarsening) and, with smooth_kept_neighbours, the kept ones next to new ones. Every other
  // vertex stays where it is, so the triangles between them are carried over unchanged.
  std::vector<Index> movable;
  if (options.smooth_kept_neighbours)
    for (Index v = old_vertices; v < tri.num_vertices(); ++v)
      if (tri.vert2tri[v] != kNone)
        for_each_in_star(tri, v, [&](Index t, int k) {
          const Index u = tri.vertex(t, next3(k));
          if (u >= 0 && u < old_vertices) touched[u] = 1;
          return false;
        });
  for (Index v = 0; v < tri.num_vertices(); ++v)
    if (v >= old_vertices ? tri.vert2tri[v] != kNone : (touched[v] && !removed[v])) movable.push_back(v);
  if (options.mesher.smoothing_passes > 0)
    smooth_locally(mesh, movable, options.mesher.smoothing_passes, options.mesher.flip_after_smoothing);
  stats.seconds_smooth = lap();

  if (options.count_kept) {
    // Kept: a triangle of the new mesh with the same three vertices, at the same positions, as a
    // triangle of the old mesh; counted over the new mesh's triangles.
    std::int64_t kept = 0, total = 0;
    for (Index t = 0; t < tri.num_triangles(); ++t) {
      if (!interior(tri, t)) continue;
      ++total;
      const Index* v = &tri.tri2vert[3 * t];
      bool same = v[0] < old_vertices && v[1] < old_vertices && v[2] < old_vertices;
      for (int k = 0; k < 3 && same; ++k) same = tri.points[v[k]] == old_points[v[k]];
      if (same && before.count(key_of(tri, t))) ++kept;
    }
    stats.kept_fraction = total == 0 ? 0.0 : static_cast<double>(kept) / static_cast<double>(total);
  }
  if (vertex_status) {
    vertex_status->assign(tri.points.size(), 0);
    for (Index v = 0; v < tri.num_vertices(); ++v)
      (*vertex_status)[v] = v >= old_vertices ? 1 : removed[v] ? 2 : 0;
  }
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace rebay
