#include "adapt/point_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
  Vec2 lo = mesh.points[mesh.tri2vert[0]], hi = lo;
  for (const Index v : mesh.tri2vert) lo = lo.cwiseMin(mesh.points[v]), hi = hi.cwiseMax(mesh.points[v]);
  const Vec2 size = (hi - lo).cwiseMax(Vec2::Constant(1e-300));
  // About one cell per triangle.
  cell_ = std::sqrt(size.x() * size.y() / static_cast<double>(nt));
  if (!(cell_ > 0.0)) cell_ = std::max(size.x(), size.y());
  nx_ = std::clamp(static_cast<int>(std::ceil(size.x() / cell_)), 1, 4096);
  ny_ = std::clamp(static_cast<int>(std::ceil(size.y() / cell_)), 1, 4096);
  cell_ = std::max(size.x() / nx_, size.y() / ny_) * (1.0 + 1e-12);
  lo_ = lo;
  auto index = [&](double v, double origin, int n) {
    return std::clamp(static_cast<int>(std::floor((v - origin) / cell_)), 0, n - 1);
  };
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<Index> count(cells + 1, 0);
  auto visit = [&](Index t, auto&& fn) {
    Vec2 a = mesh.points[mesh.tri2vert[3 * t]], b = a;
    for (int k = 1; k < 3; ++k) a = a.cwiseMin(mesh.points[mesh.tri2vert[3 * t + k]]),
                                b = b.cwiseMax(mesh.points[mesh.tri2vert[3 * t + k]]);
    const int i0 = index(a.x(), lo_.x(), nx_), i1 = index(b.x(), lo_.x(), nx_);
    const int j0 = index(a.y(), lo_.y(), ny_), j1 = index(b.y(), lo_.y(), ny_);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) fn(cell_of(i, j));
  };
  for (Index t = 0; t < nt; ++t) visit(t, [&](std::size_t c) { ++count[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  offsets_ = count;
  cell2tri_.resize(static_cast<std::size_t>(count[cells]));
  std::vector<Index> fill(count.begin(), count.end() - 1);
  for (Index t = 0; t < nt; ++t) visit(t, [&](std::size_t c) { cell2tri_[fill[c]++] = t; });
}

void PointLocator::test_cell(std::size_t cell, const Vec2& x, PointLocation& best) const {
  for (Index k = offsets_[cell]; k < offsets_[cell + 1]; ++k) {
    const Index t = cell2tri_[k];
    const Vec2& a = mesh_.points[mesh_.tri2vert[3 * t]];
    const Vec2& b = mesh_.points[mesh_.tri2vert[3 * t + 1]];
    const Vec2& c = mesh_.points[mesh_.tri2vert[3 * t + 2]];
    if (orient2d(a, b, x) >= 0 && orient2d(b, c, x) >= 0 && orient2d(c, a, x) >= 0) {
      best.triangle = t;
      best.weights = inside_weights(x, a, b, c);
      best.inside = true;
      best.distance = 0.0;
      return;
    }
    const std::array<double, 3> w = nearest_weights(x, a, b, c);
    const double d = (w[0] * a + w[1] * b + w[2] * c - x).norm();
    if (best.triangle == kNone || d < best.distance) {
      best.triangle = t;
      best.weights = w;
      best.distance = d;
    }
  }
}

PointLocation PointLocator::locate(const Vec2& x) const {
  PointLocation best;
  const double fx = (x.x() - lo_.x()) / cell_, fy = (x.y() - lo_.y()) / cell_;
  const int ci = std::clamp(static_cast<int>(std::floor(fx)), 0, nx_ - 1);
  const int cj = std::clamp(static_cast<int>(std::floor(fy)), 0, ny_ - 1);
  test_cell(cell_of(ci, cj), x, best);
  if (best.inside) return best;
  // Rings of cells around (ci, cj); ring r holds the cells at Chebyshev distance r, all at least
  // (r - 1) cells away from x (also when x lies outside the grid and (ci, cj) is clamped).
  const int rmax = std::max(nx_, ny_);
  for (int r = 1; r <= rmax; ++r) {
    if (best.triangle != kNone && (r - 1) * cell_ > best.distance) break;
    for (int j = cj - r; j <= cj + r; ++j) {
      if (j < 0 || j >= ny_) continue;
      const bool edge_row = j == cj - r || j == cj + r;
      for (int i = ci - r; i <= ci + r; i += edge_row ? 1 : 2 * r) {
        if (i < 0 || i >= nx_) continue;
        test_cell(cell_of(i, j), x, best);
        if (best.inside) return best;
      }
    }
  }
  return best;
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
