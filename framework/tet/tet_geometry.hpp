// Ordinary floating-point geometry of a tetrahedron (the 3D counterpart of
// geometry/triangle_geometry.hpp): circumcentres, volume, the 3D sigma and dihedral angles. These
// are constructions and measures; decisions go through predicates.hpp.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/types.hpp"

namespace rebay {

// The paper's f is a circumradius. For the regular tetrahedron of edge h it is h sqrt(6) / 4, and the
// circumradius of its faces h / sqrt(3): the 3D conversions, in one place.
inline double tet_circumradius_from_edge_length(double h) { return h * 0.61237243569579452455; }
inline double face_circumradius_from_edge_length(double h) { return h * 0.57735026918962576451; }

// Circumcentre of tetrahedron a, b, c, d (relative to a for accuracy).
inline Vec3 tet_circumcentre(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u = b - a, v = c - a, w = d - a;
  const Vec3 vw = v.cross(w), wu = w.cross(u), uv = u.cross(v);
  const double den = 2.0 * u.dot(vw);
  return a + (u.squaredNorm() * vw + v.squaredNorm() * wu + w.squaredNorm() * uv) / den;
}

// Circumcentre of triangle a, b, c in space (in its plane).
inline Vec3 triangle_circumcentre3(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, v = c - a, w = u.cross(v);
  return a + (u.squaredNorm() * v.cross(w) + v.squaredNorm() * w.cross(u)) / (2.0 * w.squaredNorm());
}

inline double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

// sigma = 3 r_in / r_circ: 1 for the regular tetrahedron, 0 when flat (the 3D form of section 7.1's
// measure). r_in = 3 V / (sum of face areas).
inline double tet_sigma(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double v = std::fabs(tet_volume(a, b, c, d));
  const double area = 0.5 * ((b - a).cross(c - a).norm() + (b - a).cross(d - a).norm() +
                             (c - a).cross(d - a).norm() + (c - b).cross(d - b).norm());
  if (!(v > 0) || !(area > 0)) return 0.0;
  const double r_in = 3.0 * v / area;
  const double r_circ = (tet_circumcentre(a, b, c, d) - a).norm();
  return std::isfinite(r_circ) && r_circ > 0 ? std::min(1.0, 3.0 * r_in / r_circ) : 0.0;
}

// The six dihedral angles in degrees, at edges (0,1), (0,2), (0,3), (1,2), (1,3), (2,3).
inline void tet_dihedral_angles(const Vec3 p[4], double out[6]) {
  // Outward normals of the faces opposite each vertex.
  Vec3 n[4];
  n[0] = (p[2] - p[1]).cross(p[3] - p[1]);
  n[1] = (p[3] - p[0]).cross(p[2] - p[0]);
  n[2] = (p[1] - p[0]).cross(p[3] - p[0]);
  n[3] = (p[2] - p[0]).cross(p[1] - p[0]);
  // Orient them outward whatever the tetrahedron's orientation.
  for (int k = 0; k < 4; ++k)
    if (n[k].dot(p[k] - p[(k + 1) % 4]) > 0) n[k] = -n[k];
  static constexpr int kEdge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (int e = 0; e < 6; ++e) {
    int o[2], c = 0;
    for (int k = 0; k < 4; ++k)
      if (k != kEdge[e][0] && k != kEdge[e][1]) o[c++] = k;
    const double den = n[o[0]].norm() * n[o[1]].norm();
    const double cosine = den > 0 ? std::clamp(-n[o[0]].dot(n[o[1]]) / den, -1.0, 1.0) : 1.0;
    out[e] = std::acos(cosine) * (180.0 / M_PI);
  }
}

// The cosine of the smallest dihedral angle (the largest cosine of the six), without any acos: for
// comparisons against a threshold in hot loops. 1 for a flat tetrahedron.
inline double tet_min_dihedral_cosine(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // Unit normals of the four faces, all pointing out of (or all into) the tetrahedron: the sign
  // cancels in the products.
  Vec3 n[4] = {(c - b).cross(d - b), (d - a).cross(c - a), (b - a).cross(d - a), (c - a).cross(b - a)};
  for (Vec3& x : n) {
    const double l = x.norm();
    if (!(l > 0)) return 1.0;
    x /= l;
  }
  double m = -1.0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) m = std::max(m, -n[i].dot(n[j]));
  return std::min(m, 1.0);
}

inline double tet_min_dihedral(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return std::acos(tet_min_dihedral_cosine(a, b, c, d)) * (180.0 / M_PI);
}

}  // namespace rebay
