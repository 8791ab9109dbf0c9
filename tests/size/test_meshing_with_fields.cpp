// A domain meshed from size fields of this folder's providers through the meshing pipeline: a .vdb
// grid written by write_distance_size_vdb (what `rebay vdb` writes) and a background mesh. The mesh
// must follow the size: edge length / h near 1 and small near the wall, large far from it.
#include <filesystem>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "mesh/domain.hpp"
#include "openvdb/vdb_size_writer.hpp"
#include "pipeline/mesh_case.hpp"
#include "test_scratch.hpp"

namespace rebay {
namespace {

Domain test_domain() {
  Domain d;
  d.loops.push_back(make_rectangle("box", Vec2(-2, -2), Vec2(2, 2), {"farfield"}));
  d.loops.push_back(make_circle("wall", Vec2(0, 0), 0.3));
  return d;
}

// Mean edge length over the triangles whose centroid lies within [r0, r1] of the origin.
double mean_edge(const Mesh2& m, double r0, double r1) {
  double sum = 0;
  long n = 0;
  for (Index t = 0; t < m.num_triangles(); ++t) {
    const Vec2& a = m.points[m.tri2vert[3 * t]];
    const Vec2& b = m.points[m.tri2vert[3 * t + 1]];
    const Vec2& c = m.points[m.tri2vert[3 * t + 2]];
    const double r = ((a + b + c) / 3).norm();
    if (r < r0 || r > r1) continue;
    sum += (a - b).norm() + (b - c).norm() + (c - a).norm();
    n += 3;
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

TEST(MeshingWithFields, VdbGridWrittenFromTheGeometry) {
  const auto dir = testing::scratch_path("vdb_mesh");
  std::filesystem::create_directories(dir);
  const Domain domain = test_domain();
  const SizeFieldContext context = size_context(domain, dir);
  const std::vector<std::string> wall = {"wall"};
  const DistanceSizeLaw law{0.02, 0.25, 0.25, 0.0};
  VdbSizeGridOptions options;
  options.voxel_size = 0.01;
  write_distance_size_vdb(dir / "size.vdb", context.boundaries, wall, law, options);

  ParamTable size("size");
  size.set("type", "openvdb").set("file", "size.vdb");
  MesherOptions mesher;
  const MeshedDomain meshed = mesh_domain(domain, size, dir, mesher, 5e7);
  const Mesh2& m = meshed.mesh2;
  EXPECT_GT(m.num_triangles(), 1000);
  EXPECT_GT(meshed.quality.edge_ratio_within, 0.85);
  EXPECT_NEAR(meshed.quality.edge_ratio_mean, 1.0, 0.15);
  const double near = mean_edge(m, 0.3, 0.35), far = mean_edge(m, 1.6, 1.9);
  EXPECT_NEAR(near, 0.02 + 0.25 * 0.025, 0.01) << near;
  EXPECT_NEAR(far, 0.25, 0.05) << far;
  std::filesystem::remove_all(dir);
}

TEST(MeshingWithFields, BackgroundMeshAndMaxCellsRefusal) {
  const Domain domain = test_domain();
  ParamTable size("size");
  // h = 0.05 + 0.05 (x + 2): a linear field, reproduced by the background mesh of its corners.
  size.set("type", "background_mesh")
      .set("points", std::vector<double>{-2, -2, 0.05, 2, -2, 0.25, 2, 2, 0.25, -2, 2, 0.05});
  const MeshedDomain meshed = mesh_domain(domain, size, {}, MesherOptions{}, 5e7);
  EXPECT_GT(meshed.quality.edge_ratio_within, 0.85);
  EXPECT_NEAR(meshed.quality.edge_ratio_mean, 1.0, 0.15);
  EXPECT_THROW(mesh_domain(domain, size, {}, MesherOptions{}, 100.0), Error);
}

}  // namespace
}  // namespace rebay
