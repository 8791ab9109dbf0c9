#include <random>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "size/gradation.hpp"
#include "size/registry.hpp"
#include "size/register_size_fields.hpp"

namespace rebay {
namespace {

class Lambda final : public SizeField {
 public:
  explicit Lambda(std::function<double(const Vec2&)> f) : f_(std::move(f)) {}
  double size(const Vec2& x) const override { return f_(x); }
  std::string name() const override { return "test"; }

 private:
  std::function<double(const Vec2&)> f_;
};

// The edges of a structured triangulation of [0, 1]^2 (n x n squares, each cut by a diagonal), with
// the vertices jittered so that they are not on the sampling lattice.
std::vector<std::pair<Vec2, Vec2>> test_edges(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<Vec2> p((n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      p[j * (n + 1) + i] = Vec2((i + (i > 0 && i < n ? jitter(rng) : 0.0)) / n,
                                (j + (j > 0 && j < n ? jitter(rng) : 0.0)) / n);
  std::vector<std::pair<Vec2, Vec2>> edges;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const int v = j * (n + 1) + i;
      if (i < n) edges.emplace_back(p[v], p[v + 1]);
      if (j < n) edges.emplace_back(p[v], p[v + n + 1]);
      if (i < n && j < n) edges.emplace_back(p[v], p[v + n + 2]);
    }
  return edges;
}

// The largest violation of h(a) <= h(b) + g |a - b| (both ways), relative to min(h(a), h(b)).
double worst_violation(const SizeField& h, double g, const std::vector<std::pair<Vec2, Vec2>>& edges) {
  double worst = 0.0;
  for (const auto& [a, b] : edges) {
    const double ha = h.size(a), hb = h.size(b), bound = g * (a - b).norm();
    worst = std::max(worst, (std::abs(ha - hb) - bound) / std::min(ha, hb));
  }
  return worst;
}

TEST(Gradation, SteepConeBecomesTheGradedCone) {
  const Vec2 c(0.3137, 0.4711);
  auto base = std::make_shared<Lambda>([&](const Vec2& x) { return 0.02 + 1.0 * (x - c).norm(); });
  const GradedSizeField graded(base, 0.3, Box2{Vec2(0, 0), Vec2(1, 1)});
  // The exact inf-convolution of a cone of slope 1 with g = 0.3 is the cone of slope 0.3.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 x(u(rng), u(rng));
    const double exact = 0.02 + 0.3 * (x - c).norm();
    EXPECT_LE(graded.size(x), base->size(x) * (1 + 1e-12));
    EXPECT_NEAR(graded.size(x), exact, 0.05 * 0.02) << x.transpose();
  }
  // The inequality on every edge of a triangulation, exact up to round-off.
  for (int n : {10, 40, 100}) EXPECT_LE(worst_violation(graded, 0.3, test_edges(n, 5)), 1e-9) << n;
  EXPECT_GT(worst_violation(*base, 0.3, test_edges(40, 5)), 1.0);  // the base field does violate it
  // Short pairs around the apex, where h itself is the graded value between samples: the
  // inequality holds up to the variation of h inside the finest sample cell there (documented).
  std::vector<std::pair<Vec2, Vec2>> close;
  for (int i = 0; i < 20000; ++i)
    close.emplace_back(c + 0.002 * Vec2(u(rng) - 0.5, u(rng) - 0.5),
                       c + 0.002 * Vec2(u(rng) - 0.5, u(rng) - 0.5));
  EXPECT_LE(worst_violation(graded, 0.3, close), 2.5e-2);
}

TEST(Gradation, SharpJumpIsSmoothed) {
  auto base = std::make_shared<Lambda>([](const Vec2& x) { return x.x() < 0.5 ? 0.02 : 0.2; });
  const GradedSizeField graded(base, 0.3, Box2{Vec2(0, 0), Vec2(1, 1)});
  // Edges across the jump see h itself on its low side between samples: the inequality holds up to
  // the finest sample cell there (h / 16), i.e. about 0.3 / 16 of h (documented bound).
  EXPECT_LE(worst_violation(graded, 0.3, test_edges(100, 9)), 0.3 / 16);
  EXPECT_GT(worst_violation(*base, 0.3, test_edges(100, 9)), 1.0);
  for (double x : {0.55, 0.6, 0.8}) {
    const double exact = std::min(0.2, 0.02 + 0.3 * (x - 0.5));
    EXPECT_NEAR(graded.size(Vec2(x, 0.37)), exact, 0.005) << x;
  }
  EXPECT_EQ(graded.size(Vec2(0.2, 0.3)), 0.02);
}

TEST(Gradation, AlreadyGradedFieldIsUnchanged) {
  auto base = std::make_shared<Lambda>([](const Vec2& x) { return 0.05 + 0.2 * x.x() + 0.1 * x.y(); });
  const GradedSizeField graded(base, 0.3, Box2{Vec2(0, 0), Vec2(1, 1)});
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  for (int i = 0; i < 1000; ++i) {
    const Vec2 x(u(rng), u(rng));
    EXPECT_EQ(graded.size(x), base->size(x));
  }
}

TEST(Gradation, RegistryAppliesDefaultAndSkipsGradedFields) {
  SizeFieldRegistry registry;
  register_builtin_size_fields(registry);
  SizeFieldContext context;
  context.domain_box = Box2{Vec2(0, 0), Vec2(1, 1)};
  ParamTable uniform("size");
  uniform.set("type", "uniform").set("h", 0.1);
  EXPECT_NE(dynamic_cast<const UniformSizeField*>(create_size_field(uniform, context, registry).get()),
            nullptr);
  ParamTable steep("size");
  steep.set("type", "formula").set("expr", "0.01 + 2 * sqrt((x - 0.5)^2 + (y - 0.45)^2)");
  const SizeFieldPtr h = create_size_field(steep, context, registry);
  EXPECT_NE(dynamic_cast<const GradedSizeField*>(h.get()), nullptr);
  EXPECT_NEAR(h->size(Vec2(0.9, 0.45)), 0.01 + kDefaultGradation * 0.4, 0.002);
  EXPECT_LE(worst_violation(*h, kDefaultGradation, test_edges(60, 1)), 1e-9);
  steep.set("gradation", 0.0);
  EXPECT_NEAR(create_size_field(steep, context, registry)->size(Vec2(0.9, 0.45)), 0.81, 1e-12);
}

}  // namespace
}  // namespace rebay
