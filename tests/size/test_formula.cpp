#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "size/formula_size_field.hpp"
#include "size/registry.hpp"
#include "size/register_size_fields.hpp"

namespace rebay {
namespace {

std::string create_error(const std::string& expr, int column = 8) {
  SizeFieldRegistry registry;
  register_builtin_size_fields(registry);
  SizeFieldContext context;
  context.domain_box = Box2{Vec2(0, 0), Vec2(1, 1)};
  ParamTable t("size", {"case.toml", 11, 1});
  t.set("type", "formula").set("expr", expr, {"case.toml", 12, column});
  try {
    registry.create(t, context);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Formula, EvaluatesTheExpression) {
  const FormulaSizeField f("0.1 + 0.05 * x^2 + 0.01 * sin(y) + min(x, 0.2)");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 1000; ++i) {
    const Vec2 x(u(rng), u(rng));
    EXPECT_NEAR(f.size(x), 0.1 + 0.05 * x.x() * x.x() + 0.01 * std::sin(x.y()) + std::min(x.x(), 0.2),
                1e-14);
  }
}

TEST(Formula, ThreadsEachUseTheirOwnParser) {
  const FormulaSizeField f("0.2 + 0.1 * x * y + 0.05 * cos(3 * x)");
  std::vector<int> bad(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      std::mt19937 rng(static_cast<unsigned>(t));
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      for (int i = 0; i < 50000; ++i) {
        const Vec2 x(u(rng), u(rng));
        if (f.size(x) != 0.2 + 0.1 * x.x() * x.y() + 0.05 * std::cos(3 * x.x())) ++bad[t];
      }
    });
  for (auto& th : threads) th.join();
  for (int b : bad) EXPECT_EQ(b, 0);
}

TEST(Formula, ParseErrorsPointAtKeyAndColumn) {
  // expr = "0.1 + w"   the value (its quote) at column 8; 'w' is character 6 of the expression.
  const std::string e = create_error("0.1 + w");
  EXPECT_NE(e.find("case.toml:12:15: size.expr: the formula does not parse:"), std::string::npos) << e;
  EXPECT_NE(e.find("\"w\""), std::string::npos) << e;
  EXPECT_NE(e.find("\n    0.1 + w\n          ^"), std::string::npos) << e;
  EXPECT_NE(create_error("0.1 * (x + 1").find("case.toml:12:"), std::string::npos);
  EXPECT_NE(create_error("  ").find("the expression is empty"), std::string::npos);
}

TEST(Formula, NonPositiveInfiniteOrNanSizesAreErrors) {
  const std::string negative = create_error("x - 0.5");
  EXPECT_NE(negative.find("case.toml:12:8: size.expr: the size field 'formula' is -0.5 at (0, 0)"),
            std::string::npos)
      << negative;
  EXPECT_NE(create_error("sqrt(x - 0.5)").find("is NaN at"), std::string::npos)
      << create_error("sqrt(x - 0.5)");
  EXPECT_NE(create_error("1 / x").find("is inf at (0, 0)"), std::string::npos) << create_error("1 / x");
  EXPECT_EQ(create_error("0.1 + x"), "");
}

}  // namespace
}  // namespace rebay
