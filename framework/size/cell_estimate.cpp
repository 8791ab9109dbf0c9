#include "size/cell_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace rebay {

namespace {

// Cells per unit area for target edge length h: 1 / (1.3 rho^2) with rho = h / sqrt(3).
inline double cell_density(double h) { return 3.0 / (1.3 * h * h); }

constexpr double kBaseCells = 16384.0;
constexpr int kMaxSubdivision = 8;

}  // namespace

double predicted_cell_count(const SizeField& field, const Box2& box,
                            std::span<const BoundaryPolyline> polygons) {
  REBAY_CHECK(!box.empty(), "predicted cell count: the domain box is empty");
  const Vec2 extent = box.size();
  const double longest = std::max(extent.x(), extent.y());
  REBAY_CHECK(longest > 0.0, "predicted cell count: the domain box has zero size");
  // Square-ish cells; a degenerate (flat) box gets one row.
  double s = std::sqrt(std::max(extent.x() * extent.y(), longest * longest / kBaseCells) / kBaseCells);
  const int nx = std::max(1, static_cast<int>(std::ceil(extent.x() / s)));
  const int ny = std::max(1, static_cast<int>(std::ceil(extent.y() / s)));
  const double dx = extent.x() / nx, dy = extent.y() / ny;

  // Size at the grid corners.
  std::vector<Vec2> corners;
  corners.reserve(static_cast<std::size_t>(nx + 1) * static_cast<std::size_t>(ny + 1));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) corners.push_back(box.lo + Vec2(dx * i, dy * j));
  std::vector<double> hc(corners.size());
  field.size_batch(corners, hc);

  std::vector<std::pair<Vec2, Vec2>> edges;
  for (const BoundaryPolyline& c : polygons)
    for (std::size_t k = 0; k < c.points.size(); ++k)
      edges.emplace_back(c.points[k], c.points[(k + 1) % c.points.size()]);

  double total = 0.0;
  std::vector<double> crossings;
  std::vector<Vec2> sub;
  std::vector<double> hs;
  for (int j = 0; j < ny; ++j) {
    const double yc = box.lo.y() + dy * (j + 0.5);
    if (!edges.empty()) {
      crossings.clear();
      for (const auto& [a, b] : edges) {
        if ((a.y() > yc) == (b.y() > yc)) continue;
        crossings.push_back(a.x() + (yc - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
      }
      std::sort(crossings.begin(), crossings.end());
    }
    for (int i = 0; i < nx; ++i) {
      const Vec2 centre(box.lo.x() + dx * (i + 0.5), yc);
      if (!edges.empty()) {
        const auto left = std::lower_bound(crossings.begin(), crossings.end(), centre.x());
        if ((left - crossings.begin()) % 2 == 0) continue;  // outside the polygons
      }
      const std::size_t c0 = static_cast<std::size_t>(j) * static_cast<std::size_t>(nx + 1) +
                             static_cast<std::size_t>(i);
      const std::size_t c2 = c0 + static_cast<std::size_t>(nx + 1);
      const double hcentre = field.size(centre);
      const double hmin = std::min({hcentre, hc[c0], hc[c0 + 1], hc[c2], hc[c2 + 1]});
      const double hmax = std::max({hcentre, hc[c0], hc[c0 + 1], hc[c2], hc[c2 + 1]});
      REBAY_CHECK(hmin > 0.0 && std::isfinite(hmax),
                  "predicted cell count: the size field '" << field.name()
                                                           << "' is not positive and finite near ("
                                                           << centre.x() << ", " << centre.y() << ")");
      // Sub-sample where the cell is large against the local size and the size varies in it.
      const double ratio = std::max(dx, dy) / hmin;
      const int k = hmax > 1.05 * hmin ? std::clamp(static_cast<int>(std::ceil(ratio)), 1, kMaxSubdivision) : 1;
      if (k == 1) {
        total += dx * dy * (cell_density(hcentre) * 0.5 +
                            0.125 * (cell_density(hc[c0]) + cell_density(hc[c0 + 1]) +
                                     cell_density(hc[c2]) + cell_density(hc[c2 + 1])));
        continue;
      }
      sub.clear();
      for (int b = 0; b < k; ++b)
        for (int a = 0; a < k; ++a)
          sub.push_back(box.lo + Vec2(dx * (i + (a + 0.5) / k), dy * (j + (b + 0.5) / k)));
      hs.resize(sub.size());
      field.size_batch(sub, hs);
      double sum = 0.0;
      for (const double h : hs) sum += cell_density(h);
      total += dx * dy * sum / static_cast<double>(sub.size());
    }
  }
  return total;
}

double check_predicted_cell_count(const SizeField& field, const Box2& box,
                                  std::span<const BoundaryPolyline> polygons, double max_cells) {
  const double n = predicted_cell_count(field, box, polygons);
  if (n > max_cells) {
    std::ostringstream out;
    out.precision(3);
    out << "the size field '" << field.name() << "' predicts about " << n
        << " triangles (the integral of 1/(1.3 rho^2), rho = h/sqrt(3)), more than --max-cells = "
        << max_cells << "; coarsen the size field (larger h, scale, hmin) or raise --max-cells";
    throw Error(out.str());
  }
  return n;
}

}  // namespace rebay
