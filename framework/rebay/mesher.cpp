#include "rebay/mesher.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "core/error.hpp"
#include "geometry/triangle_geometry.hpp"
#include "delaunay/spatial_sort.hpp"
#include "rebay/bucket_queue.hpp"
#include "rebay/front_queue.hpp"
#include "rebay/renumber.hpp"
#include "rebay/smoothing.hpp"
#include "rebay/voronoi_point.hpp"

namespace rebay {

namespace {

using Clock = std::chrono::steady_clock;

// Asks for transparent huge pages on the untouched part of a large reserved array (Linux; elsewhere
// nothing). The insertion reads the mesh arrays at random once they outgrow the cache, and above
// ~1e6 triangles the 4 KiB pages' TLB misses became a cost that 1e5 does not pay: bench_mesher at
// 1e6 measured 10% less CPU with huge pages, 1e5 unchanged (docs/benchmarks.md). Only arrays of
// 4 MiB or more (not reached at 1e5 triangles), so small meshes never pay for a 2 MiB page fault.
template <class Vector>
void advise_huge_pages(const Vector& v) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  const std::size_t bytes = v.capacity() * sizeof(typename Vector::value_type);
  if (bytes < (std::size_t{4} << 20)) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1), last = (begin + bytes) & ~(kHuge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);  // advice only
#else
  (void)v;
#endif
}
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Triangle classes of section 6.1, one byte per slot. External triangles (and ghosts) are kExterior
// here as well as flagged in the triangulation: the front tests read only this dense array, not the
// neighbours' vertex arrays, which are cold in memory behind the front.
enum class Status : std::uint8_t { kUnset, kExterior, kAccepted, kActive, kWaiting };


class Generator {
 public:
  Generator(PlanarMesh& mesh, const SizeField& size, const MesherOptions& options, MesherStats& stats,
            const InitialClassification& initial = {})
      : mesh_(mesh), tri_(mesh.tri), size_(size), options_(options), stats_(stats), initial_(initial), inserter_(tri_) {
    rule_ = options.protection == BoundaryProtection::kConstrainedCavity ? CavityRule::kStopAtConstraints
                                                                         : CavityRule::kRejectExterior;
  }

  void run() {
    grow();
    for (Index t = 0; t < tri_.num_triangles(); ++t)
      status_[t] = tri_.is_dead(t) ? Status::kUnset : interior(t) ? Status::kWaiting : Status::kExterior;
    if (options_.method == MeshMethod::kVoronoiVertex) {
      run_voronoi_vertex();
    } else {
      run_voronoi_segment();
    }
  }

 private:
  // The prescribed circumradius f(x) of the paper.
  double f(const Vec2& x) const {
    const double h = size_.size(x);
    REBAY_CHECK(h > 0 && std::isfinite(h), "size field '" << size_.name() << "' gives h = " << h << " at ("
                                                          << x.x() << ", " << x.y()
                                                          << "); h must be positive and finite");
    return circumradius_from_edge_length(h);
  }
  const Vec2& vertex_point(Index t, int k) const { return tri_.points[tri_.tri2vert[3 * t + k]]; }

  void grow() {
    const std::size_t n = static_cast<std::size_t>(tri_.num_triangles());
    if (status_.size() < n) {
      status_.resize(n, Status::kUnset);
      sizes_.resize(n);
    }
  }
  bool interior(Index t) const { return tri_.is_real(t) && !tri_.is_exterior(t); }

  // Inserts x as a new vertex; returns false (and leaves no trace) if refused. `must_delete` is the
  // triangle the point was computed for: a point whose cavity does not contain it has landed
  // somewhere else (e.g. across a thin hole) and is refused as well.
  bool try_insert(const Vec2& x, Index must_delete) {
    if (options_.max_points > 0 && tri_.num_vertices() >= options_.max_points) {
      REBAY_FAIL("the mesh would exceed " << options_.max_points
                                          << " points; raise the limit or coarsen the size field");
    }
    if (stats_.inserted >= next_runaway_check_) check_runaway();
    const Index v = tri_.num_vertices();
    tri_.points.push_back(x);
    const Index seed = inserter_.locate(x, must_delete);
    bool ok = false;
    if (tri_.is_real(seed) && !tri_.is_exterior(seed)) {
      const Index* sv = &tri_.tri2vert[3 * seed];
      const bool duplicate = tri_.points[sv[0]] == x || tri_.points[sv[1]] == x || tri_.points[sv[2]] == x;
      if (!duplicate && inserter_.find_cavity(x, seed, rule_)) {
        const auto cavity = inserter_.deleted_triangles();
        ok = std::find(cavity.begin(), cavity.end(), must_delete) != cavity.end();
      }
    }
    if (!ok) {
      tri_.points.pop_back();
      ++stats_.rejected;
      return false;
    }
    for (Index t : inserter_.deleted_triangles()) {
      // Method 2's front holds exactly the kActive triangles: the dense status byte spares the
      // queue's per-slot record (a cache miss at 1e6 triangles) for the others.
      if (options_.method != MeshMethod::kVoronoiSegment || status_[t] == Status::kActive) front_erase(t);
      status_[t] = Status::kUnset;
    }
    inserter_.retriangulate_cavity(v);
    mesh_.vert_on_boundary.push_back(0);
    grow();
    ++stats_.inserted;
    if (options_.progress && (stats_.inserted & 0xFFFF) == 0) options_.progress(stats_.inserted);
    return true;
  }

  // ---- The runaway guard ----
  // A correct run inserts about as many points as the size field asks for: with triangles of
  // circumradius near f, some 0.5-0.8 per equilateral triangle of circumradius f(centroid) that
  // fits in the domain. A wrong circumradius (e.g. one that never lets a triangle be accepted) would
  // insert points forever instead, so after kRunawayFactor times that estimate (plus slack for
  // small angles and thin gaps) the run stops with an error. The estimate starts from the boundary
  // triangulation, which undersamples a graded field, so at the limit it is recomputed on the
  // current mesh (one size query per triangle, at most once per doubling of the limit) before the
  // guard fires; it cannot change a run that finishes below the limit.
  static constexpr double kRunawayFactor = 8.0;
  static double equilateral_triangles(double area, double f_local) {
    return area / (0.75 * std::sqrt(3.0) * f_local * f_local);  // the equilateral triangle has 3 sqrt(3) / 4 f^2
  }
  double runaway_limit(double expected_triangles) const {
    const double slack = 1000.0 + 10.0 * static_cast<double>(tri_.num_vertices() - stats_.inserted);
    return kRunawayFactor * expected_triangles + slack;
  }
  void set_runaway_estimate(double expected_triangles) {
    reserve_for(expected_triangles);
    next_runaway_check_ = static_cast<std::int64_t>(std::min(runaway_limit(expected_triangles), 9e18));
  }
  // Reserves the arrays that grow with every insertion for the estimated final size, so that they
  // are not copied and cleared again at every doubling (docs/benchmarks.md). Only a reservation:
  // an estimate that is off changes nothing but memory (capped at 2^24 triangles).
  void reserve_for(double expected_triangles) {
    if (!(expected_triangles > 0)) return;
    const auto grow_by = static_cast<std::size_t>(std::min(1.1 * expected_triangles, 16777216.0));
    const std::size_t slots = static_cast<std::size_t>(tri_.num_triangles()) + grow_by;
    const std::size_t points = tri_.points.size() + grow_by / 2;
    tri_.points.reserve(points);
    if (!tri_.vert2tri.empty()) tri_.vert2tri.reserve(points);
    mesh_.vert_on_boundary.reserve(points);
    tri_.tri2vert.reserve(3 * slots);
    tri_.tri2tri.reserve(3 * slots);
    if (tri_.has_flags()) tri_.tri2flags.reserve(slots);
    status_.reserve(slots);
    sizes_.reserve(slots);
    if (buckets_on_) buckets_.reserve_slots(slots);
    advise_huge_pages(tri_.points);
    advise_huge_pages(tri_.tri2vert);
    advise_huge_pages(tri_.tri2tri);
    advise_huge_pages(sizes_);
  }

  void check_runaway() {
    ++stats_.guard_recounts;
    double expected = 0.0;
    for (Index t = 0; t < tri_.num_triangles(); ++t) {
      if (!interior(t)) continue;
      const Vec2 &a = vertex_point(t, 0), &b = vertex_point(t, 1), &c = vertex_point(t, 2);
      expected += equilateral_triangles(std::abs(signed_area(a, b, c)), f((a + b + c) / 3.0));
    }
    const double limit = runaway_limit(expected);
    REBAY_CHECK(static_cast<double>(stats_.inserted) < limit,
                "the mesher has inserted " << stats_.inserted << " points where size field '" << size_.name()
                                           << "' asks for about " << expected
                                           << " triangles: stopped (a wrong circumradius, or a size field "
                                              "that is not the same function from call to call?)");
    next_runaway_check_ = std::max(2 * stats_.inserted, static_cast<std::int64_t>(std::min(limit, 9e18)));
  }

  // ---- Method 1, section 5 ----
  double alpha(Index t, Vec2& centre) const {
    const Vec2 &a = vertex_point(t, 0), &b = vertex_point(t, 1), &c = vertex_point(t, 2);
    centre = circumcentre(a, b, c);
    return (centre - a).norm() / f(centre);
  }

  void run_voronoi_vertex() {
    Vec2 centre;
    double expected = 0.0;
    for (Index t = 0; t < tri_.num_triangles(); ++t) {
      if (!interior(t)) continue;
      const double a = alpha(t, centre);
      if (a >= 1.0) queue_.push(t, a);
      const double rho = (centre - vertex_point(t, 0)).norm();
      const double area = std::abs(signed_area(vertex_point(t, 0), vertex_point(t, 1), vertex_point(t, 2)));
      expected += equilateral_triangles(area, rho / a);
    }
    set_runaway_estimate(expected);
    while (!queue_.empty()) {
      const Index top = queue_.pop();
      alpha(top, centre);
      if (!try_insert(centre, top)) continue;  // discarded (section 4): the triangle stays as it is
      for (Index t : inserter_.new_triangles()) {
        const double a = alpha(t, centre);
        if (a >= 1.0) queue_.push(t, a);
      }
    }
  }

  // ---- Method 2, section 6 ----
  // Is edge k of t on the front: shared with an accepted or an external triangle?
  bool on_front(Index t, int k) const {
    const Status s = status_[tri_.tri2tri[3 * t + k]];
    return s == Status::kAccepted || s == Status::kExterior || tri_.is_constrained(t, k);
  }

  // The circumradius and the local prescribed circumradius of a triangle, cached per slot when the
  // triangle is classified: the front key is rho (the paper) or rho / f.
  double circumradius_of(const Vec2& a, const Vec2& b, const Vec2& c) const {
    return options_.testing_circumradius ? options_.testing_circumradius(a, b, c) : circumradius(a, b, c);
  }
  void set_size(Index t, double rho, double f_local, const Vec2& where) {
    double key = options_.front_order == FrontOrder::kCircumradius ? rho : rho / f_local;
    if (quantise_) key = std::floor(levels_ * key);  // the level; the bucket queue's order is the same
    if (region_bits_ > 0) key = region_major(key, where);
    sizes_[t] = {rho, key};
  }

  // ---- Regions of method 2's front (MesherOptions::front_region_triangles) ----
  // The bounding box is cut into 4^region_bits_ cells, numbered along a Hilbert curve; a triangle's
  // bucket is (cell, level), cell-major, so the front refines one cell through all its levels
  // before the next cell (adjacent along the curve) starts. Levels of kRegionLevels and more (the
  // first slivers of a boundary triangulation) stay global and come first.
  static constexpr Index kRegionLevels = 2048;
  static constexpr int kMaxRegionBits = 4;
  double region_major(double level, const Vec2& where) const {
    const Index regions = Index{1} << (2 * region_bits_);
    if (level >= kRegionLevels) return level + static_cast<double>(regions * kRegionLevels);
    const double cells = static_cast<double>(Index{1} << region_bits_);
    auto cell = [&](double x, double lo, double extent) {
      return static_cast<std::uint32_t>(std::clamp((x - lo) / extent * cells, 0.0, cells - 1.0));
    };
    const Vec2 extent = (box_hi_ - box_lo_).cwiseMax(Vec2::Constant(1e-300));
    const auto r = static_cast<Index>(hilbert_index(cell(where.x(), box_lo_.x(), extent.x()),
                                                    cell(where.y(), box_lo_.y(), extent.y()), region_bits_));
    return level + static_cast<double>((regions - 1 - r) * kRegionLevels);
  }
  // Chooses the cells for `expected` triangles and sizes the bucket queue for them.
  void set_regions(double expected) {
    region_bits_ = 0;
    const double per_region = static_cast<double>(options_.front_region_triangles);
    if (!buckets_on_ || !(per_region > 0)) return;
    while (region_bits_ < kMaxRegionBits && expected > per_region * static_cast<double>(Index{1} << (2 * region_bits_)))
      ++region_bits_;
    if (region_bits_ == 0) return;
    box_lo_ = box_hi_ = tri_.points.front();
    for (const Vec2& p : tri_.points) box_lo_ = box_lo_.cwiseMin(p), box_hi_ = box_hi_.cwiseMax(p);
    buckets_ = BucketQueue((Index{1} << (2 * region_bits_)) * kRegionLevels);
  }

  // Section 6.1: a non-accepted triangle is active when one of its neighbours is accepted or
  // external, otherwise waiting.
  void update_activity(Index t) {
    const Status s = status_[t];
    if (s != Status::kActive && s != Status::kWaiting) return;
    const bool active = on_front(t, 0) || on_front(t, 1) || on_front(t, 2);
    if (active) {
      if (status_[t] != Status::kActive) {
        status_[t] = Status::kActive;
        front_push(t, sizes_[t].key, quantise_ ? tri_.num_vertices() : 0);
      }
    } else {
      if (status_[t] == Status::kActive) front_erase(t);
      status_[t] = Status::kWaiting;
    }
  }

  // Section 6.3: new triangle t (with the new vertex v) is accepted when rho_t / f(M) < delta, M the
  // midpoint of the edge opposite v. (The transcription prints rho_M / rho_i < delta; NOTES.md.)
  void classify_new(Index t, Index v) {
    const int k = tri_.slot_of_vertex(t, v);
    const Vec2 &a = vertex_point(t, 0), &b = vertex_point(t, 1), &c = vertex_point(t, 2);
    const Index i = tri_.tri2vert[3 * t + next3(k)], j = tri_.tri2vert[3 * t + prev3(k)];
    // The triangle on the front edge PQ that the point was placed from: f(M) is already known.
    const bool on_pq = (i == pq_[0] && j == pq_[1]) || (i == pq_[1] && j == pq_[0]);
    const double rho = circumradius_of(a, b, c);
    const double f_m = on_pq ? f_pq_ : f(0.5 * (tri_.points[i] + tri_.points[j]));
    set_size(t, rho, f_m, (a + b + c) / 3.0);
    status_[t] = rho < options_.delta * f_m ? Status::kAccepted : Status::kWaiting;
  }

  // The front of method 2: buckets for quantised keys (rebay/bucket_queue.hpp), else the heap.
  void front_push(Index t, double key, Index stamp) {
    if (buckets_on_) {
      buckets_.push(t, key, stamp);
    } else {
      queue_.push(t, key, stamp);
    }
  }
  void front_erase(Index t) {
    if (buckets_on_) {
      buckets_.erase(t);
    } else {
      queue_.erase(t);
    }
  }
  bool front_empty() const { return buckets_on_ ? buckets_.empty() : queue_.empty(); }
  Index front_top() { return buckets_on_ ? buckets_.top() : queue_.top(); }

  void accept(Index t) {
    status_[t] = Status::kAccepted;
    front_erase(t);
    for (int k = 0; k < 3; ++k) update_activity(tri_.tri2tri[3 * t + k]);
  }

  void run_voronoi_segment() {
    // Section 6, step 3: classify the boundary triangulation's internal triangles.
    // First the estimate of the final size, which chooses the front's regions.
    double expected = 0.0;
    auto local_f = [&](Index t) {
      const Vec2 &a = vertex_point(t, 0), &b = vertex_point(t, 1), &c = vertex_point(t, 2);
      return initial_.f ? (*initial_.f)[t] : f((a + b + c) / 3.0);
    };
    for (Index t = 0; t < tri_.num_triangles(); ++t) {
      if (!interior(t) || (initial_.accepted && (*initial_.accepted)[t])) continue;
      expected += equilateral_triangles(std::abs(signed_area(vertex_point(t, 0), vertex_point(t, 1),
                                                             vertex_point(t, 2))), local_f(t));
    }
    set_regions(expected);
    set_runaway_estimate(expected);
    for (Index t = 0; t < tri_.num_triangles(); ++t) {
      if (!interior(t)) continue;
      if (initial_.accepted && (*initial_.accepted)[t]) {
        status_[t] = Status::kAccepted;
        continue;
      }
      const Vec2 &a = vertex_point(t, 0), &b = vertex_point(t, 1), &c = vertex_point(t, 2);
      const double rho = circumradius_of(a, b, c), f_c = local_f(t);
      set_size(t, rho, f_c, (a + b + c) / 3.0);
      status_[t] = !initial_.accepted && rho < options_.delta * f_c ? Status::kAccepted : Status::kWaiting;
    }
    for (Index t = 0; t < tri_.num_triangles(); ++t) update_activity(t);

    while (!front_empty()) {
      const Index t = front_top();
      // The shortest edge PQ shared with an accepted or external neighbour.
      int best = -1;
      double best_length = INFINITY;
      for (int k = 0; k < 3; ++k) {
        if (!on_front(t, k)) continue;
        const double length = (vertex_point(t, prev3(k)) - vertex_point(t, next3(k))).squaredNorm();
        if (length < best_length) best_length = length, best = k;
      }
      if (best < 0) {  // no longer on the front
        update_activity(t);
        continue;
      }
      const Vec2& p = vertex_point(t, next3(best));
      const Vec2& q = vertex_point(t, prev3(best));
      const Vec2 centre = circumcentre(vertex_point(t, 0), vertex_point(t, 1), vertex_point(t, 2));
      const double rho_active = sizes_[t].rho;
      const Vec2 pq = q - p;
      const Vec2 inward = Vec2(-pq.y(), pq.x()).normalized();  // the active triangle is left of p->q
      pq_[0] = tri_.tri2vert[3 * t + next3(best)], pq_[1] = tri_.tri2vert[3 * t + prev3(best)];
      f_pq_ = f(0.5 * (p + q));
      const VoronoiPoint x = voronoi_segment_point(p, q, centre, rho_active, inward, f_pq_);
      bool inserted = try_insert(x.x, t);
      if (x.at_voronoi_vertex) ++stats_.fallback_vertex;
      if (!inserted && !x.at_voronoi_vertex) {
        inserted = try_insert(centre, t);
        if (inserted) ++stats_.fallback_vertex;
      }
      if (!inserted) {
        accept(t);  // set aside: the paper discards the point; the triangle stays as it is
        continue;
      }
      // Section 6.3: classify the new triangles, then the activity of them and their neighbours.
      const Index v = tri_.num_vertices() - 1;
      const auto fresh = inserter_.new_triangles();
      for (Index n : fresh) classify_new(n, v);
      for (Index n : fresh) {
        update_activity(n);
        for (int k = 0; k < 3; ++k) update_activity(tri_.tri2tri[3 * n + k]);
      }
    }
  }

  PlanarMesh& mesh_;
  Triangulation& tri_;
  const SizeField& size_;
  const MesherOptions& options_;
  MesherStats& stats_;
  InitialClassification initial_;
  BowyerWatson inserter_;
  CavityRule rule_;
  std::vector<Status> status_;
  struct SlotSize {
    double rho, key;  // circumradius and front key, together: one cache line per front triangle
  };
  std::vector<SlotSize> sizes_;
  Index pq_[2] = {kNone, kNone};   // method 2: the front edge of the current insertion and f at its midpoint
  double f_pq_ = 0.0;
  std::int64_t next_runaway_check_ = std::numeric_limits<std::int64_t>::max();
  // Quantised relative keys, ties newest-first (MesherOptions::front_key_levels).
  bool quantise_ = options_.front_order == FrontOrder::kRelativeCircumradius && options_.front_key_levels > 0;
  double levels_ = options_.front_key_levels;
  bool buckets_on_ = quantise_ && options_.method == MeshMethod::kVoronoiSegment;
  FrontQueue queue_;
  BucketQueue buckets_{buckets_on_ ? Index{1} << 14 : 0};  // its per-level tables only for method 2
  int region_bits_ = 0;  // 4^region_bits_ front regions (set_regions)
  Vec2 box_lo_ = Vec2::Zero(), box_hi_ = Vec2::Zero();
};

}  // namespace

namespace {

// Insertion, then (for a new mesh) the renumbering for locality, then smoothing. The adaptive loop
// calls generate_interior on a mesh whose vertex ids it keeps track of, so only generate_mesh
// renumbers.
MesherStats interior_points(PlanarMesh& mesh, const SizeField& size, const MesherOptions& options,
                            bool renumber, const InitialClassification& initial = {}) {
  MesherStats stats;
  const Index first_interior = mesh.tri.num_vertices();
  const auto t0 = Clock::now();
  // A new mesh gets its vert2tri rebuilt after the renumbering, so the insertion does not keep it
  // up to date (one more array written at random per new triangle).
  const bool rebuild_vert2tri = renumber && !mesh.tri.vert2tri.empty();
  if (rebuild_vert2tri) mesh.tri.vert2tri.clear();
  Generator(mesh, size, options, stats, initial).run();
  if (renumber) renumber_for_locality(mesh, first_interior);
  if (rebuild_vert2tri) mesh.tri.build_vert2tri();
  stats.seconds_insert = seconds_since(t0);
  if (options.smoothing_passes > 0) {
    const auto t1 = Clock::now();
    const SmoothingResult s = laplacian_smooth(mesh, options.smoothing_passes, options.flip_after_smoothing);
    stats.smoothing_moves = s.moves;
    stats.flips = s.flips;
    stats.seconds_smooth = seconds_since(t1);
  }
  return stats;
}

}  // namespace

MesherStats generate_interior(PlanarMesh& mesh, const SizeField& size, const MesherOptions& options,
                              const InitialClassification& initial) {
  return interior_points(mesh, size, options, false, initial);
}

PlanarMesh generate_mesh(const Domain& domain, const SizeField& size, const MesherOptions& options,
                         MesherStats* stats_out) {
  const auto t0 = Clock::now();
  PlanarMesh mesh = triangulate_boundary(discretise_boundary(domain, size));
  const double boundary_seconds = seconds_since(t0);
  MesherStats stats = interior_points(mesh, size, options, true);
  stats.seconds_boundary = boundary_seconds;
  stats.recovery_points = mesh.recovery_points;
  if (stats_out) *stats_out = stats;
  return mesh;
}

Mesh2 to_mesh2(const PlanarMesh& mesh) {
  const Triangulation& tri = mesh.tri;
  Mesh2 out;
  std::vector<Index> old2new(tri.points.size(), kNone);
  for (Index t = 0; t < tri.num_triangles(); ++t) {
    if (!tri.is_real(t) || tri.is_exterior(t)) continue;
    for (int k = 0; k < 3; ++k) {
      Index& id = old2new[tri.tri2vert[3 * t + k]];
      if (id == kNone) {
        id = out.num_points();
        out.points.push_back(tri.points[tri.tri2vert[3 * t + k]]);
      }
      out.tri2vert.push_back(id);
    }
  }
  out.marker_names = mesh.boundary.marker_names;
  for (const BoundaryEdge& e : mesh.boundary.edges) {
    out.bedge2vert.push_back(old2new[e.a]);
    out.bedge2vert.push_back(old2new[e.b]);
    out.bedge2marker.push_back(mesh.boundary.marker_of(e));
  }
  return out;
}

}  // namespace rebay
