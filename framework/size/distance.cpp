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

SegmentDistance::SegmentDistance(std::vector<std::pair<Vec2, Vec2>> segments) {
  REBAY_CHECK(!segments.empty(), "distance: there are no curve segments to measure from");
  for (const auto& [a, b] : segments)
    REBAY_CHECK(std::isfinite(a.x()) && std::isfinite(a.y()) && std::isfinite(b.x()) &&
                    std::isfinite(b.y()),
                "distance: a curve point has a non-finite coordinate");
  segments_ = std::move(segments);
  std::vector<Index> ids(segments_.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<Index>(i);
  nodes_.reserve(ids.size() / 2 + 1);
  build(ids, 0, ids.size());
  std::vector<std::pair<Vec2, Vec2>> ordered(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) ordered[k] = segments_[static_cast<std::size_t>(ids[k])];
  segments_ = std::move(ordered);
}

Index SegmentDistance::build(std::vector<Index>& ids, std::size_t lo, std::size_t hi) {
  constexpr std::size_t kLeafSize = 4;
  Box2 box;
  for (std::size_t k = lo; k < hi; ++k) {
    const auto& [a, b] = segments_[static_cast<std::size_t>(ids[k])];
    box.extend(a), box.extend(b);
  }
  const Index id = static_cast<Index>(nodes_.size());
  nodes_.push_back(Node{box.lo.x(), box.lo.y(), box.hi.x(), box.hi.y(), static_cast<Index>(lo), 0,
                        kNone, kNone});
  if (hi - lo <= kLeafSize) {
    nodes_[static_cast<std::size_t>(id)].count = static_cast<Index>(hi - lo);
    return id;
  }
  // Median split of the segments' midpoints along the longer side of the box.
  const int axis = box.size().x() >= box.size().y() ? 0 : 1;
  const std::size_t mid = lo + (hi - lo) / 2;
  std::nth_element(ids.begin() + static_cast<std::ptrdiff_t>(lo),
                   ids.begin() + static_cast<std::ptrdiff_t>(mid),
                   ids.begin() + static_cast<std::ptrdiff_t>(hi), [&](Index p, Index q) {
                     const auto& sp = segments_[static_cast<std::size_t>(p)];
                     const auto& sq = segments_[static_cast<std::size_t>(q)];
                     return sp.first[axis] + sp.second[axis] < sq.first[axis] + sq.second[axis];
                   });
  const Index left = build(ids, lo, mid);
  const Index right = build(ids, mid, hi);
  nodes_[static_cast<std::size_t>(id)].left = left;
  nodes_[static_cast<std::size_t>(id)].right = right;
  return id;
}

double SegmentDistance::distance(const Vec2& x, double cap) const {
  // Start from the previous query's nearest segment: in coherent order it is near the answer.
  Index best_segment = hint_.load(std::memory_order_relaxed);
  const auto& [ha, hb] = segments_[static_cast<std::size_t>(best_segment)];
  double best2 = segment_distance2(x, ha, hb);
  const double cap2 = cap < std::numeric_limits<double>::infinity() ? cap * cap : cap;
  if (!(best2 < cap2)) best2 = cap2;
  auto node_distance2 = [&](const Node& n) {
    const double dx = std::max(std::max(n.x0 - x.x(), 0.0), x.x() - n.x1);
    const double dy = std::max(std::max(n.y0 - x.y(), 0.0), x.y() - n.y1);
    return dx * dx + dy * dy;
  };
  Index stack[96];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[static_cast<std::size_t>(stack[--top])];
    if (node_distance2(n) >= best2) continue;
    if (n.count > 0) {
      for (Index k = n.first; k < n.first + n.count; ++k) {
        const auto& [a, b] = segments_[static_cast<std::size_t>(k)];
        const double d2 = segment_distance2(x, a, b);
        if (d2 < best2) best2 = d2, best_segment = k;
      }
      continue;
    }
    const Node& l = nodes_[static_cast<std::size_t>(n.left)];
    const Node& r = nodes_[static_cast<std::size_t>(n.right)];
    const double dl = node_distance2(l), dr = node_distance2(r);
    const bool left_first = dl <= dr;
    const double d_first = left_first ? dl : dr, d_second = left_first ? dr : dl;
    if (d_second < best2) stack[top++] = left_first ? n.right : n.left;
    if (d_first < best2) stack[top++] = left_first ? n.left : n.right;
  }
  hint_.store(best_segment, std::memory_order_relaxed);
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
