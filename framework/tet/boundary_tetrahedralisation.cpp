#include "tet/boundary_tetrahedralisation.hpp"

#include <algorithm>
#include <deque>
#include <sstream>
#include <unordered_map>

#include "core/error.hpp"
#include "geometry/scale_limits.hpp"
#include "tet/bowyer_watson3.hpp"
#include "tet/conflict.hpp"
#include "tet/delaunay3.hpp"
#include "tet/tet_star.hpp"

namespace rebay {

namespace {

std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

std::string point_text(const Vec3& p) {
  std::ostringstream o;
  o << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return o.str();
}

// Surface triangles as faces of the tetrahedralisation: the hull's faces by table (a box's surface),
// the others (holes) through the star of a vertex.
class SurfaceFaceFinder {
 public:
  explicit SurfaceFaceFinder(const Tetrahedralisation& tet) : hull_(tet, true), stars_(tet) {}
  Index find(const Index* v, int& slot, bool oriented) {
    const Index t = hull_.find(v[0], v[1], v[2], slot, oriented);
    return t != kNone ? t : stars_.find_face(v[0], v[1], v[2], slot, oriented);
  }

 private:
  FaceTable hull_;
  VertexStars stars_;
};

// The surface triangles around each edge, kept up to date while triangles are split and flipped.
struct EdgeMap {
  std::unordered_map<std::uint64_t, std::vector<Index>> edge2tris;
  void add(const SurfaceMesh& s, Index t) {
    for (int j = 0; j < 3; ++j) edge2tris[edge_key(s.tri2vert[3 * t + j], s.tri2vert[3 * t + (j + 1) % 3])].push_back(t);
  }
  void remove(const SurfaceMesh& s, Index t) {
    for (int j = 0; j < 3; ++j) {
      auto& v = edge2tris[edge_key(s.tri2vert[3 * t + j], s.tri2vert[3 * t + (j + 1) % 3])];
      v.erase(std::find(v.begin(), v.end(), t));
    }
  }
};

// Step 2, the recovery of the surface triangles.
//
// Planar parts first: where two surface triangles with the same marker lie exactly in one plane and
// their shared edge is not locally Delaunay in that plane (exact coplanar in-circle test), the edge is
// flipped (Lawson's algorithm, which terminates: each flip lowers the lifted surface). A planar facet
// then carries its own 2D Delaunay triangulation, which is what the tetrahedralisation has on it when
// the facet is Delaunay in 3D (a box face). This changes how a flat face is cut into triangles, never
// the face itself.
//
// Then every triangle still missing gets a point at the midpoint of its longest missing edge, or, when
// its three edges are present but the face is not (an edge of the tetrahedralisation pierces it), at
// the midpoint of its longest edge, followed by the flips above around the new point. Each split
// bisects every surface triangle on that edge, so the surface stays a conforming triangulation of the
// same piecewise-linear surface. Splitting shrinks the edges' diametral spheres until they hold no
// other vertex, when edges and then triangles are Delaunay and appear (conforming Delaunay refinement).
// Near small angles between non-coplanar parts that can cascade, so the number of insertions is capped
// (64 per input triangle + 10^4) and a split that no longer changes the point (an edge of a few ulps)
// stops with an error naming the place.
class SurfaceRecovery {
 public:
  SurfaceRecovery(Tetrahedralisation& tet, SurfaceMesh& s) : tet_(tet), s_(s), stars_(tet), inserter_(tet) {
    for (Index t = 0; t < s_.num_triangles(); ++t) edges_.add(s_, t);
  }

  Index run() {
    if (!find_missing()) return 0;  // usually every triangle is there already
    // Re-cut the flat parts first (all edges: a fan may need flips away from its missing triangles).
    for (Index t = 0; t < s_.num_triangles(); ++t)
      for (int j = 0; j < 3; ++j) flip_stack_.push_back(edge_key(s_.tri2vert[3 * t + j], s_.tri2vert[3 * t + (j + 1) % 3]));
    flip_planar_edges();
    const std::size_t max_insertions = 64 * static_cast<std::size_t>(s_.num_triangles()) + 10000;
    std::size_t insertions = 0;
    // An insertion may delete a face that was there when its triangle was checked: when the queue
    // runs dry, check all of them again.
    while (!work_.empty() || find_missing()) {
      const Index t = work_.front();
      work_.pop_front();
      const Index tv[3] = {s_.tri2vert[3 * t], s_.tri2vert[3 * t + 1], s_.tri2vert[3 * t + 2]};
      int slot = 0;
      if (stars_.find_face(tv[0], tv[1], tv[2], slot, false) != kNone) continue;
      // A flip may be enough (a tie the tetrahedralisation broke the other way).
      const std::int64_t flips_before = flips_;
      for (int j = 0; j < 3; ++j) flip_stack_.push_back(edge_key(tv[j], tv[(j + 1) % 3]));
      flip_planar_edges();
      if (flips_ != flips_before) {
        work_.push_back(t);
        continue;
      }
      int best = -1;
      double best_length = -1;
      for (int pass = 0; pass < 2 && best < 0; ++pass)
        for (int j = 0; j < 3; ++j) {
          const Index u = tv[j], w = tv[(j + 1) % 3];
          if (pass == 0 && stars_.has_edge(u, w)) continue;
          const double l = (s_.points[u] - s_.points[w]).squaredNorm();
          if (l > best_length) best_length = l, best = j;
        }
      const Index u = tv[best], w = tv[(best + 1) % 3];
      const Vec3 x = 0.5 * (s_.points[u] + s_.points[w]);
      REBAY_CHECK(++insertions <= max_insertions,
                  "surface recovery did not converge near " << point_text(x)
                      << "; do two parts of the surface come very close, or meet at a very small angle?");
      REBAY_CHECK(x != s_.points[u] && x != s_.points[w],
                  "surface recovery: the edge at " << point_text(x) << " cannot be split further");
      split(u, w, x);
      flip_planar_edges();
    }
    return static_cast<Index>(insertions);
  }

 private:
  // Queues the surface triangles that are not faces of the tetrahedralisation; false if none.
  bool find_missing() {
    SurfaceFaceFinder faces(tet_);
    int slot = 0;
    for (Index t = 0; t < s_.num_triangles(); ++t)
      if (faces.find(&s_.tri2vert[3 * t], slot, false) == kNone) work_.push_back(t);
    return !work_.empty();
  }

  void split(Index u, Index w, const Vec3& x) {
    const Index v = tet_.num_vertices();
    tet_.points.push_back(x);
    s_.points.push_back(x);
    const InsertResult r = inserter_.insert(v, tet_.vert2tet[u]);
    REBAY_CHECK(r.status == InsertStatus::kInserted,
                "surface recovery: the split point " << point_text(x) << " coincides with a surface vertex");
    // Bisect every surface triangle on edge (u, w): (p, q, o) -> (p, v, o) and (v, q, o).
    const std::vector<Index> on_edge = edges_.edge2tris[edge_key(u, w)];
    for (Index f : on_edge) {
      edges_.remove(s_, f);
      Index* fv = &s_.tri2vert[3 * f];
      int j = 0;
      while (!((fv[j] == u && fv[(j + 1) % 3] == w) || (fv[j] == w && fv[(j + 1) % 3] == u))) ++j;
      const Index p = fv[j], q = fv[(j + 1) % 3], o = fv[(j + 2) % 3];
      fv[0] = p, fv[1] = v, fv[2] = o;
      const Index g = s_.num_triangles();
      s_.tri2vert.insert(s_.tri2vert.end(), {v, q, o});
      s_.tri2marker.push_back(s_.tri2marker[f]);
      edges_.add(s_, f);
      edges_.add(s_, g);
      work_.push_back(f);
      work_.push_back(g);
      for (Index e : {f, g})
        for (int k = 0; k < 3; ++k) flip_stack_.push_back(edge_key(s_.tri2vert[3 * e + k], s_.tri2vert[3 * e + (k + 1) % 3]));
    }
  }

  // The slot in triangle t of the directed edge a -> b, or -1.
  int directed_slot(Index t, Index a, Index b) const {
    for (int j = 0; j < 3; ++j)
      if (s_.tri2vert[3 * t + j] == a && s_.tri2vert[3 * t + (j + 1) % 3] == b) return j;
    return -1;
  }

  void flip_planar_edges() {
    const std::vector<Vec3>& x = s_.points;
    while (!flip_stack_.empty()) {
      const std::uint64_t key = flip_stack_.back();
      flip_stack_.pop_back();
      const auto it = edges_.edge2tris.find(key);
      if (it == edges_.edge2tris.end() || it->second.size() != 2) continue;
      const Index t1 = it->second[0], t2 = it->second[1];
      if (s_.tri2marker[t1] != s_.tri2marker[t2]) continue;
      const Index a = static_cast<Index>(key >> 32), b = static_cast<Index>(key & 0xFFFFFFFFu);
      // t1 has the directed edge u -> w, t2 has w -> u.
      Index u = a, w = b;
      int j1 = directed_slot(t1, u, w);
      if (j1 < 0) std::swap(u, w), j1 = directed_slot(t1, u, w);
      const int j2 = directed_slot(t2, w, u);
      if (j1 < 0 || j2 < 0) continue;
      const Index o1 = s_.tri2vert[3 * t1 + (j1 + 2) % 3], o2 = s_.tri2vert[3 * t2 + (j2 + 2) % 3];
      if (o1 == o2 || orient3d(x[u], x[w], x[o1], x[o2]) != 0) continue;  // not one plane
      // Flip a non-Delaunay edge; at a tie (four cocircular points) flip only towards the diagonal
      // the tetrahedralisation has. (Strict flips lower the lifted surface, tie flips keep it and
      // lower the number of surface edges missing from the tetrahedralisation: no cycles.)
      const int in_circle = coplanar_incircle(x[u], x[w], x[o1], x[o2]);
      if (in_circle < 0) continue;
      if (in_circle == 0 && (stars_.has_edge(u, w) || !stars_.has_edge(o1, o2))) continue;
      // The quad u, o2, w, o1 must be strictly convex: both new triangles turn like t1.
      const Vec3 q = x[u] + (x[w] - x[u]).cross(x[o1] - x[u]);
      const int o = orient3d(x[u], x[w], x[o1], q);
      if (o == 0 || orient3d(x[u], x[o2], x[o1], q) != o || orient3d(x[o2], x[w], x[o1], q) != o) continue;
      edges_.remove(s_, t1);
      edges_.remove(s_, t2);
      Index* v1 = &s_.tri2vert[3 * t1];
      Index* v2 = &s_.tri2vert[3 * t2];
      v1[0] = u, v1[1] = o2, v1[2] = o1;
      v2[0] = o2, v2[1] = w, v2[2] = o1;
      edges_.add(s_, t1);
      edges_.add(s_, t2);
      work_.push_back(t1);
      work_.push_back(t2);
      ++flips_;
      for (std::uint64_t e : {edge_key(u, o2), edge_key(o2, w), edge_key(w, o1), edge_key(o1, u)}) flip_stack_.push_back(e);
    }
  }

  Tetrahedralisation& tet_;
  SurfaceMesh& s_;
  VertexStars stars_;
  TetInserter inserter_;
  EdgeMap edges_;
  std::deque<Index> work_;
  std::vector<std::uint64_t> flip_stack_;
  std::int64_t flips_ = 0;
};

}  // namespace

VolumeMesh tetrahedralise_surface(SurfaceMesh surface) {
  check_closed_surface(surface, "the domain surface");
  if (!surface.points.empty()) {
    Vec3 lo = surface.points[0], hi = lo;
    for (const Vec3& p : surface.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    check_domain_scale((hi - lo).maxCoeff(), std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()));
  }
  VolumeMesh vm;
  TetDelaunayResult dt = delaunay_tetrahedralise(surface.points);
  REBAY_CHECK(dt.dimension == 3, "the surface points are coplanar: the domain has no volume");
  REBAY_CHECK(dt.duplicates.empty(), "the surface has two vertices at " << point_text(surface.points[dt.duplicates[0].first]));
  vm.tet = std::move(dt.tet);
  vm.tet.build_vert2tet();
  vm.surface = std::move(surface);
  vm.recovery_points = SurfaceRecovery(vm.tet, vm.surface).run();
  vm.vert_on_surface.assign(vm.tet.points.size(), 1);
  mark_surface_and_classify(vm);
  return vm;
}

void mark_surface_and_classify(VolumeMesh& vm) {
  Tetrahedralisation& tet = vm.tet;
  const SurfaceMesh& s = vm.surface;
  if (tet.vert2tet.size() != tet.points.size()) tet.build_vert2tet();
  tet.tet2flags.assign(static_cast<std::size_t>(tet.num_tets()), 0);
  SurfaceFaceFinder faces(tet);
  for (Index f = 0; f < s.num_triangles(); ++f) {
    const Index* v = &s.tri2vert[3 * f];
    int slot = 0;
    const Index t = faces.find(v, slot, false);
    REBAY_CHECK(t != kNone, "internal: surface triangle " << f << " is not a face of the tetrahedralisation");
    const Index n = tet.tet2tet[4 * t + slot];
    tet.tet2flags[t] |= kConstrainedFaceFlag[slot];
    tet.tet2flags[n] |= kConstrainedFaceFlag[tet.slot_of_neighbour(n, t)];
  }
  // Flood fill from the ghosts (outside); crossing a constrained face toggles inside / outside.
  std::vector<std::int8_t> side(static_cast<std::size_t>(tet.num_tets()), -1);
  std::vector<Index> stack;
  for (Index t = 0; t < tet.num_tets(); ++t) {
    if (tet.is_dead(t) || !tet.is_ghost(t) || side[t] >= 0) continue;
    side[t] = 0;
    stack.push_back(t);
    while (!stack.empty()) {
      const Index u = stack.back();
      stack.pop_back();
      for (int k = 0; k < 4; ++k) {
        const Index n = tet.tet2tet[4 * u + k];
        const std::int8_t sd = static_cast<std::int8_t>(side[u] ^ (tet.is_constrained(u, k) ? 1 : 0));
        if (side[n] < 0) {
          side[n] = sd;
          stack.push_back(n);
        } else {
          REBAY_CHECK(side[n] == sd, "the domain surface does not separate inside from outside (is it "
                                     "self-intersecting, or do two surfaces cross?)");
        }
      }
    }
  }
  for (Index t = 0; t < tet.num_tets(); ++t)
    if (!tet.is_dead(t) && side[t] != 1) tet.tet2flags[t] |= kTetExteriorFlag;
  const std::string err = check_surface_conformity(vm);
  REBAY_CHECK(err.empty(), err << " (the surface's triangles must face out of the domain: the outer "
                                  "boundary outwards, holes into the hole)");
}

std::string check_surface_conformity(const VolumeMesh& vm) {
  const Tetrahedralisation& tet = vm.tet;
  const SurfaceMesh& s = vm.surface;
  SurfaceFaceFinder faces(tet);
  for (Index f = 0; f < s.num_triangles(); ++f) {
    const Index* v = &s.tri2vert[3 * f];
    int slot = 0;
    const Index t = faces.find(v, slot, true);
    std::ostringstream err;
    if (t == kNone) {
      err << "surface triangle " << f << " at " << point_text(s.points[v[0]]) << " is not a face of the mesh";
      return err.str();
    }
    const Index n = tet.tet2tet[4 * t + slot];
    if (!tet.is_constrained(t, slot) || tet.is_exterior(t) || !tet.is_exterior(n)) {
      err << "surface triangle " << f << " at " << point_text(s.points[v[0]])
          << " does not have the domain on its inner side and the outside on its outer side";
      return err.str();
    }
  }
  return {};
}

}  // namespace rebay
