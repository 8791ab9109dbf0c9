#include "size/distance.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace rebay {

namespace {

inline double segment_distance2(const Vec2& x, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (x - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - x).squaredNorm();
}

inline double box_distance(const Vec2& p, double x0, double y0, double x1, double y1) {
  const double dx = std::max(std::max(x0 - p.x(), 0.0), p.x() - x1);
  const double dy = std::max(std::max(y0 - p.y(), 0.0), p.y() - y1);
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace

double DistanceSizeLaw::saturation_distance() const {
  if (!std::isfinite(hmax)) return std::numeric_limits<double>::infinity();
  return dmin + std::max(0.0, hmax - h0) / growth;
}

void DistanceSizeLaw::check() const {
  REBAY_CHECK(h0 > 0.0 && std::isfinite(h0), "h0 must be a finite number > 0, got " << h0);
  REBAY_CHECK(growth > 0.0 && std::isfinite(growth),
              "growth must be a finite number > 0, got " << growth);
  REBAY_CHECK(hmax >= h0, "hmax must be >= h0 = " << h0 << ", got " << hmax);
  REBAY_CHECK(dmin >= 0.0 && std::isfinite(dmin), "dmin must be a finite number >= 0, got " << dmin);
}

SegmentDistance::SegmentDistance(std::vector<std::pair<Vec2, Vec2>> segments)
    : segments_(std::move(segments)) {
  REBAY_CHECK(!segments_.empty(), "distance: there are no curve segments to measure from");
  Box2 box;
  for (const auto& [a, b] : segments_) {
    REBAY_CHECK(std::isfinite(a.x()) && std::isfinite(a.y()) && std::isfinite(b.x()) &&
                    std::isfinite(b.y()),
                "distance: a curve point has a non-finite coordinate");
    box.extend(a), box.extend(b);
  }
  const Vec2 extent = box.size();
  const double n = static_cast<double>(segments_.size());
  const double longest = std::max(extent.x(), extent.y());
  cell_ = std::max({std::sqrt(extent.x() * extent.y() / n), longest / n, 1e-300});
  if (longest == 0.0) cell_ = 1.0;
  nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_)));
  origin_ = box.lo;

  auto cell_range = [&](double lo, double hi, int n_cells, double o, int& c0, int& c1) {
    c0 = std::clamp(static_cast<int>(std::floor((lo - o) / cell_)), 0, n_cells - 1);
    c1 = std::clamp(static_cast<int>(std::floor((hi - o) / cell_)), 0, n_cells - 1);
  };
  // Two passes (count, fill) into CSR arrays; a segment goes into every bucket its box touches.
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  cell2seg_offset_.assign(cells + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Index> fill;
    if (pass == 1) {
      for (std::size_t c = 0; c < cells; ++c) cell2seg_offset_[c + 1] += cell2seg_offset_[c];
      cell2seg_.resize(static_cast<std::size_t>(cell2seg_offset_[cells]));
      fill.assign(cell2seg_offset_.begin(), cell2seg_offset_.end() - 1);
    }
    for (std::size_t s = 0; s < segments_.size(); ++s) {
      const auto& [a, b] = segments_[s];
      int i0, i1, j0, j1;
      cell_range(std::min(a.x(), b.x()), std::max(a.x(), b.x()), nx_, origin_.x(), i0, i1);
      cell_range(std::min(a.y(), b.y()), std::max(a.y(), b.y()), ny_, origin_.y(), j0, j1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const std::size_t c = static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
                                static_cast<std::size_t>(i);
          if (pass == 0)
            ++cell2seg_offset_[c + 1];
          else
            cell2seg_[static_cast<std::size_t>(fill[c]++)] = static_cast<Index>(s);
        }
    }
  }
}

double SegmentDistance::distance(const Vec2& x, double cap) const {
  const double gx1 = origin_.x() + cell_ * nx_, gy1 = origin_.y() + cell_ * ny_;
  if (box_distance(x, origin_.x(), origin_.y(), gx1, gy1) >= cap) return cap;
  const int cx = std::clamp(static_cast<int>(std::floor((x.x() - origin_.x()) / cell_)), 0, nx_ - 1);
  const int cy = std::clamp(static_cast<int>(std::floor((x.y() - origin_.y()) / cell_)), 0, ny_ - 1);
  double best2 = cap < std::numeric_limits<double>::infinity() ? cap * cap : cap;
  auto visit = [&](int i, int j) {
    const std::size_t c = static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
                          static_cast<std::size_t>(i);
    for (Index k = cell2seg_offset_[c]; k < cell2seg_offset_[c + 1]; ++k) {
      const auto& [a, b] = segments_[static_cast<std::size_t>(cell2seg_[static_cast<std::size_t>(k)])];
      best2 = std::min(best2, segment_distance2(x, a, b));
    }
  };
  for (int r = 0;; ++r) {
    const int i0 = cx - r, i1 = cx + r, j0 = cy - r, j1 = cy + r;
    // The ring of buckets at Chebyshev distance r, clipped to the grid.
    for (int i = std::max(i0, 0); i <= std::min(i1, nx_ - 1); ++i) {
      if (j0 >= 0) visit(i, j0);
      if (j1 < ny_ && j1 != j0) visit(i, j1);
    }
    for (int j = std::max(j0 + 1, 0); j <= std::min(j1 - 1, ny_ - 1); ++j) {
      if (i0 >= 0) visit(i0, j);
      if (i1 < nx_ && i1 != i0) visit(i1, j);
    }
    // The unvisited buckets lie in up to four strips around the visited square; stop when none of
    // them can hold a closer segment.
    const int vi0 = std::max(i0, 0), vi1 = std::min(i1, nx_ - 1);
    const int vj0 = std::max(j0, 0), vj1 = std::min(j1, ny_ - 1);
    if (vi0 == 0 && vj0 == 0 && vi1 == nx_ - 1 && vj1 == ny_ - 1) break;
    const double ox = origin_.x(), oy = origin_.y();
    double bound = std::numeric_limits<double>::infinity();
    if (vi0 > 0) bound = std::min(bound, box_distance(x, ox, oy, ox + cell_ * vi0, gy1));
    if (vi1 < nx_ - 1) bound = std::min(bound, box_distance(x, ox + cell_ * (vi1 + 1), oy, gx1, gy1));
    if (vj0 > 0)
      bound = std::min(bound, box_distance(x, ox + cell_ * vi0, oy, ox + cell_ * (vi1 + 1),
                                           oy + cell_ * vj0));
    if (vj1 < ny_ - 1)
      bound = std::min(bound, box_distance(x, ox + cell_ * vi0, oy + cell_ * (vj1 + 1),
                                           ox + cell_ * (vi1 + 1), gy1));
    if (bound * bound >= best2) break;
  }
  return std::min(cap, std::sqrt(best2));
}

std::vector<std::pair<Vec2, Vec2>> segments_of(std::span<const BoundaryPolyline> curves,
                                               std::span<const std::string> markers) {
  for (const std::string& m : markers) {
    const bool known = std::any_of(curves.begin(), curves.end(),
                                   [&](const BoundaryPolyline& c) { return c.marker == m; });
    if (!known) {
      std::string present;
      for (const BoundaryPolyline& c : curves)
        if (present.find("'" + c.marker + "'") == std::string::npos)
          present += (present.empty() ? "'" : ", '") + c.marker + "'";
      REBAY_FAIL("no boundary curve has the marker '" << m << "' (markers present: "
                                                       << (present.empty() ? "none" : present)
                                                       << ")");
    }
  }
  std::vector<std::pair<Vec2, Vec2>> out;
  for (const BoundaryPolyline& c : curves) {
    if (!markers.empty() && std::find(markers.begin(), markers.end(), c.marker) == markers.end())
      continue;
    const std::size_t n = c.points.size();
    if (n == 1) out.emplace_back(c.points[0], c.points[0]);
    for (std::size_t i = 0; i + 1 < n; ++i) out.emplace_back(c.points[i], c.points[i + 1]);
    if (c.closed && n > 2) out.emplace_back(c.points[n - 1], c.points[0]);
  }
  return out;
}

DistanceSizeField::DistanceSizeField(std::vector<std::pair<Vec2, Vec2>> segments,
                                     DistanceSizeLaw law)
    : distance_(std::move(segments)), law_(law) {
  law_.check();
  saturation_ = law_.saturation_distance();
}

}  // namespace rebay
