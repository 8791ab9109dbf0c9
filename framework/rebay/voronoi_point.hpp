// Paper section 6.2: where to put the new point on the Voronoi segment of edge PQ.
//
// P, Q: the edge shared by the active triangle and an accepted (or external) neighbour; C_A: the
// active triangle's circumcentre; rho_M = f(M), the prescribed circumradius at the midpoint M.
// With p = |PQ| / 2 and q = |C_A M| the paper limits rho_M to
//     rho_hat = min( max(rho_M, p), (p^2 + q^2) / (2 q) )        (NOTES.md: the lost comma)
// and places X = M + d e with d = rho_hat + sqrt(rho_hat^2 - p^2), e the unit normal of PQ pointing
// into the active triangle. An equilateral target (rho = 2p / sqrt 3) gives d = sqrt(3) p.
// The limit keeps X on the segment only while q >= p; when the Voronoi segment is shorter than
// that ("S too short with respect to |PQ|", end of 6.2) X is the Voronoi vertex C_A itself, as in
// method 1. We also never go beyond C_A (X stays inside the active triangle's circumcircle, which
// the paper's argument needs); if C_A lies on the far side of PQ (an obtuse active triangle) X
// goes halfway to the far side of the circumcircle along e.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/types.hpp"

namespace rebay {

// The placement along e, free of the dimension (the tetrahedral mesher uses it with P, Q replaced
// by a face, p by the face's circumradius and M by its circumcentre: tet/mesher3.cpp).
struct VoronoiStep {
  double d;                // X = M + d e, unless at_voronoi_vertex
  bool at_voronoi_vertex;  // X = C_A
};

// p = |PQ| / 2, q = (C_A - M) . e (signed: > 0 when C_A is on the active side), rho_active the
// active triangle's circumradius, rho_m the prescribed circumradius at M.
inline VoronoiStep voronoi_segment_step(double p, double q, double rho_active, double rho_m) {
  if (q <= 0) {
    // The Voronoi segment does not reach the active side.
    const double limit = 0.5 * (q + rho_active);
    const double rho_hat = std::max(rho_m, p);
    const double d = rho_hat + std::sqrt(std::max(rho_hat * rho_hat - p * p, 0.0));
    return {std::min(d, limit), false};
  }
  if (q < p) return {q, true};
  const double rho_hat = std::min(std::max(rho_m, p), (p * p + q * q) / (2.0 * q));
  const double d = rho_hat + std::sqrt(std::max(rho_hat * rho_hat - p * p, 0.0));
  if (d >= q) return {q, true};
  return {d, false};
}

struct VoronoiPoint {
  Vec2 x;
  bool at_voronoi_vertex;  // the fallback to C_A was taken
};

// `inward` is the unit normal of PQ pointing into the active triangle; rho_active its circumradius.
inline VoronoiPoint voronoi_segment_point(const Vec2& p_pt, const Vec2& q_pt, const Vec2& centre,
                                          double rho_active, const Vec2& inward, double rho_m) {
  const Vec2 m = 0.5 * (p_pt + q_pt);
  const double p = 0.5 * (q_pt - p_pt).norm();
  const double q = (centre - m).dot(inward);
  const VoronoiStep step = voronoi_segment_step(p, q, rho_active, rho_m);
  if (step.at_voronoi_vertex) return {centre, true};
  return {m + step.d * inward, false};
}

}  // namespace rebay
