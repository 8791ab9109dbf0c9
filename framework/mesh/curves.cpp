#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "mesh/domain.hpp"

namespace rebay {

namespace {

void check_finite(const std::string& name, const Vec2& p) {
  REBAY_CHECK(std::isfinite(p.x()) && std::isfinite(p.y()),
              "curve '" << name << "': non-finite coordinate (" << p.x() << ", " << p.y() << ")");
}

CurvePiece segment(const std::string& marker, const Vec2& a, const Vec2& b) {
  return {marker, [a, b](double s) -> Vec2 { return a + s * (b - a); }, true};
}

}  // namespace

BoundaryLoop make_polygon(const std::string& name, const std::vector<Vec2>& vertices,
                          const std::vector<std::string>& edge_markers) {
  const std::size_t n = vertices.size();
  REBAY_CHECK(n >= 3, "curve '" << name << "': a polygon needs at least 3 points, got " << n);
  REBAY_CHECK(edge_markers.size() == 1 || edge_markers.size() == n,
              "curve '" << name << "': give one marker or one per edge (" << n << "), got "
                        << edge_markers.size());
  BoundaryLoop loop{name, {}};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = vertices[i];
    const Vec2& b = vertices[(i + 1) % n];
    check_finite(name, a);
    REBAY_CHECK(a != b, "curve '" << name << "': points " << i << " and " << (i + 1) % n
                                  << " are the same point (" << a.x() << ", " << a.y()
                                  << "); remove the duplicate");
    loop.pieces.push_back(segment(edge_markers.size() == 1 ? edge_markers[0] : edge_markers[i], a, b));
  }
  return loop;
}

BoundaryLoop make_ellipse(const std::string& name, const Vec2& centre, double a, double b,
                          double angle_deg) {
  check_finite(name, centre);
  REBAY_CHECK(a > 0 && b > 0 && std::isfinite(a) && std::isfinite(b),
              "curve '" << name << "': radii must be positive and finite, got " << a << ", " << b);
  const double c = std::cos(angle_deg * M_PI / 180.0), s = std::sin(angle_deg * M_PI / 180.0);
  BoundaryLoop loop{name, {}};
  loop.pieces.push_back({name, [=](double t) -> Vec2 {
                           const double x = a * std::cos(2.0 * M_PI * t), y = b * std::sin(2.0 * M_PI * t);
                           return centre + Vec2(c * x - s * y, s * x + c * y);
                         }});
  return loop;
}

BoundaryLoop make_circle(const std::string& name, const Vec2& centre, double radius) {
  return make_ellipse(name, centre, radius, radius);
}

BoundaryLoop make_rectangle(const std::string& name, const Vec2& lower, const Vec2& upper,
                            const std::vector<std::string>& side_markers) {
  REBAY_CHECK(upper.x() > lower.x() && upper.y() > lower.y(),
              "curve '" << name << "': rectangle needs lower < upper in x and y");
  REBAY_CHECK(side_markers.size() == 1 || side_markers.size() == 4,
              "curve '" << name << "': give one marker or four (bottom, right, top, left)");
  return make_polygon(name,
                      {lower, Vec2(upper.x(), lower.y()), upper, Vec2(lower.x(), upper.y())},
                      side_markers);
}

BoundaryLoop make_naca4(const std::string& name, const std::string& digits, double chord,
                        const Vec2& origin, double angle_deg) {
  REBAY_CHECK(digits.size() == 4 && digits.find_first_not_of("0123456789") == std::string::npos,
              "curve '" << name << "': NACA designation must be 4 digits (e.g. \"0012\"), got '"
                        << digits << "'");
  REBAY_CHECK(chord > 0 && std::isfinite(chord), "curve '" << name << "': chord must be positive");
  const double m = (digits[0] - '0') / 100.0;
  const double p = (digits[1] - '0') / 10.0;
  const double t = std::stoi(digits.substr(2)) / 100.0;
  REBAY_CHECK(t > 0, "curve '" << name << "': thickness must be positive (NACA " << digits << ")");
  REBAY_CHECK(m == 0 || (p > 0 && p < 1), "curve '" << name << "': cambered NACA needs 0 < p < 1");
  const double c = std::cos(-angle_deg * M_PI / 180.0), s = std::sin(-angle_deg * M_PI / 180.0);
  BoundaryLoop loop{name, {}};
  // u in [0, 1]: upper surface from the trailing edge (u = 0) to the leading edge (u = 0.5), then
  // the lower surface back. x = (1 + cos 2 pi u) / 2 clusters parameter density at both edges.
  loop.pieces.push_back({name, [=](double u) -> Vec2 {
                           const double x = 0.5 * (1.0 + std::cos(2.0 * M_PI * u));
                           const double yt = 5.0 * t * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x +
                                                        0.2843 * x * x * x - 0.1036 * x * x * x * x);
                           double yc = 0, dyc = 0;
                           if (m > 0) {
                             if (x < p) {
                               yc = m / (p * p) * (2 * p * x - x * x);
                               dyc = 2 * m / (p * p) * (p - x);
                             } else {
                               yc = m / ((1 - p) * (1 - p)) * (1 - 2 * p + 2 * p * x - x * x);
                               dyc = 2 * m / ((1 - p) * (1 - p)) * (p - x);
                             }
                           }
                           const double th = std::atan(dyc);
                           const double sign = u <= 0.5 ? 1.0 : -1.0;
                           const double px = chord * (x - sign * yt * std::sin(th));
                           const double py = chord * (yc + sign * yt * std::cos(th));
                           return origin + Vec2(c * px - s * py, s * px + c * py);
                         }});
  return loop;
}

BoundaryLoop make_closed_curve(const std::string& name, const std::vector<Vec2>& points) {
  const std::size_t n = points.size();
  REBAY_CHECK(n >= 3, "curve '" << name << "': needs at least 3 points, got " << n);
  for (std::size_t i = 0; i < n; ++i) {
    check_finite(name, points[i]);
    REBAY_CHECK(points[i] != points[(i + 1) % n] || (i + 1 == n),
                "curve '" << name << "': points " << i << " and " << i + 1 << " coincide");
  }
  std::vector<Vec2> pts = points;
  if (pts.front() == pts.back()) pts.pop_back();  // an explicitly closed list
  REBAY_CHECK(pts.size() >= 3, "curve '" << name << "': needs at least 3 distinct points");
  // Parametrise by cumulative chord length.
  std::vector<double> s(pts.size() + 1, 0.0);
  for (std::size_t i = 0; i < pts.size(); ++i) s[i + 1] = s[i] + (pts[(i + 1) % pts.size()] - pts[i]).norm();
  for (double& v : s) v /= s.back();
  BoundaryLoop loop{name, {}};
  loop.pieces.push_back({name, [pts, s](double u) -> Vec2 {
                           const auto it = std::upper_bound(s.begin(), s.end(), u);
                           std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - s.begin() - 1, 0));
                           i = std::min(i, pts.size() - 1);
                           const double w = (s[i + 1] > s[i]) ? (u - s[i]) / (s[i + 1] - s[i]) : 0.0;
                           return pts[i] + w * (pts[(i + 1) % pts.size()] - pts[i]);
                         }});
  return loop;
}

}  // namespace rebay
