// The mesher stops with a clear error instead of looping: a size field that gives h <= 0 or a
// non-finite h inside the domain, and a circumradius that never lets a triangle be accepted (the
// runaway guard, rebay/mesher.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "mesh/boundary_mesh.hpp"
#include "mesh/domain.hpp"
#include "rebay/mesher.hpp"
#include "size/size_field.hpp"

namespace rebay {
namespace {

Domain unit_disc() {
  Domain d;
  d.loops.push_back(make_ellipse("disc", Vec2(0, 0), 1.0, 1.0));
  d.loops[0].pieces[0].marker = "wall";
  return d;
}

// h = 0.1 except in a small disc in the middle (away from the boundary), where it is `inner`.
class BadInside final : public SizeField {
 public:
  explicit BadInside(double inner) : inner_(inner) {}
  double size(const Vec2& x) const override { return x.norm() < 0.3 ? inner_ : 0.1; }
  std::string name() const override { return "bad_inside"; }

 private:
  double inner_;
};

std::string error_of(const Domain& domain, const SizeField& size, const MesherOptions& options) {
  try {
    generate_mesh(domain, size, options);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(MesherGuards, SizeFieldsThatAreNotPositiveAndFiniteAreRefused) {
  for (const double inner : {std::numeric_limits<double>::quiet_NaN(), 0.0, -0.1,
                             std::numeric_limits<double>::infinity()}) {
    for (const MeshMethod method : {MeshMethod::kVoronoiSegment, MeshMethod::kVoronoiVertex}) {
      MesherOptions options;
      options.method = method;
      const std::string message = error_of(unit_disc(), BadInside(inner), options);
      EXPECT_NE(message.find("size field 'bad_inside' gives h = "), std::string::npos) << inner << ": " << message;
      EXPECT_NE(message.find("h must be positive and finite"), std::string::npos) << message;
    }
  }
}

// A circumradius ten thousand times too large: no new triangle is ever accepted, so without the
// guard method 2 would insert points until the coordinates run out of precision.
double huge_circumradius(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double ab = (b - a).norm(), bc = (c - b).norm(), ca = (a - c).norm();
  return 1e4 * std::max({ab, bc, ca});
}
double nan_circumradius(const Vec2&, const Vec2&, const Vec2&) { return std::numeric_limits<double>::quiet_NaN(); }

TEST(MesherGuards, AWrongCircumradiusStopsWithAnErrorInsteadOfLooping) {
  const UniformSizeField size(0.1);
  MesherOptions options;
  options.testing_circumradius = huge_circumradius;
  const std::string message = error_of(unit_disc(), size, options);
  EXPECT_NE(message.find("the mesher has inserted "), std::string::npos) << message;
  EXPECT_NE(message.find("size field 'uniform' asks for about"), std::string::npos) << message;

  // Exact keys (the heap) as well as quantised ones (the bucket queue).
  options.front_key_levels = 0;
  EXPECT_NE(error_of(unit_disc(), size, options).find("the mesher has inserted "), std::string::npos);

  // A NaN circumradius is refused by the front.
  options.front_key_levels = 256;
  options.testing_circumradius = nan_circumradius;
  EXPECT_NE(error_of(unit_disc(), size, options).find("not finite"), std::string::npos);
}

TEST(MesherGuards, TheGuardLeavesCorrectRunsAlone) {
  // The same disc with the real circumradius meshes, uniform and strongly graded (a 50:1 field
  // that the boundary triangulation undersamples: the estimate is recomputed, not the run stopped).
  const UniformSizeField uniform(0.02);
  const PlanarMesh a = generate_mesh(unit_disc(), uniform, MesherOptions{});
  EXPECT_GT(a.tri.num_real_triangles(), 10000);
  class Spot final : public SizeField {
   public:
    double size(const Vec2& x) const override { return (x - Vec2(0.2, 0.1)).norm() < 0.1 ? 0.002 : 0.1; }
    std::string name() const override { return "spot"; }
  } spot;
  MesherStats stats;
  const PlanarMesh b = generate_mesh(unit_disc(), spot, MesherOptions{}, &stats);
  EXPECT_GT(b.tri.num_real_triangles(), 15000);
  EXPECT_GE(stats.guard_recounts, 1);  // the boundary triangulation's estimate was far too low
}

}  // namespace
}  // namespace rebay
