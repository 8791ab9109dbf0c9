#include "delaunay/bowyer_watson.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "geometry/predicates.hpp"

namespace rebay {

namespace {

bool lexicographic_less(const Vec2& p, const Vec2& q) {
  return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
}

}  // namespace

bool BowyerWatson::in_conflict(Index t, const Vec2& p) const {
  const Index* v = &tri_.tri2vert[3 * t];
  const Vec2& a = tri_.points[v[0]];
  const Vec2& b = tri_.points[v[1]];
  if (v[2] != kInfinite) return incircle(a, b, tri_.points[v[2]], p) > 0;
  // Ghost (a, b, inf): its "circumcircle" is the open half-plane beyond hull edge a->b, plus the
  // open segment ab itself.
  const int o = orient2d(a, b, p);
  if (o != 0) return o > 0;
  return (lexicographic_less(a, p) && lexicographic_less(p, b)) ||
         (lexicographic_less(b, p) && lexicographic_less(p, a));
}

Index BowyerWatson::locate(const Vec2& p, Index hint) {
  Index t = hint;
  if (t < 0 || t >= tri_.num_triangles() || tri_.is_dead(t)) {
    t = kNone;
    for (Index s = 0; s < tri_.num_triangles(); ++s)
      if (!tri_.is_dead(s)) {
        t = s;
        break;
      }
    REBAY_CHECK(t != kNone, "locate: the triangulation is empty");
  }
  if (tri_.is_ghost(t)) t = tri_.tri2tri[3 * t + 2];
  Index previous = kNone;
  // A visibility walk; the random first edge (remembering stochastic walk) rules out cycles on
  // constrained triangulations. The step cap only guards against a corrupted structure.
  const std::int64_t max_steps = 16 + 4 * static_cast<std::int64_t>(tri_.num_triangles());
  for (std::int64_t step = 0; step < max_steps; ++step) {
    if (tri_.is_ghost(t)) return t;
    const Index* v = &tri_.tri2vert[3 * t];
    rng_ ^= rng_ << 13;
    rng_ ^= rng_ >> 17;
    rng_ ^= rng_ << 5;
    const int first = static_cast<int>(rng_ % 3u);
    Index next = kNone;
    for (int i = 0; i < 3; ++i) {
      const int k = (first + i) % 3;
      const Index n = tri_.tri2tri[3 * t + k];
      if (n == previous) continue;  // we came from there: p is on its inner side
      if (orient2d(tri_.points[v[next3(k)]], tri_.points[v[prev3(k)]], p) < 0) {
        next = n;
        break;
      }
    }
    if (next == kNone) return t;
    previous = t;
    t = next;
  }
  REBAY_FAIL("locate: the walk did not terminate (corrupted triangulation?)");
}

void BowyerWatson::ensure_marks() {
  if (in_cavity_.size() < static_cast<std::size_t>(tri_.num_triangles()))
    in_cavity_.resize(static_cast<std::size_t>(tri_.num_triangles()) * 2 + 64, 0);
}

bool BowyerWatson::find_cavity(const Vec2& p, Index seed, CavityRule rule) {
  ensure_marks();
  cavity_.clear();
  boundary_.clear();
  stack_.clear();
  const bool stop_at_constraints = rule == CavityRule::kStopAtConstraints;
  const bool reject_exterior = rule == CavityRule::kRejectExterior;
  if ((stop_at_constraints || reject_exterior) && tri_.is_exterior(seed)) return false;
  if (!in_conflict(seed, p)) return false;

  in_cavity_[seed] = 1;
  cavity_.push_back(seed);
  stack_.push_back(seed);
  bool ok = true;
  while (!stack_.empty()) {
    const Index t = stack_.back();
    stack_.pop_back();
    for (int k = 0; k < 3; ++k) {
      const Index n = tri_.tri2tri[3 * t + k];
      if (in_cavity_[n]) continue;
      const bool constrained = tri_.is_constrained(t, k);
      const Index* tv = &tri_.tri2vert[3 * t];
      const bool crossable = constrained && crossable_a_ != kNone &&
                             ((tv[next3(k)] == crossable_a_ && tv[prev3(k)] == crossable_b_) ||
                              (tv[next3(k)] == crossable_b_ && tv[prev3(k)] == crossable_a_));
      if (!(stop_at_constraints && constrained && !crossable) && in_conflict(n, p)) {
        if (reject_exterior && tri_.is_exterior(n)) ok = false;
        in_cavity_[n] = 1;
        cavity_.push_back(n);
        stack_.push_back(n);
        continue;
      }
      boundary_.push_back({tv[next3(k)], tv[prev3(k)], n, tri_.slot_of_neighbour(n, t), constrained});
    }
  }
  for (Index t : cavity_) in_cavity_[t] = 0;
  if (!ok) return false;
  if (rule != CavityRule::kDelaunay && !cavity_is_star_shaped(p)) return false;
  return true;
}

bool BowyerWatson::cavity_is_star_shaped(const Vec2& p) const {
  // With constraints the cavity may not be star-shaped from p; every new triangle must be CCW.
  for (const CavityEdge& e : boundary_) {
    if (e.a == kInfinite || e.b == kInfinite) continue;
    if (orient2d(tri_.points[e.a], tri_.points[e.b], p) <= 0) return false;
  }
  return true;
}

InsertResult BowyerWatson::insert(Index v, Index hint, CavityRule rule) {
  const Vec2 p = tri_.points[v];
  const Index t = locate(p, hint);
  const Index* tv = &tri_.tri2vert[3 * t];
  for (int k = 0; k < 3; ++k) {
    if (tv[k] >= 0 && tri_.points[tv[k]] == p) return {InsertStatus::kDuplicate, tv[k]};
  }
  if (!find_cavity(p, t, rule)) {
    new_tris_.clear();
    return {InsertStatus::kRejected, kNone};
  }
  retriangulate_cavity(v);
  return {InsertStatus::kInserted, kNone};
}

void BowyerWatson::retriangulate_cavity(Index v) {
  const std::size_t m = boundary_.size();
  REBAY_CHECK(m >= 3, "Bowyer-Watson: cavity with " << m << " boundary edges");
  // A slot for each new triangle: the cavity's own slots first (there are m - 2 of them).
  new_tris_.clear();
  for (std::size_t i = 0; i < m; ++i)
    new_tris_.push_back(i < cavity_.size() ? cavity_[i] : tri_.allocate_triangle());
  for (std::size_t i = m; i < cavity_.size(); ++i) tri_.free_triangle(cavity_[i]);

  // next[i]: the boundary edge starting where edge i ends (the cavity boundary is one CCW loop).
  auto find_starting_at = [&](Index vertex) -> std::size_t {
    if (m <= 16) {
      for (std::size_t j = 0; j < m; ++j)
        if (boundary_[j].a == vertex) return j;
      return m;
    }
    auto it = std::lower_bound(order_.begin(), order_.end(), vertex,
                               [&](Index j, Index x) { return boundary_[j].a < x; });
    return (it != order_.end() && boundary_[*it].a == vertex) ? static_cast<std::size_t>(*it) : m;
  };
  if (m > 16) {
    order_.resize(m);
    for (std::size_t j = 0; j < m; ++j) order_[j] = static_cast<Index>(j);
    std::sort(order_.begin(), order_.end(),
              [&](Index i, Index j) { return boundary_[i].a < boundary_[j].a; });
  }
  stack_.resize(2 * m);  // reused as next[] and prev[]
  Index* next = stack_.data();
  Index* prev = stack_.data() + m;
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t j = find_starting_at(boundary_[i].b);
    REBAY_CHECK(j < m, "Bowyer-Watson: the cavity boundary is not a closed loop");
    next[i] = static_cast<Index>(j);
    prev[j] = static_cast<Index>(i);
  }

  for (std::size_t i = 0; i < m; ++i) {
    const CavityEdge& e = boundary_[i];
    const Index t = new_tris_[i];
    const Index n_bp = new_tris_[next[i]];  // across edge (b, v)
    const Index n_va = new_tris_[prev[i]];  // across edge (v, a)
    // Natural order (a, b, v) with neighbours (n_bp, n_va, outside); rotate ghosts so that the
    // infinite vertex sits in slot 2. The constraint flag travels with the kept edge (a, b).
    int slot_ab = 2;
    if (e.a == kInfinite) {
      tri_.set_triangle(t, e.b, v, e.a, n_va, e.outside, n_bp);
      slot_ab = 1;
    } else if (e.b == kInfinite) {
      tri_.set_triangle(t, v, e.a, e.b, e.outside, n_bp, n_va);
      slot_ab = 0;
    } else {
      tri_.set_triangle(t, e.a, e.b, v, n_bp, n_va, e.outside);
    }
    tri_.tri2tri[3 * e.outside + e.outside_slot] = t;
    if (tri_.has_flags()) {
      tri_.tri2flags[t] = e.constrained ? kConstrainedEdgeFlag[slot_ab] : std::uint8_t{0};
    }
  }
  stack_.clear();
  if (!tri_.vert2tri.empty()) {
    if (tri_.vert2tri.size() < tri_.points.size()) tri_.vert2tri.resize(tri_.points.size(), kNone);
    for (Index t : new_tris_) {
      for (int k = 0; k < 3; ++k) {
        const Index u = tri_.tri2vert[3 * t + k];
        if (u >= 0 && (k < 2 || !tri_.is_ghost(t))) tri_.vert2tri[u] = t;
      }
    }
    // Prefer a real triangle for each vertex where one exists.
    for (Index t : new_tris_)
      if (!tri_.is_ghost(t))
        for (int k = 0; k < 3; ++k) tri_.vert2tri[tri_.tri2vert[3 * t + k]] = t;
  }
}

}  // namespace rebay
