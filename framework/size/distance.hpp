// Distance-based sizing (Gmsh's Distance + Threshold fields, and the law `rebay vdb` writes):
//
//   h(x) = min( hmax, h0 + growth * max(0, d(x) - dmin) ),   d(x) = distance to chosen curves.
//
// SegmentDistance answers d(x) with a uniform bucket grid over the segments and a ring search that
// stops as soon as no unvisited bucket can be closer (or once d exceeds the distance at which the law
// saturates at hmax), so a query costs a few segment tests in the mesher's coherent order.
#pragma once

#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "size/size_context.hpp"
#include "size/size_field.hpp"

namespace rebay {

struct DistanceSizeLaw {
  double h0 = 0.0;                                         // size on the curves
  double growth = 0.3;                                     // dh/dd away from them
  double hmax = std::numeric_limits<double>::infinity();   // cap
  double dmin = 0.0;                                       // h = h0 up to this distance

  double operator()(double d) const {
    const double h = h0 + growth * (d > dmin ? d - dmin : 0.0);
    return h < hmax ? h : hmax;
  }
  // Beyond this distance h = hmax (infinity if hmax is).
  double saturation_distance() const;
  // Throws rebay::Error naming the law's parameter that is out of range.
  void check() const;
};

class SegmentDistance {
 public:
  explicit SegmentDistance(std::vector<std::pair<Vec2, Vec2>> segments);
  // min(cap, distance from x to the nearest segment).
  double distance(const Vec2& x, double cap = std::numeric_limits<double>::infinity()) const;
  std::size_t num_segments() const { return segments_.size(); }

 private:
  std::vector<std::pair<Vec2, Vec2>> segments_;
  Vec2 origin_;
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<Index> cell2seg_offset_;  // CSR: nx * ny + 1
  std::vector<Index> cell2seg_;
};

// The segments of the curves whose marker is in `markers` (all curves if `markers` is empty).
// An unknown marker is an Error listing the markers present.
std::vector<std::pair<Vec2, Vec2>> segments_of(std::span<const BoundaryPolyline> curves,
                                               std::span<const std::string> markers = {});

class DistanceSizeField final : public SizeField {
 public:
  DistanceSizeField(std::vector<std::pair<Vec2, Vec2>> segments, DistanceSizeLaw law);
  double size(const Vec2& x) const override {
    return law_(distance_.distance(x, saturation_));
  }
  std::string name() const override { return "distance"; }
  double lipschitz_bound() const override { return law_.growth; }
  const DistanceSizeLaw& law() const { return law_; }

 private:
  SegmentDistance distance_;
  DistanceSizeLaw law_;
  double saturation_;
};

}  // namespace rebay
