// Local re-insertion (issue 6): adapting a mesh to a new size field keeps what fits, coarsens
// and refines where asked, and leaves a valid, conforming, constrained Delaunay mesh.
#include <gtest/gtest.h>

#include <cmath>

#include "adapt/local_adapt.hpp"
#include "mesh_checks.hpp"
#include "quality/quality.hpp"

namespace rebay {
namespace {

// h = h_fine inside a disc of radius r around c, h_coarse elsewhere, linear in between.
class BlobField final : public SizeField {
 public:
  BlobField(Vec2 c, double r, double fine, double coarse) : c_(c), r_(r), fine_(fine), coarse_(coarse) {}
  double size(const Vec2& x) const override {
    const double d = (x - c_).norm();
    const double w = std::clamp((d - r_) / r_, 0.0, 1.0);
    return fine_ + w * (coarse_ - fine_);
  }
  std::string name() const override { return "blob"; }

 private:
  Vec2 c_;
  double r_, fine_, coarse_;
};

PlanarMesh ellipse_mesh(const SizeField& size) {
  Domain d;
  d.loops.push_back(make_ellipse("ellipse", Vec2(0, 0), 2.0, 1.0));
  d.loops.push_back(make_circle("hole", Vec2(1.0, 0.0), 0.25));
  return generate_mesh(d, size, MesherOptions{});
}

TEST(LocalAdapt, SameSizeKeepsAlmostEverything) {
  const UniformSizeField h(0.05);
  PlanarMesh mesh = ellipse_mesh(h);
  const AdaptStats s = adapt_mesh(mesh, h, AdaptOptions{});
  testing::expect_valid_conforming(mesh);
  EXPECT_GE(s.kept_fraction, 0.95);
  EXPECT_LE(s.removed, mesh.tri.num_vertices() / 50);
}

TEST(LocalAdapt, RefinesLocallyAndKeepsTheRest) {
  const UniformSizeField h(0.05);
  PlanarMesh mesh = ellipse_mesh(h);
  const Index triangles_before = to_mesh2(mesh).num_triangles();
  const BlobField target(Vec2(-1.0, 0.2), 0.3, 0.0125, 0.05);
  std::vector<std::uint8_t> status;
  const AdaptStats s = adapt_mesh(mesh, target, AdaptOptions{}, &status);
  testing::expect_valid_conforming(mesh);
  EXPECT_GT(s.inserted, 500);
  const Mesh2 m = to_mesh2(mesh);
  // kept_fraction is over the new mesh; at least 70% of the old triangles carried over unchanged.
  EXPECT_GE(s.kept_fraction * m.num_triangles(), 0.70 * triangles_before);
  const QualityReport q = measure_quality(m, &target);
  EXPECT_GE(q.fraction_sigma_095, 0.85);
  EXPECT_GE(q.edge_ratio_within, 0.90);
  // New vertices are near the blob.
  for (Index v = 0; v < mesh.tri.num_vertices(); ++v)
    if (status[v] == 1 && !mesh.vert_on_boundary[v]) {
      EXPECT_LT((mesh.tri.points[v] - Vec2(-1.0, 0.2)).norm(), 1.0);
    }
}

// The blob field with every size scaled by 1 + amplitude * sin(3x) cos(2y).
class Perturbed final : public SizeField {
 public:
  Perturbed(const SizeField& base, double amplitude) : base_(base), amplitude_(amplitude) {}
  double size(const Vec2& x) const override {
    return base_.size(x) * (1.0 + amplitude_ * std::sin(3.0 * x.x()) * std::cos(2.0 * x.y()));
  }
  std::string name() const override { return "perturbed"; }

 private:
  const SizeField& base_;
  double amplitude_;
};

TEST(LocalAdapt, AChangeOfLessThanTenPercentOverMostOfTheDomainKeepsSeventyPercent) {
  // Issue 6, locality: two late cycles in which the refined blob drifts (the target changes by far
  // more than 10% there) and the rest changes by up to 8%. At least 70% of the new mesh's triangles
  // are old ones carried over unchanged (the same three vertices at the same positions), and the
  // mesh stays valid and well shaped.
  const BlobField first(Vec2(-1.0, 0.2), 0.3, 0.015, 0.06);
  PlanarMesh mesh = ellipse_mesh(first);
  const SizeField* previous = &first;
  const BlobField second(Vec2(-0.9, 0.2), 0.3, 0.015, 0.06), third(Vec2(-0.85, 0.2), 0.3, 0.015, 0.06);
  const Perturbed targets[2] = {Perturbed(second, 0.08), Perturbed(third, -0.08)};
  for (const Perturbed& target : targets) {
    std::size_t within = 0, live = 0;
    for (Index v = 0; v < mesh.tri.num_vertices(); ++v) {
      if (mesh.tri.vert2tri.size() == mesh.tri.points.size() && mesh.tri.vert2tri[v] == kNone) continue;
      const Vec2& x = mesh.tri.points[v];
      ++live;
      within += std::fabs(target.size(x) / previous->size(x) - 1.0) < 0.1 ? 1u : 0u;
    }
    ASSERT_GT(static_cast<double>(within), 0.6 * static_cast<double>(live));  // the premise holds
    ASSERT_LT(static_cast<double>(within), 0.9 * static_cast<double>(live));  // and the blob moved
    const AdaptStats s = adapt_mesh(mesh, target, AdaptOptions{});
    testing::expect_valid_conforming(mesh);
    EXPECT_GT(s.inserted + s.removed, 50);  // something changed
    EXPECT_GE(s.kept_fraction, 0.70);
    const QualityReport q = measure_quality(to_mesh2(mesh), &target);
    EXPECT_GE(q.edge_ratio_within, 0.85);
    EXPECT_GT(q.min_angle_deg, 15.0);
    previous = &target;
  }
}

TEST(LocalAdapt, CoarsensWhereTheMeshIsTooFine) {
  const UniformSizeField fine(0.025);
  PlanarMesh mesh = ellipse_mesh(fine);
  const Index before = to_mesh2(mesh).num_points();
  const UniformSizeField coarse(0.08);
  const AdaptStats s = adapt_mesh(mesh, coarse, AdaptOptions{});
  testing::expect_valid_conforming(mesh);
  EXPECT_GT(s.removed, before / 3);
  const Mesh2 m = to_mesh2(mesh);
  EXPECT_LT(m.num_points(), before / 2);
  const QualityReport q = measure_quality(m, &coarse);
  EXPECT_GT(q.min_angle_deg, 15.0);
}

TEST(LocalAdapt, SplitsBoundaryEdgesOnTheirCurve) {
  const UniformSizeField coarse(0.2);
  PlanarMesh mesh = ellipse_mesh(coarse);
  const std::size_t edges_before = mesh.boundary.edges.size();
  const UniformSizeField fine(0.05);
  const AdaptStats s = adapt_mesh(mesh, fine, AdaptOptions{});
  testing::expect_valid_conforming(mesh);
  EXPECT_GT(s.boundary_splits, 0);
  EXPECT_GE(mesh.boundary.edges.size(), 3 * edges_before);
  for (const BoundaryEdge& e : mesh.boundary.edges) {
    const Vec2& p = mesh.tri.points[e.a];
    if (mesh.boundary.piece2loop[e.piece] == 0) {
      EXPECT_NEAR(p.x() * p.x() / 4.0 + p.y() * p.y(), 1.0, 1e-12);
    }
  }
}

TEST(LocalAdapt, RemovesBoundaryVerticesAlongTheirCurve) {
  // The hole's boundary made at h = 0.02, adapted to h = 0.08: vertices on the hole's circle are
  // removed (the convex outer ellipse lies on the hull, whose vertices stay); every remaining boundary
  // vertex is still on its curve and the mesh stays valid and conforming.
  const UniformSizeField fine(0.02);
  PlanarMesh mesh = ellipse_mesh(fine);
  auto hole_edges = [](const PlanarMesh& m) {
    std::size_t n = 0;
    for (const BoundaryEdge& e : m.boundary.edges) n += m.boundary.piece2loop[e.piece] == 1 ? 1u : 0u;
    return n;
  };
  const std::size_t before = hole_edges(mesh);
  const UniformSizeField coarse(0.08);
  std::vector<std::uint8_t> status;
  const AdaptStats s = adapt_mesh(mesh, coarse, AdaptOptions{}, &status);
  testing::expect_valid_conforming(mesh);
  EXPECT_GT(s.boundary_removed, static_cast<std::int64_t>(before / 3));
  EXPECT_LT(hole_edges(mesh), before / 2);
  EXPECT_GE(hole_edges(mesh), 12u);
  for (const BoundaryEdge& e : mesh.boundary.edges) {
    const Vec2& p = mesh.tri.points[e.a];
    if (mesh.boundary.piece2loop[e.piece] == 1) {
      EXPECT_NEAR((p - Vec2(1.0, 0.0)).norm(), 0.25, 1e-12);
      EXPECT_NE(status[e.a], 2);
    }
    EXPECT_LE((mesh.tri.points[e.b] - p).norm(), 1.5 * 0.08);  // no merged edge asks for a split
  }
  // Turned off, the hole keeps its boundary.
  PlanarMesh again = ellipse_mesh(fine);
  AdaptOptions off;
  off.coarsen_boundary = false;
  EXPECT_EQ(adapt_mesh(again, coarse, off).boundary_removed, 0);
  EXPECT_EQ(hole_edges(again), before);
}

}  // namespace
}  // namespace rebay
