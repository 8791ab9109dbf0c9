// The Bowyer-Watson conflict test in 3D (paper section 3): is p strictly inside the circumsphere of
// tetrahedron t? For a ghost (a, b, c, kInfinite) the "circumsphere" is the limit of the spheres
// through a, b, c and a point running to infinity beyond the hull face: the open half-space beyond
// the face plus the open circumdisk of abc in its plane (the 3D form of the 2D ghost rule).
// Every decision is an exact predicate (geometry/predicates.hpp).
#pragma once

#include <Eigen/Geometry>

#include "geometry/predicates.hpp"
#include "tet/tetrahedralisation.hpp"

namespace rebay {

// orient3d with an exact shortcut for the commonest degeneracy of meshing: four points with one
// coordinate in common lie in an axis-aligned plane (a box face), and the determinant, having a zero
// column, is exactly 0. The floating-point filter cannot decide a zero, so this saves the exact
// evaluation; any other input goes to orient3d.
inline int orient3d_axis_aware(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  for (int i = 0; i < 3; ++i)
    if (a[i] == b[i] && b[i] == c[i] && c[i] == d[i]) return 0;
  return orient3d(a, b, c, d);
}

// For p in the plane of a, b, c (orient3d(a, b, c, p) == 0, a, b, c not collinear): +1 if p lies
// strictly inside the circumcircle of abc, 0 on it, -1 outside. Exact: the sphere through a, b, c
// and any point q off their plane cuts the plane exactly in that circle, so the sign is insphere's
// for q = a + |b - a| n, n the rounded unit normal (q only needs to be off the plane, which orient3d
// checks; at a distance like the triangle's size the floating-point filter decides most cases).
inline int coplanar_incircle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
  Vec3 n = (b - a).cross(c - a);
  const double length = n.norm();
  if (length > 0 && std::isfinite(length)) n *= (b - a).norm() / length;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const Vec3 q = a + n;
    const int o = orient3d(a, b, c, q);
    if (o != 0) return o * insphere(a, b, c, q, p);
    n *= 1024.0;  // the normal vanished against a's magnitude: push q further away
  }
  // a, b, c (nearly) collinear in floating point: try the coordinate axes.
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 q = a;
    q[axis] += 1.0 + std::fabs(a[axis]);
    const int o = orient3d(a, b, c, q);
    if (o != 0) return o * insphere(a, b, c, q, p);
  }
  return -1;  // a, b, c exactly collinear: no circle
}

// Is p in conflict with live tetrahedron t (ghost rule for ghosts)?
inline bool tet_in_conflict(const Tetrahedralisation& tet, Index t, const Vec3& p) {
  const Index* v = &tet.tet2vert[4 * t];
  const Vec3& a = tet.points[v[0]];
  const Vec3& b = tet.points[v[1]];
  const Vec3& c = tet.points[v[2]];
  if (v[3] != kInfinite) return insphere(a, b, c, tet.points[v[3]], p) > 0;
  const int o = orient3d_axis_aware(a, b, c, p);
  if (o != 0) return o > 0;
  return coplanar_incircle(a, b, c, p) > 0;
}

}  // namespace rebay
