#include "rebay/smoothing.hpp"

#include "delaunay/edge_flip.hpp"
#include "geometry/predicates.hpp"

namespace rebay {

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
    // Undo moves around inverted or flat triangles until every interior triangle is strictly CCW.
    for (bool changed = true; changed;) {
      changed = false;
      for (Index t = 0; t < nt; ++t) {
        if (!interior(t)) continue;
        const Index* v = &tri.tri2vert[3 * t];
        if (!(moved[v[0]] || moved[v[1]] || moved[v[2]])) continue;
        if (orient2d(tri.points[v[0]], tri.points[v[1]], tri.points[v[2]]) > 0) continue;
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
