#include "rebay/smoothing.hpp"

#include <algorithm>
#include <cmath>

#include "delaunay/edge_flip.hpp"
#include "geometry/predicates.hpp"
#include "geometry/triangle_geometry.hpp"

namespace rebay {

namespace {

// A sweep's move is undone where it makes a triangle's smallest angle smaller than this (degrees)
// and than it was, and its sigma worse too. Without the guard plain Laplacian smoothing now and
// then squeezes a triangle at an irregular vertex to 25-27 degrees on ellipse_uniform (sizes
// h = 0.018 ... 0.030, both front orders); with it none is below 32 degrees (docs/mesher.md).
constexpr double kGuardAngle = 30.0;

// sin^2 of the smallest angle of triangle abc: 4 A^2 / (l1^2 l2^2) with l1, l2 its two longest
// edges (the smallest angle is opposite the shortest edge, and sin = 2 A / (l1 l2) there).
double sin2_min_angle(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double la = (b - c).squaredNorm(), lb = (c - a).squaredNorm(), lc = (a - b).squaredNorm();
  const double twice_area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  const double shortest = std::min({la, lb, lc});
  const double product = la * lb * lc / shortest;
  return product > 0 ? twice_area * twice_area / product : 0.0;
}

}  // namespace

// Each sweep is a Jacobi update done as two passes over the triangle arrays (no star walks, so the
// memory access is sequential): accumulate every interior vertex's neighbours, move all vertices at
// once, then undo the moves of the vertices of any triangle that would be inverted or flat, until
// none is. Every neighbour of an interior vertex appears in two of its triangles, so summing the
// other two vertices of each triangle gives twice the neighbour sum and twice the degree.
// Vertices of exterior triangles are all boundary vertices (interior points are only inserted into
// interior cavities), so "not on the boundary" means the whole star is interior.
SmoothingResult laplacian_smooth(PlanarMesh& mesh, int passes, bool flip,
                                 const std::vector<std::uint8_t>* movable) {
  Triangulation& tri = mesh.tri;
  SmoothingResult result;
  const Index nv = tri.num_vertices();
  const Index nt = tri.num_triangles();
  std::vector<Vec2> sum(static_cast<std::size_t>(nv));
  std::vector<std::int32_t> count(static_cast<std::size_t>(nv));
  std::vector<Vec2> old(static_cast<std::size_t>(nv));
  std::vector<std::uint8_t> moved(static_cast<std::size_t>(nv));
  auto interior = [&](Index t) { return tri.is_real(t) && !tri.is_exterior(t); };
  const double guard = std::pow(std::sin(kGuardAngle * M_PI / 180.0), 2);
  for (int pass = 0; pass < passes; ++pass) {
    std::fill(sum.begin(), sum.end(), Vec2::Zero());
    std::fill(count.begin(), count.end(), 0);
    for (Index t = 0; t < nt; ++t) {
      if (!interior(t)) continue;
      const Index* v = &tri.tri2vert[3 * t];
      for (int k = 0; k < 3; ++k) {
        sum[v[k]] += tri.points[v[next3(k)]] + tri.points[v[prev3(k)]];
        count[v[k]] += 2;
      }
    }
    for (Index v = 0; v < nv; ++v) {
      moved[v] = 0;
      if (mesh.vert_on_boundary[v] || count[v] == 0) continue;
      if (movable && (v >= static_cast<Index>(movable->size()) || !(*movable)[v])) continue;
      old[v] = tri.points[v];
      const Vec2 target = sum[v] / count[v];
      if (target == old[v]) continue;
      tri.points[v] = target;
      moved[v] = 1;
    }
    // Undo moves around inverted or flat triangles until every interior triangle is strictly CCW,
    // and around triangles the sweep made worse by both measures while below kGuardAngle.
    for (bool changed = true; changed;) {
      changed = false;
      for (Index t = 0; t < nt; ++t) {
        if (!interior(t)) continue;
        const Index* v = &tri.tri2vert[3 * t];
        if (!(moved[v[0]] || moved[v[1]] || moved[v[2]])) continue;
        const Vec2 &a = tri.points[v[0]], &b = tri.points[v[1]], &c = tri.points[v[2]];
        if (orient2d(a, b, c) > 0) {
          const double now = sin2_min_angle(a, b, c);
          if (now >= guard) continue;
          auto before = [&](Index u) -> const Vec2& { return moved[u] ? old[u] : tri.points[u]; };
          const Vec2 &a0 = before(v[0]), &b0 = before(v[1]), &c0 = before(v[2]);
          if (now >= sin2_min_angle(a0, b0, c0) || sigma_quality(a, b, c) >= sigma_quality(a0, b0, c0)) continue;
        }
        for (int k = 0; k < 3; ++k) {
          if (moved[v[k]]) {
            tri.points[v[k]] = old[v[k]];
            moved[v[k]] = 0;
            changed = true;
          }
        }
      }
    }
    for (Index v = 0; v < nv; ++v) result.moves += moved[v];
  }
  // One Delaunay restoration at the end: flipping after every sweep costs a full pass over the
  // triangles each time and measured no better (docs/mesher.md).
  if (flip) result.flips += restore_delaunay(tri);
  return result;
}

}  // namespace rebay
