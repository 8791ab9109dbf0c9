#include "euler2d/dual_mesh.hpp"

#include <algorithm>
#include <cstdint>

#include "core/error.hpp"
#include "geometry/predicates.hpp"

namespace rebay::euler2d {

namespace {

std::uint64_t edge_key(Index a, Index b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

// Right-hand normal of the segment p -> q (integrated: its length is |q - p|).
Vec2 right_normal(const Vec2& p, const Vec2& q) { return Vec2(q.y() - p.y(), p.x() - q.x()); }

void build_csr(Index n, const std::vector<Index>& item2vert, int per_item,
               std::vector<Index>& offset, std::vector<Index>& list) {
  offset.assign(static_cast<std::size_t>(n) + 1, 0);
  for (Index v : item2vert) ++offset[v + 1];
  for (Index v = 0; v < n; ++v) offset[v + 1] += offset[v];
  list.assign(item2vert.size(), kNone);
  std::vector<Index> fill(offset.begin(), offset.end() - 1);
  for (std::size_t k = 0; k < item2vert.size(); ++k)
    list[fill[item2vert[k]]++] = static_cast<Index>(k / static_cast<std::size_t>(per_item));
}

}  // namespace

DualMesh build_dual_mesh(const Mesh2& mesh) {
  const Index nv = mesh.num_points();
  const Index nt = mesh.num_triangles();
  const Index nb = mesh.num_boundary_edges();
  REBAY_CHECK(nv >= 3 && nt >= 1, "euler2d: the mesh has " << nv << " points and " << nt
                                                           << " triangles; a flow needs at least one triangle");
  REBAY_CHECK(mesh.tri2vert.size() == 3 * static_cast<std::size_t>(nt) &&
                  mesh.bedge2vert.size() == 2 * static_cast<std::size_t>(nb) &&
                  mesh.bedge2marker.size() == static_cast<std::size_t>(nb),
              "euler2d: inconsistent Mesh2 arrays (tri2vert " << mesh.tri2vert.size() << ", bedge2vert "
                                                              << mesh.bedge2vert.size() << ", bedge2marker "
                                                              << mesh.bedge2marker.size() << ")");
  const auto& x = mesh.points;

  DualMesh d;
  d.num_vertices = nv;

  // Triangles: valid indices, counter-clockwise, non-degenerate.
  for (Index t = 0; t < nt; ++t) {
    const Index a = mesh.tri2vert[3 * t], b = mesh.tri2vert[3 * t + 1], c = mesh.tri2vert[3 * t + 2];
    REBAY_CHECK(a >= 0 && a < nv && b >= 0 && b < nv && c >= 0 && c < nv,
                "euler2d: triangle " << t << " has a vertex index outside [0, " << nv << ")");
    REBAY_CHECK(orient2d(x[a], x[b], x[c]) > 0,
                "euler2d: triangle " << t << " (" << a << ", " << b << ", " << c << ") near ("
                                     << x[a].x() << ", " << x[a].y()
                                     << ") is not counter-clockwise or is degenerate");
  }

  // Unique edges, sorted by (min, max) vertex.
  std::vector<std::uint64_t> keys;
  keys.reserve(3 * static_cast<std::size_t>(nt));
  for (Index t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k)
      keys.push_back(edge_key(mesh.tri2vert[3 * t + k], mesh.tri2vert[3 * t + (k + 1) % 3]));
  std::vector<std::uint64_t> sorted = keys;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint64_t> unique_keys = sorted;
  unique_keys.erase(std::unique(unique_keys.begin(), unique_keys.end()), unique_keys.end());
  const auto ne = static_cast<Index>(unique_keys.size());
  auto edge_of = [&](Index a, Index b) {
    const std::uint64_t key = edge_key(a, b);
    return static_cast<Index>(std::lower_bound(unique_keys.begin(), unique_keys.end(), key) -
                              unique_keys.begin());
  };
  d.edge2vert.resize(2 * static_cast<std::size_t>(ne));
  for (Index e = 0; e < ne; ++e) {
    d.edge2vert[2 * e] = static_cast<Index>(unique_keys[e] >> 32);
    d.edge2vert[2 * e + 1] = static_cast<Index>(unique_keys[e] & 0xffffffffu);
  }

  // Triangles per edge (1 or 2) and the direction the single triangle has it in.
  std::vector<int> edge_tris(ne, 0);
  std::vector<Index> edge_first_from(ne, kNone);  // for a one-triangle edge: its CCW start vertex
  for (Index t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const Index a = mesh.tri2vert[3 * t + k], b = mesh.tri2vert[3 * t + (k + 1) % 3];
      const Index e = edge_of(a, b);
      ++edge_tris[e];
      edge_first_from[e] = a;
      REBAY_CHECK(edge_tris[e] <= 2, "euler2d: edge (" << a << ", " << b << ") at (" << x[a].x() << ", "
                                                       << x[a].y() << ") is shared by more than two triangles");
    }

  // Median-dual normals and areas: in triangle (a, b, c) with centroid g, the face of edge (a, b)
  // is the segment from its midpoint to g; its right-hand normal points from a to b.
  d.edge_normal.assign(ne, Vec2::Zero());
  d.dual_area.assign(nv, 0.0);
  for (Index t = 0; t < nt; ++t) {
    const Index v[3] = {mesh.tri2vert[3 * t], mesh.tri2vert[3 * t + 1], mesh.tri2vert[3 * t + 2]};
    const Vec2 g = (x[v[0]] + x[v[1]] + x[v[2]]) / 3.0;
    const Vec2 e1 = x[v[1]] - x[v[0]], e2 = x[v[2]] - x[v[0]];
    const double third = (e1.x() * e2.y() - e1.y() * e2.x()) / 6.0;  // area / 3 (> 0, checked)
    for (int k = 0; k < 3; ++k) {
      const Index a = v[k], b = v[(k + 1) % 3];
      d.dual_area[a] += third;
      const Vec2 m = 0.5 * (x[a] + x[b]);
      const Vec2 n = right_normal(m, g);
      const Index e = edge_of(a, b);
      if (d.edge2vert[2 * e] == a)
        d.edge_normal[e] += n;
      else
        d.edge_normal[e] -= n;
    }
  }

  // Boundary faces; each boundary edge must be a one-triangle edge with the domain on its left.
  std::vector<char> covered(ne, 0);
  d.bface2vert.resize(2 * static_cast<std::size_t>(nb));
  d.bface_normal.resize(2 * static_cast<std::size_t>(nb));
  d.bface2marker.resize(2 * static_cast<std::size_t>(nb));
  const auto num_markers = static_cast<Index>(mesh.marker_names.size());
  for (Index k = 0; k < nb; ++k) {
    const Index a = mesh.bedge2vert[2 * k], b = mesh.bedge2vert[2 * k + 1];
    REBAY_CHECK(a >= 0 && a < nv && b >= 0 && b < nv && a != b,
                "euler2d: boundary edge " << k << " has invalid vertices (" << a << ", " << b << ")");
    const Index marker = mesh.bedge2marker[k];
    REBAY_CHECK(marker >= 0 && marker < num_markers,
                "euler2d: boundary edge " << k << " has marker " << marker << " but the mesh names "
                                          << num_markers << " markers");
    const std::uint64_t key = edge_key(a, b);
    const auto it = std::lower_bound(unique_keys.begin(), unique_keys.end(), key);
    REBAY_CHECK(it != unique_keys.end() && *it == key,
                "euler2d: boundary edge " << k << " (" << a << ", " << b << ") at (" << x[a].x() << ", "
                                          << x[a].y() << ") is not an edge of any triangle");
    const auto e = static_cast<Index>(it - unique_keys.begin());
    REBAY_CHECK(edge_tris[e] == 1 && edge_first_from[e] == a && !covered[e],
                "euler2d: boundary edge " << k << " (" << a << ", " << b << ") at (" << x[a].x() << ", "
                                          << x[a].y()
                                          << ") is interior, repeated, or does not have the domain on its left");
    covered[e] = 1;
    const Vec2 m = 0.5 * (x[a] + x[b]);
    d.bface2vert[2 * k] = a;
    d.bface_normal[2 * k] = right_normal(x[a], m);
    d.bface2vert[2 * k + 1] = b;
    d.bface_normal[2 * k + 1] = right_normal(m, x[b]);
    d.bface2marker[2 * k] = d.bface2marker[2 * k + 1] = marker;
  }
  for (Index e = 0; e < ne; ++e) {
    const Index a = d.edge2vert[2 * e];
    REBAY_CHECK(edge_tris[e] == 2 || covered[e],
                "euler2d: edge (" << a << ", " << d.edge2vert[2 * e + 1] << ") at (" << x[a].x() << ", "
                                  << x[a].y() << ") lies on the boundary but has no boundary marker");
  }

  build_csr(nv, d.edge2vert, 2, d.vert2edge_offset, d.vert2edge);
  build_csr(nv, d.bface2vert, 1, d.vert2bface_offset, d.vert2bface);
  for (Index v = 0; v < nv; ++v)
    REBAY_CHECK(d.vert2edge_offset[v + 1] > d.vert2edge_offset[v],
                "euler2d: point " << v << " at (" << x[v].x() << ", " << x[v].y()
                                  << ") belongs to no triangle");
  return d;
}

VertexAdjacency vertex_adjacency(const DualMesh& d) {
  VertexAdjacency g;
  g.offset.assign(static_cast<std::size_t>(d.num_vertices) + 1, 0);
  g.adj.reserve(d.vert2edge.size());
  for (Index v = 0; v < d.num_vertices; ++v) {
    for (Index k = d.vert2edge_offset[v]; k < d.vert2edge_offset[v + 1]; ++k) g.adj.push_back(d.other(d.vert2edge[k], v));
    g.offset[v + 1] = static_cast<Index>(g.adj.size());
  }
  return g;
}

}  // namespace rebay::euler2d
