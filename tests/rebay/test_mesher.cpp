// The Rebay mesher (issue 3): the paper's cases and Table I, boundary conformity, small angles,
// both boundary protections, size conformity, and bad geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "config/case_config.hpp"
#include "core/error.hpp"
#include "mesh_checks.hpp"
#include "pipeline/mesh_case.hpp"
#include "io/poly_reader.hpp"
#include "io/selig_reader.hpp"
#include "quality/quality.hpp"
#include "rebay/voronoi_point.hpp"

namespace rebay {
namespace {

const std::filesystem::path kCases = std::filesystem::path(REBAY_SOURCE_DIR) / "cases";

MeshedDomain mesh_case(const std::string& name, const MesherOptions* override_options = nullptr) {
  const CaseConfig config = load_case(kCases / name);
  return mesh_domain(config.domain, config.size, config.directory,
                     override_options ? *override_options : config.mesher, 5e7);
}

long below(const QualityReport& q, double sigma) {
  long n = 0;
  for (int b = 0; b < QualityReport::kBins; ++b)
    if (QualityReport::bin_upper(b) <= sigma + 1e-12) n += q.sigma_histogram[b];
  return n;
}

TEST(Mesher, EllipseUniformMeetsTheQualityTarget) {
  const MeshedDomain m = mesh_case("ellipse_uniform");
  testing::expect_valid_conforming(m.mesh);
  EXPECT_GE(m.quality.fraction_sigma_095, 0.99);
  EXPECT_GE(m.quality.edge_ratio_within, 0.90);  // size conformity on a uniform case
  EXPECT_NEAR(m.quality.edge_ratio_mean, 1.0, 0.05);
  EXPECT_GT(m.quality.min_angle_deg, 30.0);
}

// Method 2's front by regions (MesherOptions::front_region_triangles): 16 regions of some 2300
// triangles each (smaller than the default's, so more triangles lie near a region border) and one
// region (the plain order) both meet the ellipse_uniform targets. (64 regions of 570 triangles
// measured 98.9%: regions must not be tiny, docs/benchmarks.md.)
TEST(Mesher, FrontRegionsKeepTheUniformEllipseTargets) {
  const CaseConfig config = load_case(kCases / "ellipse_uniform");
  for (int per_region : {0, 4096}) {
    MesherOptions options = config.mesher;
    options.front_region_triangles = per_region;
    const MeshedDomain m = mesh_domain(config.domain, config.size, config.directory, options, 5e7);
    testing::expect_valid_conforming(m.mesh);
    EXPECT_GE(m.quality.fraction_sigma_095, 0.99) << per_region;
    EXPECT_GE(m.quality.edge_ratio_within, 0.90) << per_region;
    EXPECT_GT(m.quality.min_angle_deg, 30.0) << per_region;
  }
}

// Table I: on the clustered ellipse, method 2 with smoothing puts at least 93% of triangles at
// sigma >= 0.95 and none below 0.5 (the paper: 76.7%), and method 2 beats method 1, with and
// without smoothing.
TEST(Mesher, TableOneOnTheClusteredEllipse) {
  const CaseConfig config = load_case(kCases / "ellipse_clustered");
  double fraction[2][2];
  for (int method = 1; method <= 2; ++method) {
    for (int smooth = 0; smooth <= 1; ++smooth) {
      MesherOptions o = config.mesher;
      o.method = method == 1 ? MeshMethod::kVoronoiVertex : MeshMethod::kVoronoiSegment;
      o.smoothing_passes = smooth ? 3 : 0;
      const MeshedDomain m = mesh_domain(config.domain, config.size, config.directory, o, 5e7);
      testing::expect_valid_conforming(m.mesh);
      fraction[method - 1][smooth] = m.quality.fraction_sigma_095;
      if (method == 2 && smooth) {
        EXPECT_GE(m.quality.fraction_sigma_095, 0.93);
        EXPECT_EQ(below(m.quality, 0.5), 0);
        EXPECT_GE(m.quality.min_sigma, 0.5);
      }
    }
  }
  EXPECT_GT(fraction[1][0], fraction[0][0]);
  EXPECT_GT(fraction[1][1], fraction[0][1]);
}

TEST(Mesher, FiveCirclesMultiplyConnected) {
  const MeshedDomain m = mesh_case("five_circles");
  testing::expect_valid_conforming(m.mesh);
  EXPECT_GE(m.quality.fraction_sigma_095, 0.85);
  EXPECT_GT(m.quality.min_angle_deg, 30.0);
  EXPECT_EQ(m.mesh2.marker_names.size(), 2u);  // "outer" and "circles"
}

TEST(Mesher, MultiElementAirfoil) {
  const MeshedDomain m = mesh_case("multi_element_airfoil");
  testing::expect_valid_conforming(m.mesh);
  EXPECT_GE(m.quality.fraction_sigma_095, 0.80);
  EXPECT_GT(m.quality.min_angle_deg, 25.0);
  EXPECT_EQ(m.mesh2.marker_names.size(), 3u);
}

TEST(Mesher, PaperProtectionRuleAlsoGivesAValidMesh) {
  for (const char* name : {"ellipse_clustered", "five_circles"}) {
    const CaseConfig config = load_case(kCases / name);
    MesherOptions o = config.mesher;
    o.protection = BoundaryProtection::kDiscardPoint;
    const MeshedDomain m = mesh_domain(config.domain, config.size, config.directory, o, 5e7);
    testing::expect_valid_conforming(m.mesh);
    EXPECT_GE(m.quality.fraction_sigma_095, 0.85) << name;
  }
}

Mesh2 quick_mesh(const Domain& domain, double h, PlanarMesh* out = nullptr) {
  UniformSizeField size(h);
  PlanarMesh mesh = generate_mesh(domain, size, MesherOptions{});
  if (out) *out = mesh;
  return to_mesh2(mesh);
}

TEST(Mesher, SmallInputAnglesTerminateConforming) {
  for (double degrees : {5.0, 2.0, 10.0}) {
    const double a = degrees * M_PI / 180.0;
    Domain d;
    d.loops.push_back(make_polygon("wedge", {Vec2(0, 0), Vec2(1, 0), Vec2(std::cos(a), std::sin(a))}, {"wall"}));
    PlanarMesh mesh;
    const Mesh2 m = quick_mesh(d, 0.05, &mesh);
    testing::expect_valid_conforming(mesh);
    EXPECT_GT(m.num_triangles(), 10);
  }
  // A thin slot: a rectangle with a narrow cut reaching into it.
  Domain slot;
  slot.loops.push_back(make_polygon("slotted",
                                    {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0.505, 1), Vec2(0.505, 0.2),
                                     Vec2(0.495, 0.2), Vec2(0.495, 1), Vec2(0, 1)},
                                    {"wall"}));
  PlanarMesh mesh;
  quick_mesh(slot, 0.05, &mesh);
  testing::expect_valid_conforming(mesh);
}

TEST(Mesher, BoundaryPointsStayOnTheirCurves) {
  Domain d;
  d.loops.push_back(make_circle("outer", Vec2(0, 0), 1.0));
  d.loops.push_back(make_circle("hole", Vec2(0.2, 0.1), 0.3));
  PlanarMesh mesh;
  quick_mesh(d, 0.05, &mesh);
  testing::expect_valid_conforming(mesh);
  for (const BoundaryEdge& e : mesh.boundary.edges) {
    const Vec2& p = mesh.tri.points[e.a];
    const double r = mesh.boundary.piece2loop[e.piece] == 0 ? p.norm() : (p - Vec2(0.2, 0.1)).norm();
    EXPECT_NEAR(r, mesh.boundary.piece2loop[e.piece] == 0 ? 1.0 : 0.3, 1e-12);
  }
}

TEST(Mesher, VoronoiSegmentPointGivesTheEquilateralTriangle) {
  // Section 6.2 check from NOTES.md: rho = 2p / sqrt(3) gives d = sqrt(3) p.
  const Vec2 p(0, 0), q(2, 0);
  const VoronoiPoint x = voronoi_segment_point(p, q, Vec2(1, 5), std::sqrt(26.0), Vec2(0, 1), 2.0 / std::sqrt(3.0));
  EXPECT_FALSE(x.at_voronoi_vertex);
  EXPECT_NEAR(x.x.x(), 1.0, 1e-12);
  EXPECT_NEAR(x.x.y(), std::sqrt(3.0), 1e-12);
  // A short Voronoi segment (q < p): the Voronoi vertex.
  const VoronoiPoint y = voronoi_segment_point(p, q, Vec2(1, 0.5), std::sqrt(1.25), Vec2(0, 1), 2.0);
  EXPECT_TRUE(y.at_voronoi_vertex);
  EXPECT_EQ(y.x, Vec2(1, 0.5));
}

void expect_geometry_error(const Domain& d, const std::string& fragment) {
  try {
    quick_mesh(d, 0.1);
    ADD_FAILURE() << "expected an error mentioning '" << fragment << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(MesherBadGeometry, ClearErrorsNamingTheCurves) {
  Domain bowtie;
  bowtie.loops.push_back(make_polygon("bowtie", {Vec2(0, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1)}, {"w"}));
  expect_geometry_error(bowtie, "curve 'bowtie' intersects or touches itself");

  Domain outside;
  outside.loops.push_back(make_rectangle("box", Vec2(0, 0), Vec2(1, 1), {"w"}));
  outside.loops.push_back(make_circle("far", Vec2(5, 5), 0.2));
  expect_geometry_error(outside, "hole 'far' lies outside the outer boundary 'box'");

  Domain overlap;
  overlap.loops.push_back(make_rectangle("box", Vec2(0, 0), Vec2(4, 4), {"w"}));
  overlap.loops.push_back(make_circle("a", Vec2(2, 2), 0.5));
  overlap.loops.push_back(make_circle("b", Vec2(2.6, 2), 0.5));
  expect_geometry_error(overlap, "curves 'a' and 'b' intersect");

  Domain nested;
  nested.loops.push_back(make_rectangle("box", Vec2(0, 0), Vec2(4, 4), {"w"}));
  nested.loops.push_back(make_circle("big", Vec2(2, 2), 1.0));
  nested.loops.push_back(make_circle("small", Vec2(2, 2), 0.3));
  expect_geometry_error(nested, "lies inside hole 'big'");

  Domain touching;
  touching.loops.push_back(make_rectangle("box", Vec2(0, 0), Vec2(4, 4), {"w"}));
  touching.loops.push_back(make_polygon("tri", {Vec2(0, 2), Vec2(1, 1), Vec2(1, 3)}, {"w"}));
  expect_geometry_error(touching, "'box' and 'tri' intersect or touch");

  EXPECT_THROW(make_polygon("two", {Vec2(0, 0), Vec2(1, 0)}, {"w"}), Error);
  EXPECT_THROW(make_polygon("dup", {Vec2(0, 0), Vec2(1, 0), Vec2(1, 0), Vec2(0, 1)}, {"w"}), Error);
  EXPECT_THROW(make_polygon("nan", {Vec2(0, 0), Vec2(NAN, 0), Vec2(0, 1)}, {"w"}), Error);
  EXPECT_THROW(make_polygon("inf", {Vec2(0, 0), Vec2(INFINITY, 0), Vec2(0, 1)}, {"w"}), Error);
}

}  // namespace
}  // namespace rebay

namespace rebay {
namespace {

TEST(MesherGeometry, SeligAirfoilInAFarField) {
  const SeligAirfoil foil = read_selig_file(std::filesystem::path(REBAY_SOURCE_DIR) / "tests/rebay/data/naca0012.dat");
  EXPECT_EQ(foil.points.size(), 81u);
  Domain d;
  d.loops.push_back(make_circle("farfield", Vec2(0.5, 0), 5.0));
  d.loops.push_back(make_closed_curve("airfoil", foil.points));
  PlanarMesh mesh;
  ParamTable size("size");
  size.set("type", "distance").set("boundaries", std::vector<std::string>{"airfoil"}).set("h0", 0.01).set("growth", 0.2).set("hmax", 0.5);
  const MeshedDomain m = mesh_domain(d, size, REBAY_SOURCE_DIR, MesherOptions{}, 5e7);
  testing::expect_valid_conforming(m.mesh);
  EXPECT_GE(m.quality.fraction_sigma_095, 0.8);
  EXPECT_EQ(m.mesh2.marker_names, (std::vector<std::string>{"farfield", "airfoil"}));
}

TEST(MesherGeometry, PolyFileErrorsNameTheLine) {
  try {
    parse_poly("4 2 0 0\n1 0 0\n2 1 0\n3 1 x\n", "bad.poly");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.poly:4: y: 'x' is not a finite number"), std::string::npos) << e.what();
  }
  try {
    const PolyFile p = parse_poly("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n2 0\n0 0 1\n1 1 2\n", "open.poly");
    poly_to_domain(p, "open.poly");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("on 1 segments"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rebay
