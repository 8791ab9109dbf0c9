// Ordinary floating-point geometry of a triangle: circumcentre, circumradius, area, the paper's
// aspect ratio sigma and angles. These are constructions for placing points and measuring quality;
// decisions (orientation, in-circle) go through predicates.hpp.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/types.hpp"

namespace rebay {

// Circumcentre of a, b, c (computed relative to a for accuracy).
inline Vec2 circumcentre(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double bx = b.x() - a.x(), by = b.y() - a.y();
  const double cx = c.x() - a.x(), cy = c.y() - a.y();
  const double d = 2.0 * (bx * cy - by * cx);
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  return Vec2(a.x() + (cy * b2 - by * c2) / d, a.y() + (bx * c2 - cx * b2) / d);
}

// The circumcentre relative to a, without adding a back and subtracting it again (the round trip
// through circumcentre() costs a dependent store and reload in the mesher's inner loop).
inline double circumradius(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double bx = b.x() - a.x(), by = b.y() - a.y();
  const double cx = c.x() - a.x(), cy = c.y() - a.y();
  const double d = 2.0 * (bx * cy - by * cx);
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  // Divided before squaring, so that the squares stay in range over the coordinate range the
  // meshers accept (geometry/scale_limits.hpp).
  const double ux = (cy * b2 - by * c2) / d, uy = (bx * c2 - cx * b2) / d;
  return std::sqrt(ux * ux + uy * uy);
}

inline double signed_area(const Vec2& a, const Vec2& b, const Vec2& c) {
  return 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
}

// Paper section 7.1: sigma = 2 r_in / r_circ, 1 for an equilateral triangle, 0 when degenerate.
// With r_in = 2A / (la + lb + lc) and r_circ = la lb lc / (4A): sigma = 16 A^2 / (P la lb lc).
inline double sigma_quality(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
  const double area = std::fabs(signed_area(a, b, c));
  const double denominator = (la + lb + lc) * la * lb * lc;
  return denominator > 0 ? 16.0 * area * area / denominator : 0.0;
}

// The three interior angles in degrees, the one at a first.
inline void angles_degrees(const Vec2& a, const Vec2& b, const Vec2& c, double out[3]) {
  auto angle = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    const Vec2 u = q - p, v = r - p;
    return std::atan2(std::fabs(u.x() * v.y() - u.y() * v.x()), u.dot(v)) * (180.0 / M_PI);
  };
  out[0] = angle(a, b, c);
  out[1] = angle(b, c, a);
  out[2] = 180.0 - out[0] - out[1];
}

}  // namespace rebay
