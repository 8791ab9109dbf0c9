#include "tet/box_surface.hpp"

#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "rebay/boundary_triangulation.hpp"

namespace rebay {

namespace {

// The size field on one face of the box: h(u, v) = size3(X(u, v)), X the face's point.
class FaceSizeField final : public SizeField {
 public:
  FaceSizeField(const SizeField& field, int axis, double level, int u_axis, int v_axis)
      : field_(field), axis_(axis), u_axis_(u_axis), v_axis_(v_axis), level_(level) {}
  Vec3 lift(const Vec2& uv) const {
    Vec3 x;
    x[axis_] = level_, x[u_axis_] = uv.x(), x[v_axis_] = uv.y();
    return x;
  }
  double size(const Vec2& uv) const override { return field_.size3(lift(uv)); }
  std::string name() const override { return field_.name(); }

 private:
  const SizeField& field_;
  int axis_, u_axis_, v_axis_;
  double level_;
};

// Interior points of the segment a -> b at equal steps of the integral of ds / h (at least one step).
std::vector<Vec3> discretise_segment(const Vec3& a, const Vec3& b, const SizeField& size) {
  const double length = (b - a).norm();
  auto h_at = [&](const Vec3& x) {
    const double h = size.size3(x);
    REBAY_CHECK(h > 0 && std::isfinite(h), "size field '" << size.name() << "' gives h = " << h << " at ("
                                                          << x.x() << ", " << x.y() << ", " << x.z()
                                                          << "); h must be positive and finite");
    return h;
  };
  int m = 64;
  std::vector<double> g;
  for (int attempt = 0; attempt < 2; ++attempt) {
    g.assign(static_cast<std::size_t>(m) + 1, 0.0);
    double hmin = INFINITY;
    for (int j = 1; j <= m; ++j) {
      const double h = h_at(a + (b - a) * ((j - 0.5) / m));
      hmin = std::min(hmin, h);
      g[j] = g[j - 1] + (length / m) / h;
    }
    const double wanted = std::ceil(8.0 * length / hmin);  // 8 samples per target segment
    if (wanted <= m) break;
    REBAY_CHECK(wanted < 5e7, "a box edge would need about " << wanted / 8 << " points; is the size field too small?");
    m = static_cast<int>(wanted);
  }
  const int n = std::max(1, static_cast<int>(std::lround(g.back())));
  std::vector<Vec3> out;
  std::size_t j = 0;
  for (int i = 1; i < n; ++i) {
    const double target = g.back() * i / n;
    while (j + 1 < g.size() && g[j + 1] < target) ++j;
    const double w = g[j + 1] > g[j] ? (target - g[j]) / (g[j + 1] - g[j]) : 0.0;
    out.push_back(a + (b - a) * ((static_cast<double>(j) + w) / m));
  }
  return out;
}

}  // namespace

SurfaceMesh mesh_box_surface(const Vec3& lower, const Vec3& upper, const SizeField& size,
                             const MesherOptions& options_2d, const std::array<std::string, 6>& markers,
                             BoxSurfaceStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  REBAY_CHECK(lower.x() < upper.x() && lower.y() < upper.y() && lower.z() < upper.z(),
              "box: lower must be below upper in x, y and z");
  SurfaceMesh s;
  // Corner (cx, cy, cz) in {0, 1}^3 is vertex cx + 2 cy + 4 cz.
  auto corner = [&](int cx, int cy, int cz) {
    return Vec3(cx ? upper.x() : lower.x(), cy ? upper.y() : lower.y(), cz ? upper.z() : lower.z());
  };
  for (int id = 0; id < 8; ++id) s.points.push_back(corner(id & 1, (id >> 1) & 1, (id >> 2) & 1));
  // The 12 edges: edge (axis d, corner c with bit d clear) runs from c to c + bit d; its interior
  // points get consecutive ids.
  struct Edge {
    Index from, to;
    std::vector<Index> inner;
  };
  std::vector<Edge> box_edges;
  auto edge_index = [&](Index from, Index to) -> std::size_t {
    for (std::size_t e = 0; e < box_edges.size(); ++e)
      if (box_edges[e].from == from && box_edges[e].to == to) return e;
    REBAY_FAIL("internal: no box edge " << from << " -> " << to);
  };
  for (int d = 0; d < 3; ++d)
    for (Index c = 0; c < 8; ++c) {
      if (c & (1 << d)) continue;
      Edge e{c, c | (1 << d), {}};
      for (const Vec3& x : discretise_segment(s.points[e.from], s.points[e.to], size)) {
        e.inner.push_back(s.num_points());
        s.points.push_back(x);
      }
      box_edges.push_back(std::move(e));
    }
  Index face_triangles = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      // (u, v) axes with e_u x e_v = the outward normal, so CCW in (u, v) faces outwards.
      int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
      if (side == 0) std::swap(u_axis, v_axis);
      const double level = side ? upper[axis] : lower[axis];
      const std::string& marker = markers[2 * axis + side];
      const Index marker_id = s.marker_id(marker);
      // The face's corners in CCW (u, v) order: (u0, v0), (u1, v0), (u1, v1), (u0, v1).
      auto corner_id = [&](int cu, int cv) {
        return static_cast<Index>((side << axis) | (cu << u_axis) | (cv << v_axis));
      };
      const Index loop[4] = {corner_id(0, 0), corner_id(1, 0), corner_id(1, 1), corner_id(0, 1)};
      BoundaryMesh bm;
      bm.marker_names = {marker};
      bm.loop_names = {marker};
      std::vector<Index> local2global;
      auto uv = [&](const Vec3& x) { return Vec2(x[u_axis], x[v_axis]); };
      for (int k = 0; k < 4; ++k) {
        const Index from = loop[k], to = loop[(k + 1) % 4];
        const bool forward = from < to;  // box edges run from the lower corner id
        const Edge& e = box_edges[edge_index(std::min(from, to), std::max(from, to))];
        const Vec2 pa = uv(s.points[from]), pb = uv(s.points[to]);
        CurvePiece piece;
        piece.marker = marker;
        piece.straight = true;
        piece.eval = [pa, pb](double t) { return Vec2(pa + t * (pb - pa)); };
        bm.pieces.push_back(std::move(piece));
        bm.piece2loop.push_back(0);
        bm.piece2marker.push_back(0);
        std::vector<Index> chain{from};
        if (forward) {
          chain.insert(chain.end(), e.inner.begin(), e.inner.end());
        } else {
          chain.insert(chain.end(), e.inner.rbegin(), e.inner.rend());
        }
        const double length = (pb - pa).norm();
        for (std::size_t i = 0; i < chain.size(); ++i) {
          const Index local = static_cast<Index>(bm.points.size());
          bm.points.push_back(uv(s.points[chain[i]]));
          bm.vert2loop.push_back(0);
          local2global.push_back(chain[i]);
          const double s_a = (bm.points.back() - pa).norm() / length;
          const double s_b = i + 1 < chain.size() ? (uv(s.points[chain[i + 1]]) - pa).norm() / length : 1.0;
          bm.edges.push_back({local, local + 1, static_cast<Index>(k), s_a, s_b});
        }
      }
      bm.edges.back().b = 0;
      const Index boundary_points = static_cast<Index>(bm.points.size());
      PlanarMesh mesh = triangulate_boundary(std::move(bm));
      REBAY_CHECK(mesh.recovery_points == 0 && mesh.tri.num_vertices() == boundary_points,
                  "internal: the 2D mesh of box face '" << marker << "' had to split its boundary");
      const FaceSizeField face_size(size, axis, level, u_axis, v_axis);
      generate_interior(mesh, face_size, options_2d);
      const Triangulation& tri = mesh.tri;
      for (Index v = boundary_points; v < tri.num_vertices(); ++v) {
        local2global.push_back(s.num_points());
        s.points.push_back(face_size.lift(tri.points[v]));
      }
      for (Index t = 0; t < tri.num_triangles(); ++t) {
        if (!tri.is_real(t) || tri.is_exterior(t)) continue;
        for (int k = 0; k < 3; ++k) s.tri2vert.push_back(local2global[tri.tri2vert[3 * t + k]]);
        s.tri2marker.push_back(marker_id);
        ++face_triangles;
      }
    }
  if (stats) {
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats->face_triangles = face_triangles;
  }
  return s;
}

}  // namespace rebay
