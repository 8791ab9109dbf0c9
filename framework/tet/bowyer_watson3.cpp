#include "tet/bowyer_watson3.hpp"

#include <algorithm>
#include <bit>

#include "core/error.hpp"
#include "geometry/predicates.hpp"
#include "tet/conflict.hpp"

namespace rebay {

Index TetInserter::locate(const Vec3& p, Index hint) {
  Index t = hint;
  if (t < 0 || t >= tet_.num_tets() || tet_.is_dead(t)) {
    t = kNone;
    for (Index s = 0; s < tet_.num_tets(); ++s)
      if (!tet_.is_dead(s)) {
        t = s;
        break;
      }
    REBAY_CHECK(t != kNone, "locate: the tetrahedralisation is empty");
  }
  if (tet_.is_ghost(t)) t = tet_.tet2tet[4 * t + 3];
  Index previous = kNone;
  // Visibility walk with a random first face (remembering stochastic walk: no cycles, also on
  // non-Delaunay tetrahedralisations). The step cap only guards against a corrupted structure.
  const std::int64_t max_steps = 64 + 8 * static_cast<std::int64_t>(tet_.num_tets());
  const std::vector<Vec3>& x = tet_.points;
  for (std::int64_t step = 0; step < max_steps; ++step) {
    if (tet_.is_ghost(t)) return t;
    const Index* v = &tet_.tet2vert[4 * t];
    rng_ ^= rng_ << 13;
    rng_ ^= rng_ >> 17;
    rng_ ^= rng_ << 5;
    const int first = static_cast<int>(rng_ & 3u);
    Index next = kNone;
    for (int i = 0; i < 4; ++i) {
      const int k = (first + i) & 3;
      const Index n = tet_.tet2tet[4 * t + k];
      if (n == previous) continue;  // we came from there: p is on this side of that face
      const int* f = kTetFace[k];
      if (orient3d_axis_aware(x[v[f[0]]], x[v[f[1]]], x[v[f[2]]], p) > 0) {
        next = n;
        break;
      }
    }
    if (next == kNone) return t;
    previous = t;
    t = next;
  }
  REBAY_FAIL("locate: the walk did not terminate (corrupted tetrahedralisation?)");
}

void TetInserter::grow_marks() {
  if (mark_.size() < static_cast<std::size_t>(tet_.num_tets()))
    mark_.resize(static_cast<std::size_t>(tet_.num_tets()) * 3 / 2 + 256, 0);
}

void TetInserter::next_stamp() {
  if (stamp_out_ >= 0xFFFFFFF0u) {
    std::fill(mark_.begin(), mark_.end(), 0u);
    stamp_out_ = 0;
  }
  stamp_in_ = stamp_out_ + 2;
  stamp_candidate_ = stamp_in_ + 1;
  stamp_out_ = stamp_in_ + 2;
}

void TetInserter::collect_faces() {
  boundary_.clear();
  for (Index t : cavity_) {
    const Index* v = &tet_.tet2vert[4 * t];
    for (int k = 0; k < 4; ++k) {
      const Index n = tet_.tet2tet[4 * t + k];
      if (is_in(n)) continue;
      CavityFace f;
      for (int s = 0; s < 4; ++s) f.v[s] = v[s];
      f.outside = n;
      f.k = static_cast<std::int8_t>(k);
      f.outside_slot = static_cast<std::int8_t>(tet_.slot_of_neighbour(n, t));
      f.constrained = tet_.is_constrained(t, k);
      boundary_.push_back(f);
    }
  }
}

bool TetInserter::find_cavity(const Vec3& p, Index seed, CavityRule rule) {
  grow_marks();
  next_stamp();
  cavity_.clear();
  boundary_.clear();
  stack_.clear();
  const bool stop_at_constraints = rule == CavityRule::kStopAtConstraints;
  const bool reject_exterior = rule == CavityRule::kRejectExterior;
  if ((stop_at_constraints || reject_exterior) && tet_.is_exterior(seed)) return false;
  if (!tet_in_conflict(tet_, seed, p)) return false;

  mark_[seed] = stamp_in_;
  cavity_.push_back(seed);
  stack_.push_back(seed);
  bool ok = true;
  // Faces are recorded as the search meets them: a neighbour is decided once (in or out), so a
  // face is on the cavity's boundary iff its neighbour was out (or across a stopping constraint)
  // when the search crossed it.
  auto record = [&](Index t, int k, Index n) {
    CavityFace& f = boundary_.emplace_back();
    const Index* v = &tet_.tet2vert[4 * t];
    for (int s = 0; s < 4; ++s) f.v[s] = v[s];
    f.outside = n;
    f.k = static_cast<std::int8_t>(k);
    f.outside_slot = static_cast<std::int8_t>(tet_.slot_of_neighbour(n, t));
    f.constrained = tet_.is_constrained(t, k);
  };
  while (!stack_.empty()) {
    const Index t = stack_.back();
    stack_.pop_back();
    // The four neighbours' marks and vertices are read next: ask for them together (the walk over a
    // large mesh is bound by memory latency, not arithmetic).
    for (int k = 0; k < 4; ++k) {
      const Index n = tet_.tet2tet[4 * t + k];
      __builtin_prefetch(&mark_[n]);
      __builtin_prefetch(&tet_.tet2vert[4 * n]);
    }
    for (int k = 0; k < 4; ++k) {
      const Index n = tet_.tet2tet[4 * t + k];
      const std::uint32_t m = mark_[n];
      if (m == stamp_in_) continue;
      if (m != stamp_out_ && !(stop_at_constraints && tet_.is_constrained(t, k))) {
        if (tet_in_conflict(tet_, n, p)) {
          if (reject_exterior && tet_.is_exterior(n)) ok = false;
          mark_[n] = stamp_in_;
          cavity_.push_back(n);
          stack_.push_back(n);
          continue;
        }
        mark_[n] = stamp_out_;
      }
      record(t, k, n);
    }
  }
  if (!ok) return false;
  if (rule == CavityRule::kDelaunay) return true;
  if (stop_at_constraints) {
    // A constrained face with the cavity on both sides would be lost: refuse.
    for (const CavityFace& f : boundary_)
      if (f.constrained && is_in(f.outside)) return false;
  }
  return shrink_to_star(p, seed);
}

bool TetInserter::shrink_to_star(const Vec3& p, Index seed) {
  const std::vector<Vec3>& x = tet_.points;
  auto new_tet_positive = [&](const CavityFace& f) {
    const Vec3* q[4];
    for (int s = 0; s < 4; ++s) {
      if (s == f.k) {
        q[s] = &p;
      } else {
        if (f.v[s] == kInfinite) return true;  // a new ghost; only in unconstrained cavities
        q[s] = &x[f.v[s]];
      }
    }
    return orient3d(*q[0], *q[1], *q[2], *q[3]) > 0;
  };
  for (int round = 0;; ++round) {
    REBAY_CHECK(round < 10000, "Bowyer-Watson: cavity shrinking did not terminate");
    bool changed = false;
    for (const CavityFace& f : boundary_) {
      if (new_tet_positive(f)) continue;
      const Index inner = tet_.tet2tet[4 * f.outside + f.outside_slot];
      if (inner == seed) return false;  // the tetrahedron holding p cannot be given up
      if (is_in(inner)) {
        mark_[inner] = stamp_out_;
        changed = true;
      }
    }
    if (!changed) break;
    // Keep the part still connected to the seed: the rest becomes candidates, a search from the
    // seed takes back those it reaches, the others leave the cavity.
    for (Index t : cavity_)
      if (mark_[t] == stamp_in_) mark_[t] = stamp_candidate_;
    scratch_.clear();
    stack_.clear();
    stack_.push_back(seed);
    mark_[seed] = stamp_in_;
    while (!stack_.empty()) {
      const Index t = stack_.back();
      stack_.pop_back();
      scratch_.push_back(t);
      for (int k = 0; k < 4; ++k) {
        const Index n = tet_.tet2tet[4 * t + k];
        if (mark_[n] == stamp_candidate_ && !tet_.is_constrained(t, k)) {
          mark_[n] = stamp_in_;
          stack_.push_back(n);
        }
      }
    }
    for (Index t : cavity_)
      if (mark_[t] == stamp_candidate_) mark_[t] = stamp_out_;
    cavity_.swap(scratch_);
    collect_faces();
  }
  // No vertex may end up inside the cavity (it would vanish from the mesh).
  if (vmark_.size() < x.size()) vmark_.resize(x.size() * 3 / 2 + 64, 0);
  if (++vstamp_ == 0) {
    std::fill(vmark_.begin(), vmark_.end(), 0u);
    vstamp_ = 1;
  }
  for (const CavityFace& f : boundary_)
    for (int s = 0; s < 4; ++s)
      if (s != f.k && f.v[s] >= 0) vmark_[f.v[s]] = vstamp_;
  for (Index t : cavity_)
    for (int s = 0; s < 4; ++s) {
      const Index u = tet_.tet2vert[4 * t + s];
      if (u >= 0 && vmark_[u] != vstamp_) return false;
    }
  return true;
}

void TetInserter::link_new(Index t, int slot, Index a, Index b) {
  if (a > b) std::swap(a, b);
  const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
                            static_cast<std::uint32_t>(b);
  const std::size_t mask = edges_.size() - 1;
  std::size_t h = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 40) & mask;
  while (edges_[h].stamp == edge_stamp_) {
    if (edges_[h].key == key) {
      const Index face = edges_[h].face;
      tet_.tet2tet[4 * t + slot] = face >> 2;
      tet_.tet2tet[face] = t;
      return;
    }
    h = (h + 1) & mask;
  }
  edges_[h] = {key, edge_stamp_, 4 * t + slot};
}

void TetInserter::retriangulate_cavity(Index v) {
  const std::size_t m = boundary_.size();
  REBAY_CHECK(m >= 4, "Bowyer-Watson: cavity with " << m << " boundary faces");
  new_tets_.clear();
  for (std::size_t i = 0; i < m; ++i)
    new_tets_.push_back(i < cavity_.size() ? cavity_[i] : tet_.allocate_tet());
  for (std::size_t i = m; i < cavity_.size(); ++i) tet_.free_tet(cavity_[i]);

  // At most 3m / 2 distinct edges: a load factor below 0.4.
  if (edges_.size() < 4 * m) edges_.assign(std::bit_ceil(4 * m), EdgeEntry{0, 0, 0});
  if (++edge_stamp_ == 0) {
    for (EdgeEntry& e : edges_) e.stamp = 0;
    edge_stamp_ = 1;
  }
  const bool flags = tet_.has_flags();
  for (std::size_t i = 0; i < m; ++i) {
    const CavityFace& f = boundary_[i];
    const Index t = new_tets_[i];
    Index* tv = &tet_.tet2vert[4 * t];
    for (int s = 0; s < 4; ++s) tv[s] = f.v[s];
    tv[f.k] = v;
    tet_.tet2tet[4 * t + f.k] = f.outside;
    tet_.tet2tet[4 * f.outside + f.outside_slot] = t;
    if (flags) tet_.tet2flags[t] = f.constrained ? kConstrainedFaceFlag[f.k] : std::uint8_t{0};
    // The three faces through v: face j holds v and the edge of the two slots other than j and k.
    for (int j = 0; j < 4; ++j) {
      if (j == f.k) continue;
      int other[2], c = 0;
      for (int s = 0; s < 4; ++s)
        if (s != j && s != f.k) other[c++] = s;
      link_new(t, j, tv[other[0]], tv[other[1]]);
    }
  }
  if (!tet_.vert2tet.empty()) {
    if (tet_.vert2tet.size() < tet_.points.size()) tet_.vert2tet.resize(tet_.points.size(), kNone);
    for (Index t : new_tets_)
      for (int s = 0; s < 4; ++s) {
        const Index u = tet_.tet2vert[4 * t + s];
        if (u >= 0) tet_.vert2tet[u] = t;
      }
    for (Index t : new_tets_)
      if (!tet_.is_ghost(t))
        for (int s = 0; s < 4; ++s) tet_.vert2tet[tet_.tet2vert[4 * t + s]] = t;
  }
}

InsertResult TetInserter::insert(Index v, Index hint, CavityRule rule) {
  const Vec3 p = tet_.points[v];
  const Index t = locate(p, hint);
  const Index* tv = &tet_.tet2vert[4 * t];
  for (int k = 0; k < 4; ++k)
    if (tv[k] >= 0 && tet_.points[tv[k]] == p) return {InsertStatus::kDuplicate, tv[k]};
  if (!find_cavity(p, t, rule)) {
    new_tets_.clear();
    return {InsertStatus::kRejected, kNone};
  }
  retriangulate_cavity(v);
  return {InsertStatus::kInserted, kNone};
}

}  // namespace rebay
