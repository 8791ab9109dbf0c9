// The 3D pipeline: surfaces (OFF, icosphere, box faces by the 2D mesher), the boundary
// tetrahedralisation with recovery and classification, methods 1 and 2, sliver removal, and the three
// shipped cases through `rebay mesh`. Every mesh is checked by validate() and surface conformity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "tet/delaunay3.hpp"
#include "tet/quality3.hpp"
#include "tet/tet_domain.hpp"
#include "tet/tet_geometry.hpp"
#include "tet/tet_star.hpp"
#include "test_scratch.hpp"

namespace rebay {
namespace {

const std::filesystem::path kSource = REBAY_SOURCE_DIR;

double interior_volume(const Tetrahedralisation& tet) {
  double v = 0;
  for (Index t = 0; t < tet.num_tets(); ++t)
    if (tet.is_interior(t))
      v += tet_volume(tet.points[tet.vertex(t, 0)], tet.points[tet.vertex(t, 1)], tet.points[tet.vertex(t, 2)],
                      tet.points[tet.vertex(t, 3)]);
  return v;
}

void expect_valid(const VolumeMesh& vm) {
  EXPECT_EQ(validate(vm.tet), "");
  EXPECT_EQ(check_surface_conformity(vm), "");
}

TEST(Surface, IcosphereIsClosedAndRoundTripsThroughOff) {
  const SurfaceMesh s = make_icosphere(Vec3(1, 2, 3), 0.5, 4, "ball");
  EXPECT_EQ(s.num_points(), 10 * 16 + 2);
  EXPECT_EQ(s.num_triangles(), 20 * 16);
  EXPECT_NO_THROW(check_closed_surface(s, "icosphere"));
  EXPECT_GT(enclosed_volume6(s), 0);  // faces outwards
  EXPECT_NEAR(enclosed_volume6(s) / 6, 4.0 / 3.0 * M_PI * 0.125, 0.03);
  const std::filesystem::path file = testing::scratch_path("sphere", ".off");
  write_off(file, s);
  const SurfaceMesh r = read_off(file, "ball");
  EXPECT_EQ(r.points, s.points);
  EXPECT_EQ(r.tri2vert, s.tri2vert);
  std::filesystem::remove(file);
}

TEST(Surface, BadSurfacesAreRefusedWithAPlace) {
  SurfaceMesh s = make_icosphere(Vec3(0, 0, 0), 1, 2, "ball");
  SurfaceMesh open = s;
  open.tri2vert.resize(open.tri2vert.size() - 3);
  open.tri2marker.pop_back();
  EXPECT_THROW(check_closed_surface(open, "open"), Error);
  SurfaceMesh flipped_one = s;
  std::swap(flipped_one.tri2vert[0], flipped_one.tri2vert[1]);
  EXPECT_THROW(check_closed_surface(flipped_one, "flipped"), Error);
  const std::filesystem::path file = testing::scratch_path("bad", ".off");
  {
    std::ofstream out(file);
    out << "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 7\n";
  }
  try {
    read_off(file, "x");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ":"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

// h = h0 (1 + 3 (x + y + z)): 10:1 across the unit cube, as cases/cube_graded.
class LinearSizeField final : public SizeField {
 public:
  explicit LinearSizeField(double h0) : h0_(h0) {}
  double size(const Vec2& x) const override { return size3(Vec3(x.x(), x.y(), 0)); }
  double size3(const Vec3& x) const override { return h0_ * (1 + 3 * (x.x() + x.y() + x.z())); }
  std::string name() const override { return "linear"; }

 private:
  double h0_;
};

const std::array<std::string, 6> kMarkers{"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};

TEST(BoxSurface, FacesMatchAlongEdgesAndFaceOutwards) {
  for (double h0 : {0.05, 0.02}) {
    const LinearSizeField size(h0);
    const SurfaceMesh s = mesh_box_surface(Vec3(0, 0, 0), Vec3(1, 1, 1), size, MesherOptions{}, kMarkers);
    EXPECT_NO_THROW(check_closed_surface(s, "box"));  // matching edges: closed and consistently oriented
    EXPECT_NEAR(enclosed_volume6(s) / 6, 1.0, 1e-12);  // outwards, and covers every face exactly
    EXPECT_EQ(s.marker_names.size(), 6u);
    for (Index t = 0; t < s.num_triangles(); ++t) {
      // Each triangle lies in its face's plane exactly.
      const int m = s.tri2marker[t];
      const int axis = m / 2;
      const double level = m % 2 ? 1.0 : 0.0;
      for (int j = 0; j < 3; ++j) ASSERT_EQ(s.points[s.tri2vert[3 * t + j]][axis], level);
    }
  }
}

TEST(BoundaryTetrahedralisation, BoxAndHoleAreRecoveredAndClassified) {
  const UniformSizeField size(0.25);
  SurfaceMesh s = mesh_box_surface(Vec3(-1, -1, -1), Vec3(1, 1, 1), size, MesherOptions{}, kMarkers);
  SurfaceMesh ball = make_icosphere(Vec3(0.1, 0, 0), 0.5, 3, "ball");
  append_surface(s, ball, true);  // a hole faces into the hole
  const VolumeMesh vm = tetrahedralise_surface(s);
  expect_valid(vm);
  EXPECT_NEAR(interior_volume(vm.tet), 8.0 - enclosed_volume6(ball) / 6, 1e-9);
  // The hole the wrong way round is an error that says so.
  SurfaceMesh wrong = mesh_box_surface(Vec3(-1, -1, -1), Vec3(1, 1, 1), size, MesherOptions{}, kMarkers);
  append_surface(wrong, ball, false);
  EXPECT_THROW(tetrahedralise_surface(wrong), Error);
}

TEST(BoundaryTetrahedralisation, FlatFacesAreRecutByFlips) {
  // A square pyramid whose base (2 n points on two of its edges) is a fan of thin triangles from one
  // corner: not the Delaunay triangulation of the base, which the flips restore without new points.
  const int n = 10;
  SurfaceMesh s;
  s.marker_id("pyramid");
  std::vector<Index> loop;  // the base's boundary, counter-clockwise seen from above
  auto base_point = [&](double x, double y) {
    loop.push_back(s.num_points());
    s.points.emplace_back(x, y, 0.0);
  };
  // Points only on the two sides away from the fan's corner (0, 0), so that the fan is closed.
  base_point(0, 0);
  for (int i = 0; i < n; ++i) base_point(1, static_cast<double>(i) / n);
  for (int i = 0; i < n; ++i) base_point(1 - static_cast<double>(i) / n, 1);
  base_point(0, 1);
  const Index apex = s.num_points();
  s.points.emplace_back(0.5, 0.5, 0.8);
  auto tri = [&](Index a, Index b, Index c) {
    s.tri2vert.insert(s.tri2vert.end(), {a, b, c});
    s.tri2marker.push_back(0);
  };
  const int m = static_cast<int>(loop.size());
  for (int i = 0; i < m; ++i) tri(loop[i], loop[(i + 1) % m], apex);  // the sides, facing out
  for (int i = 1; i + 1 < m; ++i) tri(loop[0], loop[i + 1], loop[i]);  // the base fan, facing down
  ASSERT_NO_THROW(check_closed_surface(s, "pyramid"));
  const double volume = enclosed_volume6(s) / 6;
  ASSERT_NEAR(volume, 0.8 / 3, 1e-12);
  const VolumeMesh vm = tetrahedralise_surface(s);
  expect_valid(vm);
  EXPECT_EQ(vm.recovery_points, 0);
  EXPECT_NE(vm.surface.tri2vert, s.tri2vert);  // the base was re-cut
  EXPECT_EQ(vm.surface.num_triangles(), s.num_triangles());
  EXPECT_NEAR(interior_volume(vm.tet), volume, 1e-12);
  EXPECT_NEAR(enclosed_volume6(vm.surface), enclosed_volume6(s), 1e-12);
}

TEST(BoundaryTetrahedralisation, SchoenhardtPolyhedronNeedsSteinerPoints) {
  // The twisted triangular prism that has no tetrahedralisation without new points: recovery must
  // insert some (midpoints of missing edges) and the interior must be exactly the polyhedron.
  SurfaceMesh s;
  s.marker_id("schoenhardt");
  const double twist = M_PI / 6;
  for (int i = 0; i < 3; ++i) s.points.emplace_back(std::cos(2 * M_PI * i / 3), std::sin(2 * M_PI * i / 3), 0.0);
  for (int i = 0; i < 3; ++i)
    s.points.emplace_back(std::cos(2 * M_PI * i / 3 + twist), std::sin(2 * M_PI * i / 3 + twist), 1.0);
  auto tri = [&](Index a, Index b, Index c) {
    s.tri2vert.insert(s.tri2vert.end(), {a, b, c});
    s.tri2marker.push_back(0);
  };
  tri(0, 2, 1);
  tri(3, 4, 5);
  for (Index i = 0; i < 3; ++i) {
    const Index a = i, a1 = (i + 1) % 3, b = 3 + i, b1 = 3 + (i + 1) % 3;
    tri(a, a1, b1);  // the reflex diagonals
    tri(a, b1, b);
  }
  ASSERT_NO_THROW(check_closed_surface(s, "schoenhardt"));
  ASSERT_GT(enclosed_volume6(s), 0);
  const VolumeMesh vm = tetrahedralise_surface(s);
  expect_valid(vm);
  EXPECT_GT(vm.recovery_points, 0);
  EXPECT_NEAR(interior_volume(vm.tet), enclosed_volume6(s) / 6, 1e-12);
  EXPECT_LT(interior_volume(vm.tet), 1.2);  // well below its convex hull's 1.616
}

TetMeshOptions small_options(MeshMethod method) {
  TetMeshOptions o;
  o.volume.method = method;
  return o;
}

TEST(TetMesher, Method2OnTheGradedCube) {
  const LinearSizeField size(0.04);
  TetDomain domain;
  domain.box = BoxGeometry{Vec3(0, 0, 0), Vec3(1, 1, 1)};
  TetMeshOptions options = small_options(MeshMethod::kVoronoiSegment);
  options.remove_slivers = false;
  TetMeshResult r = mesh_tet_domain(domain, size, options);
  expect_valid(r.volume);
  EXPECT_NEAR(interior_volume(r.volume.tet), 1.0, 1e-12);
  EXPECT_GT(r.stats.inserted, 100);
  const TetQualityReport q = measure_tet_quality(r.mesh, &size);
  // The sizes follow the field: edges within [0.7, 1.4] h for most, and a 10:1 grading.
  EXPECT_GT(q.edge_ratio_within, 0.85);
  EXPECT_GT(q.mean_sigma, 0.75);
  EXPECT_GT(q.fraction_sigma_095, 0.05);
  // Sliver removal on the same mesh.
  const SliverStats ss = remove_slivers(r.volume, SliverOptions{});
  expect_valid(r.volume);
  EXPECT_NEAR(interior_volume(r.volume.tet), 1.0, 1e-12);
  EXPECT_LT(ss.min_dihedral_before, 15.0);
  EXPECT_GE(ss.min_dihedral_after, 15.0);
  EXPECT_DOUBLE_EQ(ss.min_dihedral_after, min_dihedral_deg(r.volume.tet));
}

TEST(TetMesher, Method1OnTheCube) {
  const UniformSizeField size(0.15);
  TetDomain domain;
  domain.box = BoxGeometry{Vec3(0, 0, 0), Vec3(1, 1, 1)};
  TetMeshResult r = mesh_tet_domain(domain, size, small_options(MeshMethod::kVoronoiVertex));
  expect_valid(r.volume);
  EXPECT_NEAR(interior_volume(r.volume.tet), 1.0, 1e-12);
  // Method 1's stopping rule: no interior tetrahedron's circumradius exceeds f by much.
  const TetQualityReport q = measure_tet_quality(r.mesh, &size);
  EXPECT_LT(q.edge_ratio_max, 2.5);
  EXPECT_GE(r.sliver_stats.min_dihedral_after, 15.0);
}

// Beyond 1e60 (or below an extent of 1e-60) the box is refused with a rescale message: before the
// check, a 1e80 cube came out with sigma 0 everywhere and a 1e-80 one with 0-degree dihedral angles.
// At 1e-50 and 1e50 the cube meshes as the unit cube does.
TEST(TetMesher, DomainsOutsideTheCoordinateRangeAreRefused) {
  for (double scale : {1e80, 1e-80}) {
    TetDomain domain;
    domain.box = BoxGeometry{Vec3(0, 0, 0), Vec3(scale, scale, scale)};
    try {
      mesh_tet_domain(domain, UniformSizeField(0.25 * scale), small_options(MeshMethod::kVoronoiSegment));
      ADD_FAILURE() << "scale " << scale << " was meshed";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("rescale the geometry"), std::string::npos) << e.what();
    }
  }
  for (double scale : {1e-50, 1e50}) {
    TetDomain domain;
    domain.box = BoxGeometry{Vec3(0, 0, 0), Vec3(scale, scale, scale)};
    const UniformSizeField size(0.25 * scale);
    TetMeshResult r = mesh_tet_domain(domain, size, small_options(MeshMethod::kVoronoiSegment));
    expect_valid(r.volume);
    EXPECT_NEAR(interior_volume(r.volume.tet), scale * scale * scale, 1e-12 * scale * scale * scale) << scale;
    EXPECT_GE(r.sliver_stats.min_dihedral_after, 15.0) << scale;
    EXPECT_GT(measure_tet_quality(r.mesh, &size).mean_sigma, 0.7) << scale;
  }
}

TEST(TetMesher, SphereInBoxKeepsTheHoleEmpty) {
  const SurfaceMesh sphere = read_off(kSource / "cases/sphere_in_box/sphere.off", "sphere");
  TetDomain domain;
  domain.box = BoxGeometry{Vec3(-1.5, -1.5, -1.5), Vec3(1.5, 1.5, 1.5)};
  domain.holes.push_back(sphere);
  const UniformSizeField size(0.25);
  TetMeshResult r = mesh_tet_domain(domain, size, small_options(MeshMethod::kVoronoiSegment));
  expect_valid(r.volume);
  EXPECT_NEAR(interior_volume(r.volume.tet), 27.0 - enclosed_volume6(sphere) / 6, 1e-9);
  for (Index t = 0; t < r.mesh.num_tets(); ++t) {
    Vec3 c = Vec3::Zero();
    for (int k = 0; k < 4; ++k) c += 0.25 * r.mesh.points[r.mesh.tet2vert[4 * t + k]];
    ASSERT_GT(c.norm(), 0.45);
  }
  // The boundary faces of the Mesh3 are the surface triangles with their markers.
  EXPECT_EQ(r.mesh.num_boundary_faces(), r.volume.surface.num_triangles());
  EXPECT_GE(r.sliver_stats.min_dihedral_after, 15.0);
}

TEST(TetMesher, ClosedSurfaceAsTheOuterBoundary) {
  // A ball given by its triangulated surface (turned inside out on purpose: it is reoriented).
  SurfaceMesh ball = make_icosphere(Vec3(0.2, -0.1, 0.3), 1.0, 6, "wall");
  SurfaceMesh inside_out;
  append_surface(inside_out, ball, true);
  TetDomain domain;
  domain.outer = inside_out;
  const UniformSizeField size(0.2);
  TetMeshResult r = mesh_tet_domain(domain, size, small_options(MeshMethod::kVoronoiSegment));
  expect_valid(r.volume);
  EXPECT_NEAR(interior_volume(r.volume.tet), enclosed_volume6(ball) / 6, 1e-9);
  EXPECT_GT(r.stats.inserted, 100);
  EXPECT_GE(r.sliver_stats.min_dihedral_after, 15.0);
}

// The shipped cases through the program, on a small setting where the case allows (--size).
std::string run_case(const std::string& name, const std::string& extra) {
  const std::filesystem::path out = testing::scratch_path("tet_" + name);
  const std::filesystem::path log = testing::scratch_path("tet_" + name, ".log");
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(REBAY_BINARY) + " mesh " + (kSource / "cases" / name).string() + " -o " +
                          out.string() + " " + extra + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;
  EXPECT_TRUE(std::filesystem::exists(out / "mesh.vtu"));
  std::ifstream in(out / "quality.json");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

double json_number(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return NAN;
  return std::stod(json.substr(at + key.size() + 4));
}

TEST(TetCases, TheThreeCasesMeshValidly) {
  // rebay mesh checks validate() and surface conformity itself and fails otherwise.
  for (const auto& [name, extra] : std::vector<std::pair<std::string, std::string>>{
           {"cube_uniform", "--size 0.12"}, {"cube_graded", ""}, {"sphere_in_box", "--size 0.2"}}) {
    const std::string json = run_case(name, extra);
    EXPECT_GT(json_number(json, "cells"), 1000) << name;
    EXPECT_GE(json_number(json, "min_dihedral_deg"), 15.0) << name;
    EXPECT_EQ(json_number(json, "dimension"), 3) << name;
  }
}

}  // namespace
}  // namespace rebay
