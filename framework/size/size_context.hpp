// What a size-field provider may know about the case besides its own parameters: where relative file
// names resolve, the domain's boundary curves (for distance-based fields) and its bounding box (for
// validation by sampling, gradation and the predicted cell count).
#pragma once

#include <algorithm>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace rebay {

// An axis-aligned box [lo, hi].
struct Box2 {
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

  bool empty() const { return !(lo.x() <= hi.x() && lo.y() <= hi.y()); }
  void extend(const Vec2& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  Vec2 size() const { return hi - lo; }
  Vec2 centre() const { return 0.5 * (lo + hi); }
  Box2 padded(double margin) const {
    return Box2{lo - Vec2(margin, margin), hi + Vec2(margin, margin)};
  }
  // Euclidean distance from p to the box (0 inside).
  double distance(const Vec2& p) const {
    const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
    const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
    return std::sqrt(dx * dx + dy * dy);
  }
};

// A boundary curve as a polyline with the boundary marker it carries ("wall", "farfield").
struct BoundaryPolyline {
  std::string marker;
  std::vector<Vec2> points;
  bool closed = true;  // the last point connects back to the first
};

inline Box2 bounding_box(std::span<const BoundaryPolyline> curves) {
  Box2 box;
  for (const BoundaryPolyline& c : curves)
    for (const Vec2& p : c.points) box.extend(p);
  return box;
}

struct SizeFieldContext {
  std::filesystem::path base_dir;            // relative file names resolve here (the case directory)
  std::vector<BoundaryPolyline> boundaries;  // the domain's boundary curves; may be empty
  std::optional<Box2> domain_box;            // the domain's bounding box, if known

  std::filesystem::path resolve(const std::filesystem::path& file) const {
    return file.is_absolute() || base_dir.empty() ? file : base_dir / file;
  }
  // The domain box if given, else the boxes of the boundary curves, else nothing.
  std::optional<Box2> box() const {
    if (domain_box) return domain_box;
    if (!boundaries.empty()) {
      const Box2 b = bounding_box(boundaries);
      if (!b.empty()) return b;
    }
    return std::nullopt;
  }
};

}  // namespace rebay
