#include "adapt/point_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/error.hpp"
#include "geometry/predicates.hpp"

namespace rebay {

namespace {

// The point of triangle abc nearest to p, as barycentric weights (Ericson, Real-Time Collision
// Detection, 5.1.5: the Voronoi regions of the vertices, edges and face).
std::array<double, 3> nearest_weights(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {1.0, 0.0, 0.0};
  const Vec2 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {0.0, 1.0, 0.0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {1.0 - v, v, 0.0};
  }
  const Vec2 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {0.0, 0.0, 1.0};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {1.0 - w, 0.0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0.0, 1.0 - w, w};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1.0 - v - w, v, w};
}

// Barycentric weights of p inside abc (clamped to >= 0 and renormalised against round-off).
std::array<double, 3> inside_weights(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  double wa = std::max(0.0, cross(b - p, c - p)), wb = std::max(0.0, cross(c - p, a - p)),
         wc = std::max(0.0, cross(a - p, b - p));
  const double sum = wa + wb + wc;
  if (!(sum > 0.0)) return nearest_weights(p, a, b, c);
  return {wa / sum, wb / sum, wc / sum};
}

}  // namespace

PointLocator::PointLocator(const Mesh2& mesh) : mesh_(mesh) {
  const Index nt = mesh.num_triangles();
  REBAY_CHECK(nt > 0, "point location: the mesh has no triangles");
  // Adjacency by matching directed edges: edge k of t is (v[k+1], v[k+2]).
  tri2tri_.assign(3 * static_cast<std::size_t>(nt), kNone);
  std::unordered_map<std::uint64_t, Index> half;  // (a, b) -> 3 t + k
  half.reserve(3 * static_cast<std::size_t>(nt));
  auto key = [](Index a, Index b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
  };
  for (Index t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) half.emplace(key(mesh.tri2vert[3 * t + (k + 1) % 3], mesh.tri2vert[3 * t + (k + 2) % 3]), 3 * t + k);
  for (Index t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const auto it = half.find(key(mesh.tri2vert[3 * t + (k + 2) % 3], mesh.tri2vert[3 * t + (k + 1) % 3]));
      if (it != half.end()) tri2tri_[3 * static_cast<std::size_t>(t) + static_cast<std::size_t>(k)] = it->second / 3;
      else bedges_.emplace_back(t, k);
    }
  // k-d tree of the centroids: kd_order_[lo, hi) has its median at (lo + hi) / 2, split on the wider
  // coordinate of the range's box.
  kd_order_.resize(static_cast<std::size_t>(nt));
  for (Index t = 0; t < nt; ++t) kd_order_[t] = t;
  std::vector<Vec2> centroid(static_cast<std::size_t>(nt));
  for (Index t = 0; t < nt; ++t)
    centroid[t] = (mesh.points[mesh.tri2vert[3 * t]] + mesh.points[mesh.tri2vert[3 * t + 1]] +
                   mesh.points[mesh.tri2vert[3 * t + 2]]) / 3.0;
  kd_split_.assign(static_cast<std::size_t>(nt), 0);
  std::vector<std::pair<std::size_t, std::size_t>> ranges{{0, kd_order_.size()}};
  while (!ranges.empty()) {
    const auto [lo, hi] = ranges.back();
    ranges.pop_back();
    if (hi - lo < 2) continue;
    Vec2 a = centroid[kd_order_[lo]], b = a;
    for (std::size_t i = lo; i < hi; ++i) a = a.cwiseMin(centroid[kd_order_[i]]), b = b.cwiseMax(centroid[kd_order_[i]]);
    const int axis = (b.x() - a.x()) >= (b.y() - a.y()) ? 0 : 1;
    const std::size_t mid = (lo + hi) / 2;
    std::nth_element(kd_order_.begin() + static_cast<std::ptrdiff_t>(lo), kd_order_.begin() + static_cast<std::ptrdiff_t>(mid),
                     kd_order_.begin() + static_cast<std::ptrdiff_t>(hi),
                     [&](Index p, Index q) { return centroid[p][axis] < centroid[q][axis]; });
    kd_split_[mid] = static_cast<std::uint8_t>(axis);
    ranges.push_back({lo, mid});
    ranges.push_back({mid + 1, hi});
  }
  kd_point_.resize(kd_order_.size());
  for (std::size_t i = 0; i < kd_order_.size(); ++i) kd_point_[i] = centroid[kd_order_[i]];
}

Index PointLocator::nearest_centroid(const Vec2& x) const {
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  // Depth-first search with pruning by the splitting lines.
  struct Range {
    std::size_t lo, hi;
  };
  std::vector<Range> stack{{0, kd_point_.size()}};
  while (!stack.empty()) {
    const Range r = stack.back();
    stack.pop_back();
    if (r.lo >= r.hi) continue;
    const std::size_t mid = (r.lo + r.hi) / 2;
    const Vec2& p = kd_point_[mid];
    const double d2 = (p - x).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = mid;
    if (r.hi - r.lo == 1) continue;
    const int axis = kd_split_[mid];
    const double diff = x[axis] - p[axis];
    const Range near = diff < 0 ? Range{r.lo, mid} : Range{mid + 1, r.hi};
    const Range far = diff < 0 ? Range{mid + 1, r.hi} : Range{r.lo, mid};
    if (diff * diff < best_d2) stack.push_back(far);  // pushed first: searched after the near side
    stack.push_back(near);
  }
  // The far sides pushed before best_d2 shrank are re-checked against it when popped.
  return kd_order_[best];
}

Index PointLocator::walk(Index t, const Vec2& x, int max_steps, Index& exit) const {
  exit = kNone;
  for (int step = 0; step < max_steps; ++step) {
    const Index* v = &mesh_.tri2vert[3 * t];
    Index next = kNone;
    bool beyond_boundary = false;
    for (int j = 0; j < 3 && next == kNone; ++j) {
      const int k = (step + j) % 3;  // rotate the first edge tried: no cycles in a walk
      if (orient2d(mesh_.points[v[(k + 1) % 3]], mesh_.points[v[(k + 2) % 3]], x) >= 0) continue;
      const Index n = tri2tri_[3 * static_cast<std::size_t>(t) + static_cast<std::size_t>(k)];
      if (n == kNone) beyond_boundary = true;
      else next = n;
    }
    if (next == kNone) {
      if (!beyond_boundary) return t;  // x is on the inner side of all three edges
      exit = t;
      return kNone;
    }
    t = next;
  }
  return kNone;
}

PointLocation PointLocator::inside_location(Index t, const Vec2& x) const {
  const Index* v = &mesh_.tri2vert[3 * t];
  PointLocation at;
  at.triangle = t;
  at.inside = true;
  at.weights = inside_weights(x, mesh_.points[v[0]], mesh_.points[v[1]], mesh_.points[v[2]]);
  return at;
}

PointLocation PointLocator::outside(const Vec2& x) const {
  PointLocation best;
  best.distance = std::numeric_limits<double>::infinity();
  for (const auto& [t, k] : bedges_) {
    const Index* v = &mesh_.tri2vert[3 * t];
    const Vec2& a = mesh_.points[v[(k + 1) % 3]];
    const Vec2& b = mesh_.points[v[(k + 2) % 3]];
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + s * ab - x).norm();
    if (d < best.distance) {
      best.distance = d;
      best.triangle = t;
      best.weights = {0.0, 0.0, 0.0};
      best.weights[static_cast<std::size_t>((k + 1) % 3)] = 1.0 - s;
      best.weights[static_cast<std::size_t>((k + 2) % 3)] = s;
    }
  }
  return best;
}

PointLocation PointLocator::locate(const Vec2& x) const {
  Index exit = kNone;
  const Index hint = hint_.load(std::memory_order_relaxed);
  if (hint != kNone) {
    const Index t = walk(hint, x, 64, exit);
    if (t != kNone) {
      if (t != hint) hint_.store(t, std::memory_order_relaxed);
      return inside_location(t, x);
    }
  }
  const Index start = nearest_centroid(x);
  const Index t = walk(start, x, 4 * static_cast<int>(std::sqrt(static_cast<double>(mesh_.num_triangles()))) + 64, exit);
  if (t != kNone) {
    hint_.store(t, std::memory_order_relaxed);
    return inside_location(t, x);
  }
  return outside(x);
}

void PointLocator::interpolate(const PointLocation& at, std::span<const double> values, int components,
                               std::span<double> out) const {
  const std::size_t nc = static_cast<std::size_t>(components);
  for (std::size_t c = 0; c < nc; ++c) out[c] = 0.0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t v = static_cast<std::size_t>(mesh_.tri2vert[3 * at.triangle + k]);
    for (std::size_t c = 0; c < nc; ++c) out[c] += at.weights[k] * values[v * nc + c];
  }
}

double PointLocator::interpolate(const PointLocation& at, std::span<const double> values) const {
  double v = 0.0;
  for (int k = 0; k < 3; ++k) v += at.weights[k] * values[mesh_.tri2vert[3 * at.triangle + k]];
  return v;
}

}  // namespace rebay
