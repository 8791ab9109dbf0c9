#include "tet/sliver_removal.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "geometry/predicates.hpp"
#include "tet/tet_geometry.hpp"
#include "tet/tet_star.hpp"

namespace rebay {

namespace {

// How a vertex may move: freely (interior), in the plane x[axis] = const, along the line through it
// parallel to `axis`, or not at all.
enum class Freedom : std::uint8_t { kFree, kPlane, kLine, kFixed };

struct VertexFreedom {
  Freedom freedom = Freedom::kFree;
  std::int8_t axis = -1;
};

class Improver {
 public:
  Improver(VolumeMesh& vm, const SliverOptions& options, SliverStats& stats)
      : vm_(vm), tet_(vm.tet), options_(options), stats_(stats), stars_(vm.tet) {
    if (tet_.vert2tet.size() != tet_.points.size()) tet_.build_vert2tet();
    classify_vertices();
  }

  void smooth(int passes) {
    if (passes <= 0) return;
    // sigma of every real tetrahedron, kept up to date as vertices move: the star's current
    // smallest sigma is then a lookup.
    sigma_.assign(static_cast<std::size_t>(tet_.num_tets()), 1.0);
    for (Index t = 0; t < tet_.num_tets(); ++t)
      if (tet_.is_interior(t)) sigma_[t] = tet_sigma(point(t, 0), point(t, 1), point(t, 2), point(t, 3));
    for (int pass = 0; pass < passes; ++pass)
      for (Index v = 0; v < tet_.num_vertices(); ++v) {
        if (freedom_[v].freedom == Freedom::kFixed || tet_.vert2tet[v] == kNone) continue;
        star_ = stars_.around(v);
        Vec3 centroid = Vec3::Zero();
        int count = 0;
        for (Index t : star_)
          for (int s = 0; s < 4; ++s) {
            const Index w = tet_.tet2vert[4 * t + s];
            if (w == v || w == kInfinite) continue;
            centroid += tet_.points[w];
            ++count;
          }
        if (count == 0) continue;
        const Vec3 x = constrain(v, centroid / count);
        double before = 1.0;
        for (Index t : star_)
          if (tet_.is_interior(t)) before = std::min(before, sigma_[t]);
        if (star_sigma(v, x, before) > before) {
          tet_.points[v] = x;
          ++stats_.smoothing_moves;
          for (Index t : star_)
            if (tet_.is_interior(t)) sigma_[t] = tet_sigma(point(t, 0), point(t, 1), point(t, 2), point(t, 3));
        }
      }
  }

  void run() {
    // The first round looks at every tetrahedron; later ones at the bad ones left and at those the
    // previous round created or moved (touched_).
    const double cos_target = std::cos(options_.target_deg * M_PI / 180.0);
    std::vector<Index> candidates;
    for (Index t = 0; t < tet_.num_tets(); ++t)
      if (tet_.is_interior(t) && is_bad(t, cos_target)) candidates.push_back(t);
    std::vector<std::uint32_t> seen_tet;
    std::uint32_t stamp = 0;
    for (int round = 0; round < options_.rounds && !candidates.empty(); ++round) {
      // Worst first.
      std::vector<std::pair<double, Index>> order;
      for (Index t : candidates)
        if (tet_.is_interior(t) && is_bad(t, cos_target)) order.emplace_back(quality(t), t);
      if (order.empty()) break;
      std::sort(order.begin(), order.end());
      touched_.clear();
      const std::int64_t changes_before = stats_.flips23 + stats_.flips32 + stats_.moves;
      if (options_.flips)
        for (const auto& [q, t] : order)
          if (tet_.is_interior(t) && is_bad(t, cos_target)) try_flips(t);
      if (options_.relocate) {
        std::vector<Index> verts;
        for (const auto& [q, t] : order) {
          if (!tet_.is_interior(t) || !is_bad(t, cos_target)) continue;
          for (int k = 0; k < 4; ++k) verts.push_back(tet_.tet2vert[4 * t + k]);
        }
        std::sort(verts.begin(), verts.end());
        verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
        // In the order of the worst tetrahedra first would be better still, but the sort keeps the
        // passes reproducible and cache-friendly.
        for (Index v : verts) relocate(v);
      }
      if (stats_.flips23 + stats_.flips32 + stats_.moves == changes_before) break;
      // Next round: what is still bad among the old candidates and what changed.
      if (seen_tet.size() < static_cast<std::size_t>(tet_.num_tets())) seen_tet.resize(static_cast<std::size_t>(tet_.num_tets()), 0);
      ++stamp;
      std::vector<Index> next;
      for (const auto& [q, t] : order) touched_.push_back(t);
      for (Index t : touched_) {
        if (t < 0 || t >= tet_.num_tets() || seen_tet[t] == stamp) continue;
        seen_tet[t] = stamp;
        if (tet_.is_interior(t) && is_bad(t, cos_target)) next.push_back(t);
      }
      candidates.swap(next);
    }
  }

 private:
  const Vec3& point(Index t, int k) const { return tet_.points[tet_.tet2vert[4 * t + k]]; }
  double quality(Index t) const { return tet_min_dihedral(point(t, 0), point(t, 1), point(t, 2), point(t, 3)); }
  bool is_bad(Index t, double cos_target) const {
    return tet_min_dihedral_cosine(point(t, 0), point(t, 1), point(t, 2), point(t, 3)) > cos_target;
  }
  static double quality_of(const std::array<Index, 4>& v, const std::vector<Vec3>& x) {
    return tet_min_dihedral(x[v[0]], x[v[1]], x[v[2]], x[v[3]]);
  }

  // Surface vertices: which axis-aligned planes their triangles lie in.
  void classify_vertices() {
    freedom_.assign(tet_.points.size(), VertexFreedom{});
    const SurfaceMesh& s = vm_.surface;
    struct Planes {
      int count = 0;
      int axis[2] = {-1, -1};
      double level[2] = {0, 0};
      bool other = false;
    };
    std::vector<Planes> planes(tet_.points.size());
    for (Index f = 0; f < s.num_triangles(); ++f) {
      const Index* v = &s.tri2vert[3 * f];
      int axis = -1;
      for (int a = 0; a < 3 && axis < 0; ++a)
        if (s.points[v[0]][a] == s.points[v[1]][a] && s.points[v[1]][a] == s.points[v[2]][a]) axis = a;
      for (int j = 0; j < 3; ++j) {
        Planes& p = planes[v[j]];
        if (axis < 0) {
          p.other = true;
          continue;
        }
        const double level = s.points[v[0]][axis];
        bool known = false;
        for (int i = 0; i < p.count; ++i) known = known || (p.axis[i] == axis && p.level[i] == level);
        if (known) continue;
        if (p.count == 2) {
          p.other = true;
        } else {
          p.axis[p.count] = axis, p.level[p.count] = level, ++p.count;
        }
      }
    }
    for (std::size_t v = 0; v < planes.size(); ++v) {
      if (v >= vm_.vert_on_surface.size() || !vm_.vert_on_surface[v]) continue;
      const Planes& p = planes[v];
      VertexFreedom& fr = freedom_[v];
      if (!options_.move_surface || p.other || p.count == 0) {
        fr.freedom = Freedom::kFixed;
      } else if (p.count == 1) {
        fr = {Freedom::kPlane, static_cast<std::int8_t>(p.axis[0])};
      } else if (p.axis[0] != p.axis[1]) {
        fr = {Freedom::kLine, static_cast<std::int8_t>(3 - p.axis[0] - p.axis[1])};
      } else {
        fr.freedom = Freedom::kFixed;
      }
    }
  }

  // ---- flips ----
  // Replaces the tetrahedra `old` (all interior, their shared faces unconstrained) by `fresh`
  // (positive, filling the same region): the outer faces keep their neighbours and constraint bits.
  void replace(const std::vector<Index>& old, const std::vector<std::array<Index, 4>>& fresh) {
    struct Outer {
      std::array<Index, 3> v;
      Index n;
      int back;
      bool constrained;
      bool used;
    };
    std::vector<Outer> outer;
    auto is_old = [&](Index t) { return std::find(old.begin(), old.end(), t) != old.end(); };
    for (Index o : old)
      for (int k = 0; k < 4; ++k) {
        const Index n = tet_.tet2tet[4 * o + k];
        if (is_old(n)) continue;
        Outer f{{}, n, tet_.slot_of_neighbour(n, o), tet_.is_constrained(o, k), false};
        tet_.face_vertices(o, k, f.v.data());
        std::sort(f.v.begin(), f.v.end());
        outer.push_back(f);
      }
    std::vector<Index> ids;
    for (std::size_t i = 0; i < fresh.size(); ++i) ids.push_back(i < old.size() ? old[i] : tet_.allocate_tet());
    for (std::size_t i = fresh.size(); i < old.size(); ++i) tet_.free_tet(old[i]);
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      for (int s = 0; s < 4; ++s) tet_.tet2vert[4 * ids[i] + s] = fresh[i][s];
      tet_.tet2flags[ids[i]] = 0;
    }
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      const Index t = ids[i];
      for (int k = 0; k < 4; ++k) {
        std::array<Index, 3> f;
        tet_.face_vertices(t, k, f.data());
        std::sort(f.begin(), f.end());
        bool linked = false;
        for (Outer& o : outer) {
          if (o.used || o.v != f) continue;
          tet_.tet2tet[4 * t + k] = o.n;
          tet_.tet2tet[4 * o.n + o.back] = t;
          if (o.constrained) tet_.tet2flags[t] |= kConstrainedFaceFlag[k];
          o.used = linked = true;
          break;
        }
        for (std::size_t j = 0; j < fresh.size() && !linked; ++j) {
          if (j == i) continue;
          const int kk = find_face_slot(tet_, ids[j], f[0], f[1], f[2]);
          if (kk < 0) continue;
          tet_.tet2tet[4 * t + k] = ids[j];
          tet_.tet2tet[4 * ids[j] + kk] = t;
          linked = true;
        }
        REBAY_CHECK(linked, "internal: flip left a face without a neighbour");
      }
    }
    for (Index t : ids)
      for (int s = 0; s < 4; ++s) tet_.vert2tet[tet_.tet2vert[4 * t + s]] = t;
    touched_.insert(touched_.end(), ids.begin(), ids.end());
  }

  // Orders {a, b, c, d} positively; false if they are coplanar.
  bool positive(std::array<Index, 4>& v) const {
    const std::vector<Vec3>& x = tet_.points;
    const int o = orient3d(x[v[0]], x[v[1]], x[v[2]], x[v[3]]);
    if (o < 0) std::swap(v[0], v[1]);
    return o != 0;
  }

  bool try_flip23(Index t, int k) {
    const Index n = tet_.tet2tet[4 * t + k];
    if (!tet_.is_interior(n) || tet_.is_constrained(t, k)) return false;
    Index f[3];
    tet_.face_vertices(t, k, f);
    const Index d = tet_.tet2vert[4 * t + k];
    const Index e = tet_.tet2vert[4 * n + tet_.slot_of_neighbour(n, t)];
    const std::vector<Vec3>& x = tet_.points;
    // Valid iff the segment d e crosses the triangle's interior: the three tetrahedra around d e
    // have the same orientation.
    const int s0 = orient3d(x[d], x[e], x[f[0]], x[f[1]]);
    const int s1 = orient3d(x[d], x[e], x[f[1]], x[f[2]]);
    const int s2 = orient3d(x[d], x[e], x[f[2]], x[f[0]]);
    if (s0 == 0 || s0 != s1 || s1 != s2) return false;
    std::vector<std::array<Index, 4>> fresh = {{d, e, f[0], f[1]}, {d, e, f[1], f[2]}, {d, e, f[2], f[0]}};
    double q_new = 180;
    for (auto& v : fresh) {
      if (!positive(v)) return false;
      q_new = std::min(q_new, quality_of(v, x));
    }
    const double q_old = std::min(quality(t), quality(n));
    if (q_new <= q_old + 1e-6) return false;
    replace({t, n}, fresh);
    ++stats_.flips23;
    return true;
  }

  // Edge (slots i, j) of t: if exactly three interior tetrahedra surround it, try the 3-2 flip.
  bool try_flip32(Index t, int i, int j) {
    const Index d = tet_.tet2vert[4 * t + i], e = tet_.tet2vert[4 * t + j];
    std::vector<Index> ring;
    std::vector<Index> ring_vertices;
    int o0 = -1, o1 = -1;
    for (int s = 0; s < 4; ++s)
      if (s != i && s != j) (o0 < 0 ? o0 : o1) = s;
    Index cur = t;
    Index y = tet_.tet2vert[4 * t + o1];
    int cross = o0;  // cross the face opposite this slot (it holds d, e and y)
    for (int step = 0; step < 4; ++step) {
      if (!tet_.is_interior(cur)) return false;
      ring.push_back(cur);
      ring_vertices.push_back(y);
      if (tet_.is_constrained(cur, cross)) return false;
      const Index nxt = tet_.tet2tet[4 * cur + cross];
      if (nxt == t) break;
      // In nxt, the vertex other than d, e, y is the next ring vertex; we cross away from y.
      Index z = kNone;
      int zslot = -1, yslot = -1;
      for (int s = 0; s < 4; ++s) {
        const Index w = tet_.tet2vert[4 * nxt + s];
        if (w == y) yslot = s;
        else if (w != d && w != e) z = w, zslot = s;
      }
      if (yslot < 0 || zslot < 0) return false;
      (void)z;
      cur = nxt;
      cross = yslot;
      y = z;
    }
    if (ring.size() != 3 || tet_.tet2tet[4 * ring.back() + cross] != t) return false;
    const Index a = ring_vertices[0], b = ring_vertices[1], c = ring_vertices[2];
    const std::vector<Vec3>& x = tet_.points;
    const int sd = orient3d(x[a], x[b], x[c], x[d]), se = orient3d(x[a], x[b], x[c], x[e]);
    if (sd == 0 || se == 0 || sd == se) return false;
    std::vector<std::array<Index, 4>> fresh = {{a, b, c, d}, {a, b, c, e}};
    double q_new = 180;
    for (auto& v : fresh) {
      if (!positive(v)) return false;
      q_new = std::min(q_new, quality_of(v, x));
    }
    double q_old = 180;
    for (Index r : ring) q_old = std::min(q_old, quality(r));
    if (q_new <= q_old + 1e-6) return false;
    replace(ring, fresh);
    ++stats_.flips32;
    return true;
  }

  void try_flips(Index t) {
    for (int k = 0; k < 4; ++k)
      if (try_flip23(t, k)) return;
    static constexpr int kEdge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (const auto& e : kEdge)
      if (try_flip32(t, e[0], e[1])) return;
  }

  // ---- relocation ----
  // Calls visit(c) with the corners c[4] of each interior tetrahedron of v's star, v moved to x, until
  // visit returns false. Returns false if a real (non-ghost) tetrahedron of the star met on the way
  // would not be strictly positive.
  template <class Visit>
  bool visit_moved_star(Index v, const Vec3& x, Visit visit) const {
    const std::vector<Vec3>& p = tet_.points;
    for (Index t : star_) {
      if (tet_.is_ghost(t)) continue;
      const Vec3* c[4];
      for (int s = 0; s < 4; ++s) {
        const Index w = tet_.tet2vert[4 * t + s];
        c[s] = w == v ? &x : &p[w];
      }
      if (orient3d(*c[0], *c[1], *c[2], *c[3]) <= 0) return false;
      if (tet_.is_interior(t) && !visit(c)) return true;
    }
    return true;
  }

  // The smallest dihedral angle over the interior tetrahedra of v's star with v at x, or -1 if a
  // real tetrahedron of the star would not be strictly positive.
  double star_quality(Index v, const Vec3& x) const {
    double worst_cosine = -1;
    const bool valid = visit_moved_star(v, x, [&](const Vec3* const* c) {
      worst_cosine = std::max(worst_cosine, tet_min_dihedral_cosine(*c[0], *c[1], *c[2], *c[3]));
      return true;
    });
    return valid ? std::acos(std::min(worst_cosine, 1.0)) * (180.0 / M_PI) : -1;
  }

  // The smallest sigma over the interior tetrahedra of v's star with v at x, or -1 if a real
  // tetrahedron of the star would not be strictly positive. Stops at the first value <= floor (the
  // caller only asks whether the smallest exceeds floor).
  double star_sigma(Index v, const Vec3& x, double floor) const {
    double q = 1;
    const bool valid = visit_moved_star(v, x, [&](const Vec3* const* c) {
      q = std::min(q, tet_sigma(*c[0], *c[1], *c[2], *c[3]));
      return q > floor;
    });
    return valid ? q : -1;
  }

  Vec3 constrain(Index v, Vec3 x) const {
    const Vec3& p = tet_.points[v];
    const VertexFreedom& fr = freedom_[v];
    if (fr.freedom == Freedom::kPlane) {
      x[fr.axis] = p[fr.axis];
    } else if (fr.freedom == Freedom::kLine) {
      for (int a = 0; a < 3; ++a)
        if (a != fr.axis) x[a] = p[a];
    }
    return x;
  }

  void relocate(Index v) {
    if (freedom_[v].freedom == Freedom::kFixed) return;
    // (A hull vertex is on the surface; its moves keep the hull's planes, so its ghosts stay valid.)
    star_ = stars_.around(v);
    const Vec3 start = tet_.points[v];
    double best = star_quality(v, start);
    if (best < 0) return;
    Vec3 best_x = start;
    // Neighbours, their centroid, the mean edge length and the worst tetrahedron.
    Vec3 centroid = Vec3::Zero();
    double length = 0;
    int count = 0;
    Index worst = kNone;
    double worst_q = 181;
    for (Index t : star_) {
      for (int s = 0; s < 4; ++s) {
        const Index w = tet_.tet2vert[4 * t + s];
        if (w == v || w == kInfinite) continue;
        centroid += tet_.points[w];
        length += (tet_.points[w] - start).norm();
        ++count;
      }
      if (tet_.is_interior(t)) {
        const double q = quality(t);
        if (q < worst_q) worst_q = q, worst = t;
      }
    }
    if (count == 0) return;
    centroid /= count;
    length /= count;
    auto consider = [&](const Vec3& candidate) {
      const Vec3 x = constrain(v, candidate);
      const double q = star_quality(v, x);
      if (q > best + 1e-6) best = q, best_x = x;
    };
    // Good enough (well above the target): no need to search on.
    const double enough = options_.target_deg + 5.0;
    consider(centroid);
    consider(0.5 * (start + centroid));
    if (worst != kNone && best < enough) {
      // Away from the face opposite v in its worst tetrahedron (lifts a sliver's or cap's vertex).
      const int k = tet_.slot_of_vertex(worst, v);
      const int* f = kTetFace[k];
      const Vec3 normal = -(point(worst, f[1]) - point(worst, f[0])).cross(point(worst, f[2]) - point(worst, f[0])).normalized();
      for (double s : {0.05, 0.1, 0.2, 0.3}) consider(start + s * length * normal);
    }
    // Pattern search from the best point so far.
    double step = 0.15 * length;
    for (int level = 0; level < 4 && best < enough; ++level, step *= 0.5) {
      bool improved = true;
      for (int iter = 0; iter < 4 && improved && best < enough; ++iter) {
        improved = false;
        const Vec3 base = best_x;
        for (int a = 0; a < 3; ++a)
          for (double sign : {-1.0, 1.0}) {
            Vec3 c = base;
            c[a] += sign * step;
            const double before = best;
            consider(c);
            improved = improved || best > before;
          }
      }
    }
    if (best_x != start) {
      tet_.points[v] = best_x;
      ++stats_.moves;
      touched_.insert(touched_.end(), star_.begin(), star_.end());
    }
  }

  VolumeMesh& vm_;
  Tetrahedralisation& tet_;
  const SliverOptions& options_;
  SliverStats& stats_;
  VertexStars stars_;
  std::vector<Index> star_;
  std::vector<Index> touched_;  // tetrahedra created or moved in this round
  std::vector<double> sigma_;   // smoothing: sigma per tetrahedron
  std::vector<VertexFreedom> freedom_;
};

}  // namespace

double min_dihedral_deg(const Tetrahedralisation& tet) {
  double q = 180;
  for (Index t = 0; t < tet.num_tets(); ++t) {
    if (!tet.is_interior(t)) continue;
    const Index* v = &tet.tet2vert[4 * t];
    q = std::min(q, tet_min_dihedral(tet.points[v[0]], tet.points[v[1]], tet.points[v[2]], tet.points[v[3]]));
  }
  return q;
}

SliverStats remove_slivers(VolumeMesh& vm, const SliverOptions& options) {
  SliverStats stats;
  const auto t0 = std::chrono::steady_clock::now();
  stats.min_dihedral_before = min_dihedral_deg(vm.tet);
  if (!vm.tet.has_flags()) vm.tet.enable_flags();
  Improver improver(vm, options, stats);
  improver.smooth(options.smoothing_passes);
  improver.run();
  stats.min_dihedral_after = min_dihedral_deg(vm.tet);
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace rebay
