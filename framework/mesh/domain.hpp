// The domain to mesh: a planar straight-line graph made of closed boundary loops, each a chain of
// curve pieces carrying a boundary marker (the name the solver's boundary conditions use).
//
//   loop 0        the outer boundary;
//   loops 1..n-1  holes, strictly inside the outer boundary and disjoint from each other.
// The orientation of the input does not matter: discretise_boundary() orients the outer loop CCW
// and holes CW, so the domain always lies to the left of every boundary edge.
//
// A piece is known exactly (a parametric map on [0, 1]), so that points can be placed on the true
// curve wherever the size function asks (paper section 4: the boundary points are the start).
// Piece endpoints are kept as mesh vertices (polygon corners, an airfoil's trailing edge).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace rebay {

struct CurvePiece {
  std::string marker;                 // boundary marker name
  std::function<Vec2(double)> eval;   // eval(0) = start, eval(1) = end = next piece's start
  bool straight = false;              // a segment: no need to sample it densely
};

struct BoundaryLoop {
  std::string name;                   // for messages ("curve 'flap'")
  std::vector<CurvePiece> pieces;
};

struct Domain {
  std::vector<BoundaryLoop> loops;    // loops[0] is the outer boundary, the rest are holes
};

// Built-in curves. Each returns a loop; `marker` names every piece unless markers are given per side.
BoundaryLoop make_polygon(const std::string& name, const std::vector<Vec2>& vertices,
                          const std::vector<std::string>& edge_markers);  // one marker, or one per edge
BoundaryLoop make_circle(const std::string& name, const Vec2& centre, double radius);
BoundaryLoop make_ellipse(const std::string& name, const Vec2& centre, double a, double b,
                          double angle_deg = 0.0);
BoundaryLoop make_rectangle(const std::string& name, const Vec2& lower, const Vec2& upper,
                            const std::vector<std::string>& side_markers);  // 1 or 4: bottom, right, top, left
// NACA 4-digit section with closed trailing edge (thickness coefficient -0.1036), leading edge at
// `origin`, given chord, rotated by `angle_deg` (positive = nose up, i.e. clockwise) about origin.
BoundaryLoop make_naca4(const std::string& name, const std::string& digits, double chord,
                        const Vec2& origin, double angle_deg);
// A smooth closed curve through `points` (e.g. Selig airfoil coordinates), linear between them,
// with a kept vertex at points[0] only.
BoundaryLoop make_closed_curve(const std::string& name, const std::vector<Vec2>& points);

}  // namespace rebay
