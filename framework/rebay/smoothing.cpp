#include "rebay/smoothing.hpp"

#include "delaunay/edge_flip.hpp"
#include "geometry/predicates.hpp"
#include "mesh/star.hpp"

namespace rebay {

namespace {

// Would moving v to x keep every triangle of its star strictly CCW?
bool star_stays_valid(const Triangulation& tri, Index v, const Vec2& x) {
  return !for_each_in_star(tri, v, [&](Index t, int k) {
    const Vec2& a = tri.points[tri.tri2vert[3 * t + next3(k)]];
    const Vec2& b = tri.points[tri.tri2vert[3 * t + prev3(k)]];
    return orient2d(x, a, b) <= 0;  // stop: this triangle would be inverted or flat
  });
}

}  // namespace

SmoothingResult laplacian_smooth(PlanarMesh& mesh, int passes, bool flip) {
  Triangulation& tri = mesh.tri;
  SmoothingResult result;
  if (tri.vert2tri.size() != tri.points.size()) tri.build_vert2tri();
  for (int pass = 0; pass < passes; ++pass) {
    for (Index v = 0; v < tri.num_vertices(); ++v) {
      if (mesh.vert_on_boundary[v] || tri.vert2tri[v] == kNone) continue;
      Vec2 sum = Vec2::Zero();
      int count = 0;
      bool interior = true;
      for_each_in_star(tri, v, [&](Index t, int k) {
        if (!tri.is_real(t) || tri.is_exterior(t)) {
          interior = false;
          return true;
        }
        sum += tri.points[tri.tri2vert[3 * t + next3(k)]];
        ++count;
        return false;
      });
      if (!interior || count == 0) continue;
      const Vec2 old = tri.points[v];
      const Vec2 target = sum / count;
      const Vec2 half = 0.5 * (old + target);
      for (const Vec2* candidate : {&target, &half}) {
        const Vec2& x = *candidate;
        if (x != old && star_stays_valid(tri, v, x)) {
          tri.points[v] = x;
          ++result.moves;
          break;
        }
      }
    }
  }
  // One Delaunay restoration at the end: flipping after every sweep costs a full pass over the
  // triangles each time and measured no better (docs/mesher.md).
  if (flip) result.flips += restore_delaunay(tri);
  return result;
}

}  // namespace rebay
