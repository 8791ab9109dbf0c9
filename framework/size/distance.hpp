// Distance-based sizing (Gmsh's Distance + Threshold fields, and the law `rebay vdb` writes):
//
//   h(x) = min( hmax, h0 + growth * max(0, d(x) - dmin) ),   d(x) = distance to chosen curves.
//
// SegmentDistance answers d(x) with a bounding-volume tree over the segments and a branch-and-bound
// search that starts from the segment nearest to the previous query (a relaxed atomic hint, shared by
// threads without locks) and prunes every node farther than the best segment so far or than the
// distance at which the law saturates at hmax; a query in the mesher's coherent order costs a few
// box and segment tests.
#pragma once

#include <atomic>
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
  struct Node {
    double x0, y0, x1, y1;  // bounding box of the node's segments
    Index first, count;     // a leaf: segments [first, first + count); else count = 0 and
    Index left, right;      //   children left, right
  };
  Index build(std::vector<Index>& ids, std::size_t lo, std::size_t hi);

  std::vector<std::pair<Vec2, Vec2>> segments_;  // in tree order
  std::vector<Node> nodes_;
  mutable std::atomic<Index> hint_{0};           // the segment nearest to the last query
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
