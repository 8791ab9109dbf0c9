#include <random>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "size/composition.hpp"
#include "size/distance.hpp"
#include "size/registry.hpp"
#include "size/register_size_fields.hpp"

namespace rebay {
namespace {

class Linear final : public SizeField {
 public:
  Linear(double a, double bx, double by) : a_(a), bx_(bx), by_(by) {}
  double size(const Vec2& x) const override { return a_ + bx_ * x.x() + by_ * x.y(); }
  std::string name() const override { return "linear"; }

 private:
  double a_, bx_, by_;
};

TEST(Composition, MinIsThePointwiseMinimum) {
  auto f = std::make_shared<Linear>(1.0, 0.5, 0.0);
  auto g = std::make_shared<Linear>(1.2, -0.3, 0.2);
  auto u = std::make_shared<UniformSizeField>(1.1);
  const MinSizeField m({f, g, u});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> c(-1.0, 1.0);
  std::vector<Vec2> xs;
  for (int i = 0; i < 1000; ++i) xs.emplace_back(c(rng), c(rng));
  std::vector<double> batch(xs.size());
  m.size_batch(xs, batch);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double expected = std::min({f->size(xs[i]), g->size(xs[i]), u->size(xs[i])});
    EXPECT_EQ(m.size(xs[i]), expected);
    EXPECT_EQ(batch[i], expected);
  }
}

TEST(Composition, ClampAndScale) {
  auto f = std::make_shared<Linear>(0.0, 1.0, 0.0);
  const ClampedSizeField c(f, 0.2, 0.7);
  EXPECT_EQ(c.size(Vec2(0.1, 0)), 0.2);
  EXPECT_EQ(c.size(Vec2(0.5, 0)), 0.5);
  EXPECT_EQ(c.size(Vec2(0.9, 0)), 0.7);
  const ScaledSizeField s(f, 0.5);
  EXPECT_EQ(s.size(Vec2(0.8, 0)), 0.4);
}

TEST(Composition, RegistryBuildsMinWithModifiers) {
  SizeFieldRegistry registry;
  register_builtin_size_fields(registry);
  ParamTable a, b;
  a.set("type", "uniform").set("h", 0.4);
  b.set("type", "formula").set("expr", "0.1 + x");
  ParamTable t("size");
  t.set("type", "min")
      .set("fields", std::vector<ParamTablePtr>{std::make_shared<const ParamTable>(a),
                                                std::make_shared<const ParamTable>(b)})
      .set("scale", 2.0)
      .set("hmin", 0.3)
      .set("hmax", 0.7);
  SizeFieldContext context;
  context.domain_box = Box2{Vec2(0, 0), Vec2(1, 1)};
  const SizeFieldPtr h = registry.create(t, context);
  for (double x : {0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 0.9}) {
    const double expected = std::clamp(2.0 * std::min(0.4, 0.1 + x), 0.3, 0.7);
    EXPECT_DOUBLE_EQ(h->size(Vec2(x, 0.5)), expected) << x;
  }
}

TEST(Registry, DescribeListsProvidersAndParameters) {
  SizeFieldRegistry registry;
  register_builtin_size_fields(registry);
  const std::string d = registry.describe();
  for (const char* word : {"uniform", "min", "distance", "background_mesh", "formula", "openvdb",
                           "plugin", "expr", "gradation", "hmax", "growth"})
    EXPECT_NE(d.find(word), std::string::npos) << word;
}

TEST(Registry, UnknownTypeAndKeyAreErrorsWithSuggestions) {
  SizeFieldRegistry registry;
  register_builtin_size_fields(registry);
  SizeFieldContext context;
  ParamTable t("size", {"case.toml", 20, 1});
  t.set("type", "unifrom", {"case.toml", 21, 8});
  try {
    registry.create(t, context);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("case.toml:21:8: size.type: unknown size-field type "
                                         "\"unifrom\"; did you mean \"uniform\"?"),
              std::string::npos)
        << e.what();
  }
  ParamTable u("size");
  u.set("type", "uniform").set("h", 1.0).set("hmaxx", 2.0, {"case.toml", 30, 1});
  try {
    registry.create(u, context);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("size.hmaxx: unknown key; did you mean 'hmax'?"),
              std::string::npos)
        << e.what();
  }
}

TEST(Registry, DuplicateProviderIsAnError) {
  SizeFieldRegistry registry;
  register_builtin_size_fields(registry);
  EXPECT_THROW(registry.add({"uniform", "again", {}, [](const ParamTable&, const SizeFieldContext&,
                                                        const SizeFieldRegistry&) -> SizeFieldPtr {
                               return nullptr;
                             }}),
               Error);
}

TEST(Distance, MatchesBruteForceAndTheLaw) {
  std::vector<BoundaryPolyline> curves(2);
  curves[0].marker = "wall";
  for (int i = 0; i < 64; ++i) {
    const double a = 2 * M_PI * i / 64;
    curves[0].points.emplace_back(0.5 * std::cos(a), 0.2 * std::sin(a));
  }
  curves[1].marker = "far";
  curves[1].points = {Vec2(-5, -5), Vec2(5, -5), Vec2(5, 5), Vec2(-5, 5)};
  const std::vector<std::string> wall = {"wall"};
  const auto segments = segments_of(curves, wall);
  ASSERT_EQ(segments.size(), 64u);
  DistanceSizeLaw law{0.01, 0.2, 0.5, 0.05};
  const DistanceSizeField field(segments, law);
  const SegmentDistance index(segments);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> c(-6.0, 6.0);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 x(c(rng), c(rng));
    double d = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : segments) {
      const Vec2 ab = b - a;
      const double t = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      d = std::min(d, (a + t * ab - x).norm());
    }
    EXPECT_NEAR(index.distance(x), d, 1e-12);
    EXPECT_NEAR(field.size(x), std::min(0.5, 0.01 + 0.2 * std::max(0.0, d - 0.05)), 1e-12);
  }
  const std::vector<std::string> bad = {"wal"};
  EXPECT_THROW(segments_of(curves, bad), Error);
}

}  // namespace
}  // namespace rebay
