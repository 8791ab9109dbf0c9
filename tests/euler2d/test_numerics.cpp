// Flux consistency, free-stream preservation and discrete conservation of the Euler operator.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "euler2d/boundary_conditions.hpp"
#include "euler2d/dual_mesh.hpp"
#include "euler2d/euler_solver.hpp"
#include "euler2d/numerical_flux.hpp"
#include "test_meshes.hpp"

namespace rebay::euler2d {
namespace {

using testing::square_mesh;

State random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return State(0.5 + u(rng), 2.0 * u(rng) - 1.0, 2.0 * u(rng) - 1.0, 0.3 + u(rng));
}

TEST(EulerFlux, ConsistentWithThePhysicalFlux) {
  std::mt19937 rng(7);
  const FluxParams params{1.4, 0.1};
  for (int k = 0; k < 200; ++k) {
    const State w = random_state(rng);
    const double a = 6.283185307179586 * k / 200.0;
    const Vec2 n = (0.2 + 0.01 * k) * Vec2(std::cos(a), std::sin(a));
    const State exact = physical_flux(w, n, params.gamma);
    for (FluxScheme s : {FluxScheme::roe, FluxScheme::hllc, FluxScheme::rusanov}) {
      const State f = numerical_flux(s, w, w, n, params);
      EXPECT_LE((f - exact).norm(), 1e-13 * (1.0 + exact.norm())) << to_string(s) << " case " << k;
    }
  }
}

TEST(EulerFlux, AntisymmetricAndUpwindForSupersonicStates) {
  std::mt19937 rng(11);
  const FluxParams params{1.4, 0.1};
  for (int k = 0; k < 100; ++k) {
    const State wl = random_state(rng), wr = random_state(rng);
    const Vec2 n(0.3, -0.7);
    for (FluxScheme s : {FluxScheme::roe, FluxScheme::hllc, FluxScheme::rusanov}) {
      // F(wl, wr, n) = -F(wr, wl, -n): the same flux seen from the other cell.
      const State f = numerical_flux(s, wl, wr, n, params), g = numerical_flux(s, wr, wl, -n, params);
      EXPECT_LE((f + g).norm(), 1e-12 * (1.0 + f.norm())) << to_string(s);
    }
  }
  // Supersonic to the right: Roe and HLLC are fully upwind.
  const State wl(1.0, 3.0, 0.2, 0.7), wr(0.8, 2.9, 0.1, 0.6);
  const Vec2 n(1.0, 0.0);
  for (FluxScheme s : {FluxScheme::roe, FluxScheme::hllc})
    EXPECT_LE((numerical_flux(s, wl, wr, n, params) - physical_flux(wl, n, 1.4)).norm(), 1e-13);
}

TEST(EulerDualMesh, ClosedCellsAndExactAreas) {
  const Mesh2 mesh = square_mesh(17, 0.6, true, 3);
  const DualMesh d = build_dual_mesh(mesh);
  double area = 0.0;
  for (double a : d.dual_area) area += a;
  EXPECT_NEAR(area, 1.0, 1e-14);
  std::vector<Vec2> sum(d.num_vertices, Vec2::Zero());
  for (Index e = 0; e < d.num_edges(); ++e) {
    sum[d.edge2vert[2 * e]] += d.edge_normal[e];
    sum[d.edge2vert[2 * e + 1]] -= d.edge_normal[e];
  }
  for (Index f = 0; f < d.num_bfaces(); ++f) sum[d.bface2vert[f]] += d.bface_normal[f];
  for (const Vec2& s : sum) EXPECT_LE(s.norm(), 1e-15);
  EXPECT_EQ(d.num_edges(), 3 * 16 * 16 + 2 * 16);
}

TEST(EulerDualMesh, RejectsAClockwiseTriangleNamingIt) {
  Mesh2 mesh = square_mesh(5, 0.0, false, 1);
  std::swap(mesh.tri2vert[3 * 7 + 1], mesh.tri2vert[3 * 7 + 2]);
  try {
    build_dual_mesh(mesh);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 7"), std::string::npos) << e.what();
  }
}

TEST(EulerBoundary, VortexFarFieldKeepsEnthalpyAndEntropyAndDecays) {
  const double g = 1.4, mach = 0.8, alpha = 1.25;
  const State w_inf = free_stream_primitive(g, mach, alpha);
  const Vec2 centre(0.25, 0.0);
  EXPECT_LE((vortex_far_field_state(Vec2(30.0, 7.0), centre, 0.0, g, mach, alpha) - w_inf).norm(), 1e-15);
  auto enthalpy = [g](const State& w) { return g / (g - 1.0) * w[3] / w[0] + 0.5 * (w[1] * w[1] + w[2] * w[2]); };
  for (double r : {10.0, 20.0, 40.0}) {
    const State w = vortex_far_field_state(centre + Vec2(0.0, r), centre, 0.15, g, mach, alpha);
    EXPECT_NEAR(enthalpy(w), enthalpy(w_inf), 1e-14);
    EXPECT_NEAR(w[3] / std::pow(w[0], g), w_inf[3] / std::pow(w_inf[0], g), 1e-14);
    // Above the vortex (positive lift: clockwise circulation) the flow is faster, as 1/r.
    EXPECT_GT(w[1], w_inf[1]);
    const State w2 = vortex_far_field_state(centre + Vec2(0.0, 2.0 * r), centre, 0.15, g, mach, alpha);
    EXPECT_NEAR((w2[1] - w_inf[1]) / (w[1] - w_inf[1]), 0.5, 1e-3);
  }
}

// Free stream on a random irregular mesh, every boundary a characteristic far field: the residual
// (second order, limited) is at round-off level.
TEST(EulerResidual, PreservesTheFreeStreamOnAnIrregularMesh) {
  const Mesh2 mesh = square_mesh(25, 0.8, true, 5);
  for (FluxScheme s : {FluxScheme::roe, FluxScheme::hllc, FluxScheme::rusanov}) {
    EulerOptions o;
    o.mach = 0.7;
    o.alpha_deg = 17.0;
    o.flux = s;
    o.far_field_vortex = true;  // no wall, no lift: still the free stream
    EulerSolver solver(o, {{"bottom", BcKind::far_field},
                           {"right", BcKind::far_field},
                           {"top", BcKind::far_field},
                           {"left", BcKind::far_field}});
    solver.setup(mesh);
    solver.initialise_free_stream();
    for (int order : {1, 2}) {
      const std::vector<State> r = solver.residual(order);
      double worst = 0.0;
      for (const State& x : r) worst = std::max(worst, x.cwiseAbs().maxCoeff());
      EXPECT_LE(worst, 1e-15) << to_string(s) << " order " << order;
    }
    // And it stays there under iteration.
    solver.iterate();
    solver.iterate();
    double drift = 0.0;
    const State w_inf = free_stream_primitive(o.gamma, o.mach, o.alpha_deg);
    for (const State& w : solver.primitive()) drift = std::max(drift, (w - w_inf).cwiseAbs().maxCoeff());
    EXPECT_LE(drift, 1e-13) << to_string(s);
  }
}

// In a closed box with slip walls, the interior fluxes telescope: the sum of all residuals is the sum
// of the wall fluxes, so the mass and energy residuals sum to zero and momentum to sum p n.
TEST(EulerResidual, ConservesOnAClosedWallBoundedDomain) {
  const Mesh2 mesh = square_mesh(21, 0.7, true, 9);
  std::mt19937 rng(13);
  std::vector<State> w(mesh.points.size());
  for (auto& x : w) x = random_state(rng);
  for (FluxScheme s : {FluxScheme::roe, FluxScheme::hllc, FluxScheme::rusanov}) {
    EulerOptions o;
    o.flux = s;
    EulerSolver solver(o, {{"bottom", BcKind::slip_wall},
                           {"right", BcKind::slip_wall},
                           {"top", BcKind::symmetry},
                           {"left", BcKind::slip_wall}});
    solver.setup(mesh);
    solver.initialise(w);
    const DualMesh& d = solver.dual();
    Vec2 wall = Vec2::Zero();
    for (Index f = 0; f < d.num_bfaces(); ++f) wall += w[d.bface2vert[f]][3] * d.bface_normal[f];
    for (int order : {1, 2}) {
      const std::vector<State> r = solver.residual(order);
      State total = State::Zero(), scale = State::Zero();
      for (const State& x : r) {
        total += x;
        scale += x.cwiseAbs();
      }
      EXPECT_LE(std::fabs(total[0]), 1e-14 * scale[0]) << to_string(s) << " order " << order;
      EXPECT_LE(std::fabs(total[3]), 1e-14 * scale[3]) << to_string(s) << " order " << order;
      EXPECT_LE(std::fabs(total[1] - wall.x()), 1e-14 * scale[1]);
      EXPECT_LE(std::fabs(total[2] - wall.y()), 1e-14 * scale[2]);
      EXPECT_GT(scale[0], 1.0);  // the test state is far from uniform
    }
  }
}

}  // namespace
}  // namespace rebay::euler2d
