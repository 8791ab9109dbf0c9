// Meshes for the Euler tests and benchmark, made without the mesher: structured quadrilateral
// grids split into triangles (optionally with random jitter and random diagonals), mapped to a
// square, a wedge, an annulus around a cylinder, and a NACA 0012 O-grid.
#pragma once

#include <functional>
#include <string>

#include "mesh/mesh2.hpp"

namespace rebay::euler2d::testing {

struct GridSpec {
  int ni = 2, nj = 2;        // points along s and t
  bool periodic_s = false;   // s wraps around (ni points, ni cells)
  double jitter = 0.0;       // interior points moved by up to +-jitter/2 of the spacing in s and t
  bool random_diagonals = false;
  unsigned seed = 1;
  // Markers of the sides t = 0, s = 1, t = 1, s = 0 (the s sides unused when periodic).
  std::string bottom = "bottom", right = "right", top = "top", left = "left";
};

// Points map(s, t) for s, t in [0, 1]; triangles made counter-clockwise whatever the map's
// orientation; boundary edges with the domain on their left.
Mesh2 structured_mesh(const GridSpec& spec, const std::function<Vec2(double, double)>& map);

// The unit square [0, 1]^2 with markers bottom/right/top/left.
Mesh2 square_mesh(int n, double jitter, bool random_diagonals, unsigned seed);

// Supersonic wedge: x in [-0.5, 1], flat wall up to x = 0, then a ramp of angle_deg; top at y = 1.5.
// Markers: "wall" (bottom), "outflow" (right), "top", "inflow" (left). (ni - 1) must be divisible
// by 3 so that the ramp corner is a grid point.
Mesh2 wedge_mesh(int ni, int nj, double angle_deg, double jitter, unsigned seed);

// Annulus r0 < r < r1 around the origin, exponential radial spacing (square cells when
// nr ~ n_theta ln(r1/r0) / 2 pi). Markers: "wall" (r = r0), "farfield" (r = r1).
Mesh2 cylinder_mesh(int n_theta, int nr, double r0, double r1, double jitter, unsigned seed);

// Ni's channel with a 10% circular-arc bump: x in [-1, 2], height 1, the bump on 0 <= x <= 1 of
// thickness 0.1. Markers "bottom", "top" (walls), "inflow" (x = -1), "outflow" (x = 2). (ni - 1)
// must be divisible by 3 so that the bump ends are grid points.
Mesh2 bump_mesh(int ni, int nj, double jitter, unsigned seed);

// O-grid around the NACA 0012 (closed trailing edge, chord 1 from (0, 0) to (1, 0)), marched along
// smoothed normals with geometric growth to about `radius` chords. Markers "airfoil", "farfield".
Mesh2 naca0012_ogrid(int n_around, int n_normal, double radius);

// NACA 0012 (closed trailing edge, chord 1 from (0, 0) to (1, 0)) in a far-field circle of radius
// 50 about (0.5, 0), as cases/naca0012 describes it, meshed by rebay's own generator
// (rebay::generate_mesh, method 2) with the distance size field h = min(hmax, h0 + growth d) from
// the airfoil. Markers "farfield", "airfoil". h0 0.004, growth 0.1 give about 1.1e4 points.
Mesh2 naca0012_rebay_mesh(double h0, double growth, double hmax = 6.0);

// NACA 0012 half thickness at x in [0, 1] (closed trailing edge coefficient 0.1036).
double naca0012_half_thickness(double x);

}  // namespace rebay::euler2d::testing
