#include "io/boundary_domain.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "core/error.hpp"

namespace rebay {

namespace {

// A polyline parametrised by cumulative chord length on [0, 1].
CurvePiece polyline_piece(const std::string& marker, std::vector<Vec2> pts) {
  auto s = std::make_shared<std::vector<double>>(pts.size(), 0.0);
  for (std::size_t i = 1; i < pts.size(); ++i) (*s)[i] = (*s)[i - 1] + (pts[i] - pts[i - 1]).norm();
  for (double& v : *s) v /= s->back();
  const bool straight = pts.size() == 2;
  auto p = std::make_shared<std::vector<Vec2>>(std::move(pts));
  return CurvePiece{marker,
                    [p, s](double u) -> Vec2 {
                      if (u <= 0.0) return p->front();
                      if (u >= 1.0) return p->back();
                      const auto it = std::upper_bound(s->begin(), s->end(), u);
                      const std::size_t i = static_cast<std::size_t>(it - s->begin()) - 1;
                      const double w = ((*s)[i + 1] > (*s)[i]) ? (u - (*s)[i]) / ((*s)[i + 1] - (*s)[i]) : 0.0;
                      return (*p)[i] + w * ((*p)[i + 1] - (*p)[i]);
                    },
                    straight};
}

double bbox_size(const BoundaryCurves2& c, const std::vector<Index>& loop) {
  Vec2 lo = c.points[loop[0]], hi = lo;
  for (Index v : loop) {
    lo = lo.cwiseMin(c.points[v]);
    hi = hi.cwiseMax(c.points[v]);
  }
  return (hi - lo).x() * (hi - lo).y() + (hi - lo).squaredNorm();  // area, ties broken by diagonal
}

}  // namespace

Domain boundary_to_domain(const BoundaryCurves2& curves, const BoundaryToDomainOptions& options) {
  REBAY_CHECK(!curves.loop2vert.empty(), "the boundary has no closed curves");
  const double cos_corner = std::cos(options.corner_angle_deg * std::numbers::pi / 180.0);
  std::vector<std::size_t> order(curves.loop2vert.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return bbox_size(curves, curves.loop2vert[a]) > bbox_size(curves, curves.loop2vert[b]);
  });

  Domain domain;
  for (std::size_t k : order) {
    const auto& loop = curves.loop2vert[k];
    const auto& markers = curves.loop_edge2marker[k];
    const std::size_t n = loop.size();
    REBAY_CHECK(n >= 3, "boundary curve " << k << " has only " << n << " edges; a closed curve needs 3");
    // Piece starts: marker changes and corners.
    std::vector<std::size_t> starts;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t prev = (i + n - 1) % n;
      bool split = options.keep_all_vertices || markers[prev] != markers[i];
      if (!split) {
        const Vec2 d1 = curves.points[loop[i]] - curves.points[loop[prev]];
        const Vec2 d2 = curves.points[loop[(i + 1) % n]] - curves.points[loop[i]];
        split = d1.dot(d2) < cos_corner * d1.norm() * d2.norm();
      }
      if (split) starts.push_back(i);
    }
    if (starts.empty()) starts.push_back(0);  // a smooth closed curve with one marker: one piece

    BoundaryLoop out;
    out.name = curves.marker_names[static_cast<std::size_t>(markers[starts[0]])];
    for (std::size_t j = 0; j < starts.size(); ++j) {
      const std::size_t a = starts[j];
      const std::size_t b = starts[(j + 1) % starts.size()];
      const std::size_t count = (b > a ? b - a : b + n - a);  // edges in the piece (n if one piece)
      std::vector<Vec2> pts;
      pts.reserve(count + 1);
      for (std::size_t i = 0; i <= count; ++i) pts.push_back(curves.points[loop[(a + i) % n]]);
      out.pieces.push_back(polyline_piece(curves.marker_names[static_cast<std::size_t>(markers[a])], std::move(pts)));
    }
    domain.loops.push_back(std::move(out));
  }
  return domain;
}

}  // namespace rebay
