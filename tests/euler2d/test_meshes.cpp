#include "test_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"
#include "core/params.hpp"
#include "geometry/predicates.hpp"
#include "mesh/domain.hpp"
#include "pipeline/mesh_case.hpp"

namespace rebay::euler2d::testing {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

Mesh2 structured_mesh(const GridSpec& g, const std::function<Vec2(double, double)>& map) {
  const int ni = g.ni, nj = g.nj;
  const int cells_i = g.periodic_s ? ni : ni - 1;
  std::mt19937 rng(g.seed);
  std::uniform_real_distribution<double> uni(-0.5, 0.5);
  auto id = [&](int i, int j) { return static_cast<Index>(j * ni + (i % ni)); };

  Mesh2 m;
  m.points.resize(static_cast<std::size_t>(ni) * static_cast<std::size_t>(nj));
  const double ds = 1.0 / cells_i, dt = 1.0 / (nj - 1);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      double s = i * ds, t = j * dt;
      const bool interior_t = j > 0 && j < nj - 1;
      const bool interior_s = g.periodic_s || (i > 0 && i < ni - 1);
      if (g.jitter > 0.0 && interior_t && interior_s) {
        s += g.jitter * ds * uni(rng);
        t += g.jitter * dt * uni(rng);
      }
      m.points[id(i, j)] = map(s, t);
    }

  for (int j = 0; j + 1 < nj; ++j)
    for (int i = 0; i < cells_i; ++i) {
      const Index p00 = id(i, j), p10 = id(i + 1, j), p11 = id(i + 1, j + 1), p01 = id(i, j + 1);
      bool flip = g.random_diagonals ? (rng() & 1u) != 0 : ((i + j) % 2) != 0;
      // A jittered quad may be non-convex: then only one diagonal lies inside it.
      const auto& x = m.points;
      if (!flip && orient2d(x[p00], x[p10], x[p11]) != orient2d(x[p00], x[p11], x[p01])) flip = true;
      else if (flip && orient2d(x[p00], x[p10], x[p01]) != orient2d(x[p10], x[p11], x[p01])) flip = false;
      if (!flip)
        m.tri2vert.insert(m.tri2vert.end(), {p00, p10, p11, p00, p11, p01});
      else
        m.tri2vert.insert(m.tri2vert.end(), {p00, p10, p01, p10, p11, p01});
    }

  // Orientation: the map may reverse it; then reverse every triangle.
  int positive = 0, negative = 0;
  Index last_positive = 0, last_negative = 0;
  for (Index t = 0; t < m.num_triangles(); ++t) {
    const int o = orient2d(m.points[m.tri2vert[3 * t]], m.points[m.tri2vert[3 * t + 1]],
                           m.points[m.tri2vert[3 * t + 2]]);
    if (o > 0) ++positive, last_positive = t;
    else ++negative, last_negative = t;
  }
  const Index odd = positive < negative ? last_positive : last_negative;
  REBAY_CHECK(positive == 0 || negative == 0,
              "structured_mesh: the map folds the grid (" << positive << " positive, " << negative
                                                          << " negative), e.g. near point "
                                                          << m.tri2vert[3 * odd] << " at ("
                                                          << m.points[m.tri2vert[3 * odd]].x() << ", "
                                                          << m.points[m.tri2vert[3 * odd]].y() << ")");
  if (negative > 0)
    for (Index t = 0; t < m.num_triangles(); ++t) std::swap(m.tri2vert[3 * t + 1], m.tri2vert[3 * t + 2]);

  // Boundary edges: directed triangle edges whose reverse is absent, marked by their grid side.
  std::unordered_map<std::uint64_t, int> directed;
  auto key = [](Index a, Index b) {
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(static_cast<std::uint32_t>(b));
  };
  for (Index t = 0; t < m.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) directed[key(m.tri2vert[3 * t + k], m.tri2vert[3 * t + (k + 1) % 3])] = 1;
  std::vector<std::string> sides = {g.bottom, g.right, g.top, g.left};
  std::vector<int> side_marker(4, -1);
  for (Index t = 0; t < m.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Index a = m.tri2vert[3 * t + k], b = m.tri2vert[3 * t + (k + 1) % 3];
      if (directed.count(key(b, a))) continue;
      const int ia = a % ni, ja = a / ni, ib = b % ni, jb = b / ni;
      int side;
      if (ja == 0 && jb == 0) side = 0;
      else if (ja == nj - 1 && jb == nj - 1) side = 2;
      else if (!g.periodic_s && ia == ni - 1 && ib == ni - 1) side = 1;
      else side = 3;
      if (side_marker[side] < 0) {
        side_marker[side] = static_cast<int>(m.marker_names.size());
        m.marker_names.push_back(sides[side]);
      }
      m.bedge2vert.insert(m.bedge2vert.end(), {a, b});
      m.bedge2marker.push_back(side_marker[side]);
    }
  return m;
}

Mesh2 square_mesh(int n, double jitter, bool random_diagonals, unsigned seed) {
  GridSpec g;
  g.ni = g.nj = n;
  g.jitter = jitter;
  g.random_diagonals = random_diagonals;
  g.seed = seed;
  return structured_mesh(g, [](double s, double t) { return Vec2(s, t); });
}

Mesh2 wedge_mesh(int ni, int nj, double angle_deg, double jitter, unsigned seed) {
  REBAY_CHECK((ni - 1) % 3 == 0, "wedge_mesh: ni - 1 must be divisible by 3");
  GridSpec g;
  g.ni = ni;
  g.nj = nj;
  g.jitter = jitter;
  g.random_diagonals = jitter > 0.0;
  g.seed = seed;
  g.bottom = "wall";
  g.right = "outflow";
  g.top = "top";
  g.left = "inflow";
  const double slope = std::tan(angle_deg * kPi / 180.0), height = 1.5;
  return structured_mesh(g, [=](double s, double t) {
    const double x = -0.5 + 1.5 * s;
    const double y_wall = x > 0.0 ? x * slope : 0.0;
    return Vec2(x, y_wall + t * (height - y_wall));
  });
}

Mesh2 cylinder_mesh(int n_theta, int nr, double r0, double r1, double jitter, unsigned seed) {
  GridSpec g;
  g.ni = n_theta;
  g.nj = nr;
  g.periodic_s = true;
  g.jitter = jitter;
  g.random_diagonals = jitter > 0.0;
  g.seed = seed;
  g.bottom = "wall";
  g.top = "farfield";
  const double ratio = r1 / r0;
  return structured_mesh(g, [=](double s, double t) {
    const double r = r0 * std::pow(ratio, t), a = 2.0 * kPi * s;
    return Vec2(r * std::cos(a), r * std::sin(a));
  });
}

Mesh2 bump_mesh(int ni, int nj, double jitter, unsigned seed) {
  REBAY_CHECK((ni - 1) % 3 == 0, "bump_mesh: ni - 1 must be divisible by 3");
  GridSpec g;
  g.ni = ni;
  g.nj = nj;
  g.jitter = jitter;
  g.random_diagonals = jitter > 0.0;
  g.seed = seed;
  g.right = "outflow";
  g.left = "inflow";
  const double radius = (0.25 + 0.01) / 0.2;  // arc through (0, 0), (0.5, 0.1), (1, 0)
  return structured_mesh(g, [=](double s, double t) {
    const double x = -1.0 + 3.0 * s;
    const double y_wall =
        x > 0.0 && x < 1.0 ? std::sqrt(radius * radius - (x - 0.5) * (x - 0.5)) - (radius - 0.1) : 0.0;
    return Vec2(x, y_wall + t * (1.0 - y_wall));
  });
}

double naca0012_half_thickness(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return 0.6 * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
                0.1036 * x * x * x * x);
}

Mesh2 naca0012_ogrid(int n_around, int n_normal, double radius) {
  REBAY_CHECK(n_around % 2 == 0 && n_around >= 16 && n_normal >= 3, "naca0012_ogrid: bad sizes");
  const int n = n_around, half = n / 2;
  // Surface points by arclength with the spacing g(x) = mid - (mid - le) e^(-x/0.04)
  // - (mid - te) e^(-(1-x)/0.08) (relative le 0.12, te 0.3, mid 1.25): fine at both ends.
  const int fine = 20000;
  std::vector<double> fx(fine + 1), fy(fine + 1), count(fine + 1, 0.0);
  for (int k = 0; k <= fine; ++k) {
    const double x = 0.5 * (1.0 - std::cos(kPi * k / fine));  // LE (k = 0) to TE
    fx[k] = x;
    fy[k] = naca0012_half_thickness(x);
  }
  auto spacing = [](double x) {
    return 1.25 - (1.25 - 0.12) * std::exp(-x / 0.04) - (1.25 - 0.3) * std::exp(-(1.0 - x) / 0.08);
  };
  for (int k = 1; k <= fine; ++k) {
    const double ds = std::hypot(fx[k] - fx[k - 1], fy[k] - fy[k - 1]);
    count[k] = count[k - 1] + ds / spacing(0.5 * (fx[k] + fx[k - 1]));
  }
  // Point m of a side (m = 0 at the LE, half at the TE).
  std::vector<Vec2> side(half + 1);
  for (int m = 0, k = 0; m <= half; ++m) {
    const double target = count[fine] * m / half;
    while (k < fine && count[k + 1] < target) ++k;
    const int k1 = std::min(k + 1, fine);
    const double t = count[k1] > count[k] ? std::clamp((target - count[k]) / (count[k1] - count[k]), 0.0, 1.0) : 0.0;
    side[m] = Vec2(fx[k] + t * (fx[k1] - fx[k]), fy[k] + t * (fy[k1] - fy[k]));
  }
  side[0] = Vec2(0.0, 0.0);
  side[half] = Vec2(1.0, 0.0);
  // Around: i = 0 at the TE, along the lower surface to the LE (i = half), back on the upper.
  std::vector<Vec2> layer(n);
  for (int i = 0; i <= half; ++i) layer[i] = Vec2(side[half - i].x(), -side[half - i].y());
  for (int i = half + 1; i < n; ++i) layer[i] = side[i - half];

  // Per point: first height 0.6 of the local surface spacing, geometric growth to `radius`.
  const int layers = n_normal - 1;
  std::vector<double> h(n), ratio(n);
  for (int i = 0; i < n; ++i) {
    const double local = 0.5 * ((layer[(i + 1) % n] - layer[i]).norm() + (layer[i] - layer[(i + n - 1) % n]).norm());
    h[i] = 0.6 * local;
    double lo = 1.0 + 1e-9, hi = 3.0;
    for (int it = 0; it < 200; ++it) {
      const double r = 0.5 * (lo + hi);
      (h[i] * (std::pow(r, layers) - 1.0) / (r - 1.0) > radius ? hi : lo) = r;
    }
    ratio[i] = 0.5 * (lo + hi);
  }

  // Ray directions: the surface normals, smoothed along the surface (this spreads the trailing-
  // edge fan over a few points), bending towards the radial direction far out. Outward normals of a
  // convex curve diverge, so the rays do not cross.
  const Vec2 centre(0.5, 0.0);
  std::vector<Vec2> normal(n);
  for (int i = 0; i < n; ++i) {
    const Vec2 d = layer[(i + 1) % n] - layer[(i + n - 1) % n];
    normal[i] = Vec2(d.y(), -d.x()).normalized();
  }
  double outward = 0.0;
  for (int i = 0; i < n; ++i) outward += normal[i].dot(layer[i] - centre);
  if (outward < 0.0)
    for (auto& v : normal) v = -v;
  for (int pass = 0; pass < 3 * n / 64; ++pass) {
    std::vector<Vec2> sm(n);
    for (int i = 0; i < n; ++i)
      sm[i] = (normal[(i + n - 1) % n] + 2.0 * normal[i] + normal[(i + 1) % n]).normalized();
    normal.swap(sm);
  }
  std::vector<Vec2> all(static_cast<std::size_t>(n) * n_normal);
  std::copy(layer.begin(), layer.end(), all.begin());
  for (int k = 1; k < n_normal; ++k) {
    const double w = std::pow(static_cast<double>(k) / layers, 2.0);
    for (int i = 0; i < n; ++i) {
      const Vec2 radial = (layer[i] - centre).normalized();
      layer[i] += h[i] * ((1.0 - w) * normal[i] + w * radial).normalized();
      h[i] *= ratio[i];
    }
    std::copy(layer.begin(), layer.end(), all.begin() + static_cast<std::ptrdiff_t>(k) * n);
  }
  GridSpec g;
  g.ni = n;
  g.nj = n_normal;
  g.periodic_s = true;
  g.bottom = "airfoil";
  g.top = "farfield";
  return structured_mesh(g, [&](double s, double t) {
    const int i = static_cast<int>(std::lround(s * n)) % n;
    const int k = static_cast<int>(std::lround(t * (n_normal - 1)));
    return all[static_cast<std::size_t>(k) * n + i];
  });
}

Mesh2 naca0012_rebay_mesh(double h0, double growth, double hmax) {
  Domain d;
  d.loops.push_back(make_circle("farfield", Vec2(0.5, 0.0), 50.0));
  d.loops.push_back(make_naca4("airfoil", "0012", 1.0, Vec2(0.0, 0.0), 0.0));
  ParamTable size("size");
  size.set("type", "distance")
      .set("boundaries", std::vector<std::string>{"airfoil"})
      .set("h0", h0)
      .set("growth", growth)
      .set("hmax", hmax);
  return mesh_domain(d, size, ".", MesherOptions{}, 5e7).mesh2;
}

}  // namespace rebay::euler2d::testing
