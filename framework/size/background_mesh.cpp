#include "size/background_mesh.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "delaunay/delaunay.hpp"
#include "geometry/predicates.hpp"

namespace rebay {

namespace {

// The nearest point of segment ab to x, as the parameter t in [0, 1], and its squared distance.
inline double segment_parameter(const Vec2& x, const Vec2& a, const Vec2& b, double& dist2) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (x - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  dist2 = (a + t * ab - x).squaredNorm();
  return t;
}

}  // namespace

BackgroundMeshSizeField::BackgroundMeshSizeField(std::vector<Vec2> points, std::vector<double> h)
    : h_(std::move(h)) {
  REBAY_CHECK(points.size() == h_.size(), "background mesh: " << points.size() << " back-points but "
                                                              << h_.size() << " sizes");
  for (std::size_t i = 0; i < h_.size(); ++i)
    REBAY_CHECK(h_[i] > 0.0 && std::isfinite(h_[i]),
                "background mesh: back-point " << i << " at (" << points[i].x() << ", "
                                               << points[i].y() << ") has size " << h_[i]
                                               << "; sizes must be positive and finite");
  for (const Vec2& p : points)
    REBAY_CHECK(std::isfinite(p.x()) && std::isfinite(p.y()),
                "background mesh: a back-point has a non-finite coordinate");
  DelaunayResult delaunay = delaunay_triangulate(std::move(points));
  REBAY_CHECK(delaunay.dimension == 2,
              "background mesh: the " << h_.size()
                                      << " back-points are collinear or fewer than three distinct;"
                                         " at least three non-collinear back-points are needed");
  for (const auto& [duplicate, original] : delaunay.duplicates)
    h_[original] = std::min(h_[original], h_[duplicate]);
  tri_ = std::move(delaunay.tri);

  Vec2 lo = tri_.points[0], hi = lo;
  for (const Vec2& p : tri_.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  origin_ = 0.5 * (lo + hi);

  walk_.assign(static_cast<std::size_t>(tri_.num_triangles()), WalkTriangle{});
  coef_.assign(3 * static_cast<std::size_t>(tri_.num_triangles()), 0.0);
  Index first_real = kNone;
  for (Index t = 0; t < tri_.num_triangles(); ++t) {
    if (!tri_.is_real(t)) continue;
    if (first_real == kNone) first_real = t;
    const Index v0 = tri_.vertex(t, 0), v1 = tri_.vertex(t, 1), v2 = tri_.vertex(t, 2);
    const Vec2 q0 = tri_.points[v0] - origin_;
    const Vec2 d1 = tri_.points[v1] - tri_.points[v0], d2 = tri_.points[v2] - tri_.points[v0];
    const double det = d1.x() * d2.y() - d1.y() * d2.x();  // > 0: real triangles are CCW
    const double dh1 = h_[v1] - h_[v0], dh2 = h_[v2] - h_[v0];
    const double gx = (dh1 * d2.y() - dh2 * d1.y()) / det;
    const double gy = (dh2 * d1.x() - dh1 * d2.x()) / det;
    WalkTriangle& w = walk_[static_cast<std::size_t>(t)];
    for (int k = 0; k < 3; ++k) {
      const Vec2& p = tri_.points[tri_.vertex(t, k)];
      w.px[k] = p.x(), w.py[k] = p.y();
      w.neighbour[k] = tri_.neighbour(t, k);
      if (tri_.is_ghost(w.neighbour[k])) w.ghost_mask |= 1u << k;
    }
    double* c = &coef_[3 * static_cast<std::size_t>(t)];
    c[0] = h_[v0] - gx * q0.x() - gy * q0.y();
    c[1] = gx;
    c[2] = gy;
    max_gradient_ = std::max(max_gradient_, std::hypot(gx, gy));
  }
  REBAY_CHECK(first_real != kNone, "background mesh: the triangulation has no triangle");

  // The seed grid over the back-points' box, about two triangles per cell, seeds located by walks
  // in boustrophedon order (each from the previous seed: short walks).
  const Vec2 extent = (hi - lo).cwiseMax(Vec2::Constant(1e-300));
  const double cells = std::max(1.0, 2.0 * static_cast<double>(tri_.num_real_triangles()));
  double cell = std::sqrt(extent.x() * extent.y() / cells);
  cell = std::max({cell, extent.x() / 4096.0, extent.y() / 4096.0});
  nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell)));
  ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell)));
  inv_cell_ = 1.0 / cell;
  grid_lo_ = lo;
  cell2seed_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), first_real);
  Index t = first_real;
  for (int j = 0; j < ny_; ++j) {
    for (int k = 0; k < nx_; ++k) {
      const int i = (j % 2 == 0) ? k : nx_ - 1 - k;
      const Vec2 centre = lo + cell * Vec2(i + 0.5, j + 0.5);
      walk(centre, t, t);
      cell2seed_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i)] = t;
    }
  }
  hint_.store(pack(0, cell2seed_[0]), std::memory_order_relaxed);
}

Index BackgroundMeshSizeField::cell_of(const Vec2& x) const {
  // Clamped in floating point first, so that far-away (or NaN) points stay in range.
  auto clamp = [](double f, int n) {
    return f > 0.0 ? static_cast<int>(f < static_cast<double>(n - 1) ? f : static_cast<double>(n - 1)) : 0;
  };
  return clamp((x.y() - grid_lo_.y()) * inv_cell_, ny_) * nx_ + clamp((x.x() - grid_lo_.x()) * inv_cell_, nx_);
}

double BackgroundMeshSizeField::evaluate(const Vec2& x, std::uint64_t& hint) const {
  const Index cell = cell_of(x);
  const Index start = static_cast<Index>(hint >> 32) == cell
                          ? static_cast<Index>(hint & 0xffffffffu)
                          : cell2seed_[static_cast<std::size_t>(cell)];
  Index found;
  const double h = walk(x, start, found);
  hint = pack(cell, found);
  return h;
}

double BackgroundMeshSizeField::walk(const Vec2& x, Index start, Index& found) const {
  const WalkTriangle* W = walk_.data();
  Index t = start;
  Index came_from = kNone;
  // The visibility walk terminates on a Delaunay triangulation; the bound is only a safeguard.
  for (Index step = 0, limit = tri_.num_triangles() + 8; step < limit; ++step) {
    const WalkTriangle& w = W[t];
    int exit = -1;
    for (int k = 0; k < 3; ++k) {
      if (w.neighbour[k] == came_from) continue;
      const int a = next3(k), b = prev3(k);
      const double pa[2] = {w.px[a], w.py[a]}, pb[2] = {w.px[b], w.py[b]};
      if (orient2d(pa, pb, x.data()) < 0) {
        exit = k;
        break;
      }
    }
    if (exit < 0) {  // x is in t (or on its boundary)
      found = t;
      const double* c = &coef_[3 * static_cast<std::size_t>(t)];
      return c[0] + c[1] * (x.x() - origin_.x()) + c[2] * (x.y() - origin_.y());
    }
    if (w.ghost_mask & (1u << exit)) {
      found = t;
      return outside(x, w.neighbour[exit]);
    }
    came_from = t;
    t = w.neighbour[exit];
  }
  REBAY_FAIL("background mesh: point location did not terminate at (" << x.x() << ", " << x.y()
                                                                      << ")");
}

// x lies beyond the hull edge of `ghost`. The nearest point of the hull lies on a hull edge that
// faces x; along that chain of edges the distance to x is unimodal, so a descent from the edge the
// walk left by finds it.
double BackgroundMeshSizeField::outside(const Vec2& x, Index ghost) const {
  const Vec2* P = tri_.points.data();
  auto edge_distance = [&](Index g, double& value) {
    const Index a = tri_.vertex(g, 0), b = tri_.vertex(g, 1);
    double d2;
    const double t = segment_parameter(x, P[a], P[b], d2);
    value = (1.0 - t) * h_[a] + t * h_[b];  // exactly h_a, h_b at the ends
    return d2;
  };
  auto faces_x = [&](Index g) { return orient2d(P[tri_.vertex(g, 0)], P[tri_.vertex(g, 1)], x) > 0; };

  double value;
  double best = edge_distance(ghost, value);
  // Ghost (a, b, inf): neighbour 0 is the next ghost (sharing b), neighbour 1 the previous one.
  for (int direction = 0; direction < 2; ++direction) {
    Index g = ghost;
    bool moved = false;
    for (Index guard = 0; guard < tri_.num_vertices(); ++guard) {
      const Index n = tri_.neighbour(g, direction);
      if (n == ghost || !faces_x(n)) break;
      double v;
      const double d2 = edge_distance(n, v);
      if (!(d2 < best)) break;
      best = d2, value = v, g = n, moved = true;
    }
    if (moved) break;
  }
  return value;
}

double BackgroundMeshSizeField::size(const Vec2& x) const {
  std::uint64_t hint = hint_.load(std::memory_order_relaxed);
  const std::uint64_t before = hint;
  const double h = evaluate(x, hint);
  if (hint != before) hint_.store(hint, std::memory_order_relaxed);
  return h;
}

void BackgroundMeshSizeField::size_batch(std::span<const Vec2> xs, std::span<double> out) const {
  std::uint64_t hint = hint_.load(std::memory_order_relaxed);
  for (std::size_t i = 0; i < xs.size(); ++i) out[i] = evaluate(xs[i], hint);
  hint_.store(hint, std::memory_order_relaxed);
}

BackPoints read_back_points_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  REBAY_CHECK(in, "cannot open the back-point file '" << path.string() << "'");
  BackPoints out;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    std::replace(line.begin(), line.end(), '\t', ' ');
    std::istringstream fields(line);
    std::vector<double> values;
    std::string word;
    while (fields >> word) {
      double v = 0.0;
      const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
      REBAY_CHECK(ec == std::errc() && end == word.data() + word.size(),
                  path.string() << ":" << line_number << ": '" << word << "' is not a number");
      values.push_back(v);
    }
    if (values.empty()) continue;
    REBAY_CHECK(values.size() == 3, path.string() << ":" << line_number
                                                  << ": expected three numbers 'x y h', got "
                                                  << values.size());
    REBAY_CHECK(values[2] > 0.0 && std::isfinite(values[2]),
                path.string() << ":" << line_number << ": the size h = " << values[2]
                              << " must be positive and finite");
    out.points.emplace_back(values[0], values[1]);
    out.h.push_back(values[2]);
  }
  REBAY_CHECK(in.eof(), "error reading the back-point file '" << path.string() << "'");
  REBAY_CHECK(out.points.size() >= 3, path.string() << ": " << out.points.size()
                                                    << " back-points; at least 3 are needed");
  return out;
}

BackPoints back_points_from_list(std::span<const double> xyh) {
  REBAY_CHECK(xyh.size() % 3 == 0 && xyh.size() >= 9,
              "expected a flat list of x, y, h triples (at least 3 points), got " << xyh.size()
                                                                                  << " numbers");
  BackPoints out;
  for (std::size_t i = 0; i < xyh.size(); i += 3) {
    REBAY_CHECK(xyh[i + 2] > 0.0 && std::isfinite(xyh[i + 2]),
                "back-point " << i / 3 << " (numbers " << i + 1 << " to " << i + 3
                              << ") has size h = " << xyh[i + 2]
                              << "; sizes must be positive and finite");
    out.points.emplace_back(xyh[i], xyh[i + 1]);
    out.h.push_back(xyh[i + 2]);
  }
  return out;
}

}  // namespace rebay
