#include <gtest/gtest.h>

#include "core/error.hpp"
#include "size/cell_estimate.hpp"
#include "size/formula_size_field.hpp"

namespace rebay {
namespace {

TEST(CellEstimate, UniformFieldOverABox) {
  const UniformSizeField h(0.01);
  const Box2 box{Vec2(0, 0), Vec2(2, 1)};
  EXPECT_NEAR(predicted_cell_count(h, box), 2.0 * 3.0 / (1.3 * 1e-4), 1e-6 * 46154);
}

TEST(CellEstimate, OnlyInsideThePolygons) {
  // A disc of radius 0.5 with a square hole [-0.1, 0.1]^2, in the box [-1, 1]^2.
  std::vector<BoundaryPolyline> curves(2);
  for (int i = 0; i < 256; ++i) {
    const double a = 2 * M_PI * i / 256;
    curves[0].points.emplace_back(0.5 * std::cos(a), 0.5 * std::sin(a));
  }
  curves[1].points = {Vec2(-0.1, -0.1), Vec2(-0.1, 0.1), Vec2(0.1, 0.1), Vec2(0.1, -0.1)};
  const UniformSizeField h(0.02);
  const double expected = (M_PI * 0.25 - 0.04) * 3.0 / (1.3 * 4e-4);
  EXPECT_NEAR(predicted_cell_count(h, Box2{Vec2(-1, -1), Vec2(1, 1)}, curves), expected,
              0.02 * expected);  // cells are classified by their centre
}

TEST(CellEstimate, GradedFieldIntegral) {
  const FormulaSizeField h("0.001 + 0.1 * x");
  // integral over [0,1]^2 of 3 / (1.3 (0.001 + 0.1 x)^2) = 3/1.3 * 10 * (1/0.001 - 1/0.101)
  const double expected = 3.0 / 1.3 * 10.0 * (1.0 / 0.001 - 1.0 / 0.101);
  EXPECT_NEAR(predicted_cell_count(h, Box2{Vec2(0, 0), Vec2(1, 1)}), expected, 0.03 * expected);
}

TEST(CellEstimate, RefusesMoreThanMaxCells) {
  const UniformSizeField h(1e-4);
  const Box2 box{Vec2(0, 0), Vec2(1, 1)};
  try {
    check_predicted_cell_count(h, box);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("predicts about 2.31e+08 triangles"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("--max-cells = 5e+07"), std::string::npos) << e.what();
  }
  EXPECT_NEAR(check_predicted_cell_count(h, box, {}, 1e9), 2.3077e8, 1e4);
}

}  // namespace
}  // namespace rebay
