#include "rebay/renumber.hpp"

#include <algorithm>
#include <span>
#include <vector>

#include "delaunay/spatial_sort.hpp"

namespace rebay {

void renumber_for_locality(PlanarMesh& mesh, Index first_vertex) {
  Triangulation& tri = mesh.tri;
  const Index nv = tri.num_vertices();
  const Index nt = tri.num_triangles();
  if (first_vertex < 0) first_vertex = 0;
  if (first_vertex >= nv) return;

  // Vertices: Hilbert order of the points from first_vertex on.
  const std::size_t tail = static_cast<std::size_t>(nv - first_vertex);
  const std::vector<Index> order =
      hilbert_order(std::span<const Vec2>(tri.points.data() + first_vertex, tail));
  std::vector<Index> vold2new(static_cast<std::size_t>(nv));
  for (Index v = 0; v < first_vertex; ++v) vold2new[v] = v;
  {
    std::vector<Vec2> points(tri.points.size());
    std::vector<std::uint8_t> on_boundary(mesh.vert_on_boundary.size());
    std::copy(tri.points.begin(), tri.points.begin() + first_vertex, points.begin());
    std::copy(mesh.vert_on_boundary.begin(), mesh.vert_on_boundary.begin() + first_vertex, on_boundary.begin());
    for (std::size_t i = 0; i < tail; ++i) {
      const Index old_id = first_vertex + order[i];
      const Index new_id = first_vertex + static_cast<Index>(i);
      vold2new[old_id] = new_id;
      points[new_id] = tri.points[old_id];
      if (static_cast<std::size_t>(old_id) < on_boundary.size()) on_boundary[new_id] = mesh.vert_on_boundary[old_id];
    }
    tri.points.swap(points);
    mesh.vert_on_boundary.swap(on_boundary);
  }
  auto map_vertex = [&](Index v) { return v >= 0 ? vold2new[v] : v; };  // kInfinite stays
  for (BoundaryEdge& e : mesh.boundary.edges) e.a = map_vertex(e.a), e.b = map_vertex(e.b);

  // Triangles: a counting sort of the live slots by their largest (new) vertex id. The vertex ids
  // are mapped in place first, so the map (read at random) is read once per corner, not three times
  // (the renumbering was 5% of a 1e6-triangle run, and grew faster than N: docs/benchmarks.md).
  std::vector<Index> start(static_cast<std::size_t>(nv) + 1, 0);
  std::vector<Index> told2new(static_cast<std::size_t>(nt), kNone);  // first the key, then the new slot
  Index live = 0;
  for (Index t = 0; t < nt; ++t) {
    if (tri.is_dead(t)) continue;
    Index* v = &tri.tri2vert[3 * t];
    v[0] = map_vertex(v[0]), v[1] = map_vertex(v[1]), v[2] = map_vertex(v[2]);
    const Index key = std::max({v[0], v[1], v[2], Index{0}});
    told2new[t] = key;
    ++start[key + 1];
    ++live;
  }
  for (Index v = 0; v < nv; ++v) start[v + 1] += start[v];
  for (Index t = 0; t < nt; ++t)
    if (told2new[t] != kNone) told2new[t] = start[told2new[t]]++;

  std::vector<Index> tri2vert(3 * static_cast<std::size_t>(live)), tri2tri(3 * static_cast<std::size_t>(live));
  std::vector<std::uint8_t> tri2flags(tri.has_flags() ? static_cast<std::size_t>(live) : 0);
  for (Index t = 0; t < nt; ++t) {
    const Index n = told2new[t];
    if (n == kNone) continue;
    for (int k = 0; k < 3; ++k) {
      tri2vert[3 * n + k] = tri.tri2vert[3 * t + k];
      tri2tri[3 * n + k] = told2new[tri.tri2tri[3 * t + k]];
    }
    if (!tri2flags.empty()) tri2flags[n] = tri.tri2flags[t];
  }
  tri.tri2vert.swap(tri2vert);
  tri.tri2tri.swap(tri2tri);
  tri.tri2flags.swap(tri2flags);
  tri.free_tris.clear();
  if (!tri.vert2tri.empty()) {
    tri.vert2tri.clear();
    tri.build_vert2tri();
  }
}

}  // namespace rebay
