#include "tet/mesher3.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <queue>

#include "core/error.hpp"
#include "rebay/voronoi_point.hpp"
#include "tet/bowyer_watson3.hpp"
#include "tet/tet_geometry.hpp"

namespace rebay {

namespace {

// Tetrahedron classes of section 6.1 (external tetrahedra are tet.is_exterior() and the ghosts).
enum class Status : std::uint8_t { kUnset, kAccepted, kActive, kWaiting };

// The heap orders by key, then by push order (later first). Keys are rounded to buckets of ratio
// `bucket` (see TetMesherOptions::front_bucket): within a bucket the most recently pushed
// tetrahedron, next to the last insertion, comes first, so that consecutive insertions stay close
// in space and in memory.
struct HeapEntry {
  double key;
  std::uint64_t seq;
  Index t;
  std::uint32_t version;
  bool operator<(const HeapEntry& o) const { return key < o.key || (key == o.key && seq < o.seq); }
};

class Generator {
 public:
  Generator(VolumeMesh& vm, const SizeField& size, const TetMesherOptions& options, TetMesherStats& stats)
      : vm_(vm), tet_(vm.tet), size_(size), options_(options), stats_(stats), inserter_(tet_) {
    rule_ = options.protection == BoundaryProtection::kConstrainedCavity ? CavityRule::kStopAtConstraints
                                                                         : CavityRule::kRejectExterior;
    if (options.front_bucket > 1.0) log_bucket_ = std::log(options.front_bucket);
    std::vector<HeapEntry> storage;
    storage.reserve(1024);
    heap_ = std::priority_queue<HeapEntry>(std::less<HeapEntry>(), std::move(storage));
  }

  void run() {
    grow();
    if (options_.method == MeshMethod::kVoronoiVertex) {
      run_voronoi_vertex();
    } else {
      run_voronoi_segment();
    }
  }

 private:
  double h(const Vec3& x) const {
    const double v = size_.size3(x);
    REBAY_CHECK(v > 0 && std::isfinite(v), "size field '" << size_.name() << "' gives h = " << v << " at ("
                                                          << x.x() << ", " << x.y() << ", " << x.z()
                                                          << "); h must be positive and finite");
    return v;
  }
  // The prescribed circumradius f(x) of the paper, for tetrahedra.
  double f(const Vec3& x) const { return tet_circumradius_from_edge_length(h(x)); }
  const Vec3& point(Index t, int k) const { return tet_.points[tet_.tet2vert[4 * t + k]]; }
  Vec3 circumcentre(Index t) const { return tet_circumcentre(point(t, 0), point(t, 1), point(t, 2), point(t, 3)); }
  double circumradius(Index t) const { return (circumcentre(t) - point(t, 0)).norm(); }
  Vec3 centroid(Index t) const { return 0.25 * (point(t, 0) + point(t, 1) + point(t, 2) + point(t, 3)); }

  void grow() {
    const std::size_t n = static_cast<std::size_t>(tet_.num_tets());
    if (status_.size() < n) {
      status_.resize(n, Status::kUnset);
      version_.resize(n, 0);
      key_.resize(n, 0.0);
    }
  }
  bool interior(Index t) const { return tet_.is_interior(t); }
  void push(Index t, double key) {
    if (log_bucket_ > 0) key = std::floor(std::log(key) / log_bucket_);
    heap_.push({key, ++seq_, t, version_[t]});
  }
  bool current(const HeapEntry& e) const { return version_[e.t] == e.version; }

  // Inserts x as a new vertex; false (and no trace) if refused. The cavity must contain
  // `must_delete`, the tetrahedron the point was computed for (else it landed elsewhere).
  bool try_insert(const Vec3& x, Index must_delete) {
    if (options_.max_points > 0 && tet_.num_vertices() >= options_.max_points) {
      REBAY_FAIL("the mesh would exceed " << options_.max_points
                                          << " points; raise the limit or coarsen the size field");
    }
    if (!std::isfinite(x.x()) || !std::isfinite(x.y()) || !std::isfinite(x.z())) {
      ++stats_.rejected;
      return false;
    }
    const Index v = tet_.num_vertices();
    tet_.points.push_back(x);
    const Index seed = inserter_.locate(x, must_delete);
    bool ok = false;
    if (interior(seed)) {
      const Index* sv = &tet_.tet2vert[4 * seed];
      const bool duplicate = tet_.points[sv[0]] == x || tet_.points[sv[1]] == x || tet_.points[sv[2]] == x ||
                             tet_.points[sv[3]] == x;
      if (!duplicate && inserter_.find_cavity(x, seed, rule_)) {
        const auto cavity = inserter_.deleted_tets();
        ok = std::find(cavity.begin(), cavity.end(), must_delete) != cavity.end();
        if (ok && options_.min_vertex_distance > 0) {
          const double limit = options_.min_vertex_distance * h(x);
          const double limit2 = limit * limit;
          for (Index t : cavity) {
            for (int k = 0; k < 4 && ok; ++k) ok = (point(t, k) - x).squaredNorm() >= limit2;
            if (!ok) break;
          }
        }
      }
    }
    if (!ok) {
      tet_.points.pop_back();
      ++stats_.rejected;
      return false;
    }
    for (Index t : inserter_.deleted_tets()) {
      ++version_[t];
      status_[t] = Status::kUnset;
    }
    inserter_.retriangulate_cavity(v);
    vm_.vert_on_surface.push_back(0);
    grow();
    ++stats_.inserted;
    if (options_.progress && (stats_.inserted & 0xFFFF) == 0) options_.progress(stats_.inserted);
    return true;
  }

  // ---- Method 1, section 5 ----
  double alpha(Index t, Vec3& centre) const {
    centre = circumcentre(t);
    return (centre - point(t, 0)).norm() / f(centre);
  }

  void run_voronoi_vertex() {
    Vec3 centre;
    for (Index t = 0; t < tet_.num_tets(); ++t) {
      if (!interior(t)) continue;
      const double a = alpha(t, centre);
      if (a >= 1.0) push(t, a);
    }
    while (!heap_.empty()) {
      const HeapEntry e = heap_.top();
      heap_.pop();
      if (!current(e) || !interior(e.t)) continue;
      alpha(e.t, centre);
      if (!try_insert(centre, e.t)) {
        ++version_[e.t];  // discarded (section 4): the tetrahedron stays as it is
        continue;
      }
      for (Index t : inserter_.new_tets()) {
        const double a = alpha(t, centre);
        if (a >= 1.0) push(t, a);
      }
    }
  }

  // ---- Method 2, section 6 ----
  // Is face k of t on the front: shared with an accepted or an exterior tetrahedron (or a surface)?
  bool on_front(Index t, int k) const {
    const Index n = tet_.tet2tet[4 * t + k];
    return tet_.is_constrained(t, k) || !interior(n) || status_[n] == Status::kAccepted;
  }

  // The heap key of an active tetrahedron, computed once when it is classified (key_).
  double key_of(double rho, double f_local) const {
    return options_.front_order == FrontOrder::kCircumradius ? rho : rho / f_local;
  }

  // Section 6.1: a non-accepted tetrahedron is active when a neighbour is accepted or exterior.
  void update_activity(Index t) {
    if (!interior(t) || status_[t] == Status::kAccepted) return;
    const bool active = on_front(t, 0) || on_front(t, 1) || on_front(t, 2) || on_front(t, 3);
    if (active) {
      if (status_[t] != Status::kActive) {
        status_[t] = Status::kActive;
        ++version_[t];
        push(t, key_[t]);
      }
    } else {
      if (status_[t] == Status::kActive) ++version_[t];
      status_[t] = Status::kWaiting;
    }
  }

  // Section 6.3: new tetrahedron t (with the new vertex v) is accepted when rho_t < delta f(M), M the
  // centroid of the face opposite v. (The transcription prints rho_M / rho_i < delta; NOTES.md.)
  void classify_new(Index t, Index v) {
    const int k = tet_.slot_of_vertex(t, v);
    const int* fk = kTetFace[k];
    const Vec3 m = (point(t, fk[0]) + point(t, fk[1]) + point(t, fk[2])) / 3.0;
    const double rho = circumradius(t), f_m = f(m);
    status_[t] = rho < options_.delta * f_m ? Status::kAccepted : Status::kWaiting;
    key_[t] = key_of(rho, f_m);
  }

  void accept(Index t) {
    status_[t] = Status::kAccepted;
    ++version_[t];
    for (int k = 0; k < 4; ++k) update_activity(tet_.tet2tet[4 * t + k]);
  }

  // The point on the Voronoi segment dual to face k of active tetrahedron t (section 6.2 in 3D).
  //
  // Derivation. Let the face PQR have circumcentre M and circumradius p, and n the unit normal of
  // the face pointing into t. Every sphere through P, Q, R has its centre on the line M + s n and
  // radius rho = sqrt(p^2 + s^2), so rho >= p. A point X = M + d n (d > 0) lies on that sphere iff
  // (d - s)^2 = p^2 + s^2, i.e. d = s + rho with s = sqrt(rho^2 - p^2): the tetrahedron XPQR has
  // circumradius rho exactly when d = rho + sqrt(rho^2 - p^2) — the paper's formula, with p now the
  // face's circumradius. The Voronoi segment dual to the face runs along the same line from the
  // neighbour's circumcentre to C_A = M + q n, t's circumcentre; X stays inside t's circumsphere
  // (so that t is deleted) iff d < q, and the sphere through P, Q, R and C_A has radius
  // (p^2 + q^2) / (2 q) (from (q - s)^2 = p^2 + s^2), hence the same limit
  //   rho_hat = min(max(f(M), p), (p^2 + q^2) / (2 q)).
  // For a regular target on an equilateral face of edge h (p = h / sqrt 3, rho = h sqrt(6) / 4),
  // d = h sqrt(2/3), the height of the regular tetrahedron. voronoi_segment_step() (shared with 2D)
  // evaluates this, with the same fallbacks to C_A.
  struct Candidate {
    Vec3 x, centre;
    bool at_vertex;
  };
  Candidate voronoi_segment_candidate(Index t, int k) const {
    const int* fk = kTetFace[k];
    const Vec3 &a = point(t, fk[0]), &b = point(t, fk[1]), &c = point(t, fk[2]);
    const Vec3 m = triangle_circumcentre3(a, b, c);
    const double p = (m - a).norm();
    const Vec3 inward = -(b - a).cross(c - a).normalized();  // face k is CCW seen from outside t
    const Vec3 centre = circumcentre(t);
    const double rho_active = (centre - point(t, 0)).norm();
    const double q = (centre - m).dot(inward);
    const double rho_m = f((a + b + c) / 3.0);
    const VoronoiStep step = voronoi_segment_step(p, q, rho_active, rho_m);
    return {step.at_voronoi_vertex ? centre : Vec3(m + step.d * inward), centre, step.at_voronoi_vertex};
  }

  void run_voronoi_segment() {
    // Section 6, step 3: classify the boundary tetrahedralisation's interior tetrahedra.
    for (Index t = 0; t < tet_.num_tets(); ++t) {
      if (!interior(t)) continue;
      const double rho = circumradius(t), f_c = f(centroid(t));
      status_[t] = rho < options_.delta * f_c ? Status::kAccepted : Status::kWaiting;
      key_[t] = key_of(rho, f_c);
    }
    for (Index t = 0; t < tet_.num_tets(); ++t) update_activity(t);

    while (!heap_.empty()) {
      const HeapEntry e = heap_.top();
      heap_.pop();
      const Index t = e.t;
      if (!current(e) || status_[t] != Status::kActive) continue;
      // The smallest face (by circumradius) shared with an accepted or exterior neighbour.
      int best = -1;
      double best_size = INFINITY;
      for (int k = 0; k < 4; ++k) {
        if (!on_front(t, k)) continue;
        const int* fk = kTetFace[k];
        const Vec3 &a = point(t, fk[0]), &b = point(t, fk[1]), &c = point(t, fk[2]);
        const double r = (triangle_circumcentre3(a, b, c) - a).squaredNorm();
        if (r < best_size) best_size = r, best = k;
      }
      if (best < 0) {
        update_activity(t);
        continue;
      }
      const Candidate x = voronoi_segment_candidate(t, best);
      bool inserted = try_insert(x.x, t);
      if (x.at_vertex && inserted) ++stats_.fallback_vertex;
      if (!inserted && !x.at_vertex) {
        inserted = try_insert(x.centre, t);
        if (inserted) ++stats_.fallback_vertex;
      }
      if (!inserted) {
        accept(t);  // set aside: the paper discards the point; the tetrahedron stays as it is
        continue;
      }
      // Section 6.3: classify the new tetrahedra, then the activity of them and their neighbours.
      const Index v = tet_.num_vertices() - 1;
      // The neighbours that are not new are those across each new tetrahedron's face opposite v.
      const auto fresh = inserter_.new_tets();
      for (Index n : fresh) classify_new(n, v);
      for (Index n : fresh) {
        update_activity(n);
        update_activity(tet_.tet2tet[4 * n + tet_.slot_of_vertex(n, v)]);
      }
    }
  }

  VolumeMesh& vm_;
  Tetrahedralisation& tet_;
  const SizeField& size_;
  const TetMesherOptions& options_;
  TetMesherStats& stats_;
  TetInserter inserter_;
  CavityRule rule_;
  std::vector<Status> status_;
  std::vector<std::uint32_t> version_;
  std::vector<double> key_;  // heap key (relative circumradius) of each classified tetrahedron
  std::priority_queue<HeapEntry> heap_;
  std::uint64_t seq_ = 0;
  double log_bucket_ = 0;  // log(options.front_bucket), 0 = exact keys
};

}  // namespace

TetMesherStats generate_volume(VolumeMesh& vm, const SizeField& size, const TetMesherOptions& options) {
  TetMesherStats stats;
  const auto t0 = std::chrono::steady_clock::now();
  Generator(vm, size, options, stats).run();
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

Mesh3 to_mesh3(const VolumeMesh& vm, std::vector<Index>* old2new_out) {
  const Tetrahedralisation& tet = vm.tet;
  Mesh3 out;
  std::vector<Index> old2new(tet.points.size(), kNone);
  for (Index t = 0; t < tet.num_tets(); ++t) {
    if (!tet.is_interior(t)) continue;
    for (int k = 0; k < 4; ++k) {
      Index& id = old2new[tet.tet2vert[4 * t + k]];
      if (id == kNone) {
        id = out.num_points();
        out.points.push_back(tet.points[tet.tet2vert[4 * t + k]]);
      }
      out.tet2vert.push_back(id);
    }
  }
  const SurfaceMesh& s = vm.surface;
  out.marker_names = s.marker_names;
  for (Index f = 0; f < s.num_triangles(); ++f) {
    for (int j = 0; j < 3; ++j) out.bface2vert.push_back(old2new[s.tri2vert[3 * f + j]]);
    out.bface2marker.push_back(s.tri2marker[f]);
  }
  if (old2new_out) *old2new_out = std::move(old2new);
  return out;
}

}  // namespace rebay
