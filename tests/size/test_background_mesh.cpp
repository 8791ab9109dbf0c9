#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "size/background_mesh.hpp"
#include "size/registry.hpp"
#include "size/register_size_fields.hpp"
#include "vtk/vtu_writer.hpp"
#include "test_scratch.hpp"

namespace rebay {
namespace {

double linear(const Vec2& x) { return 0.3 + 0.2 * x.x() - 0.1 * x.y(); }

std::filesystem::path temp_dir() {
  const auto dir = testing::scratch_path("bgmesh");
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(BackgroundMesh, ReproducesALinearFieldExactly) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> points = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  for (int i = 0; i < 300; ++i) points.emplace_back(u(rng), u(rng));
  std::vector<double> h;
  for (const Vec2& p : points) h.push_back(linear(p));
  const BackgroundMeshSizeField field(points, h);
  EXPECT_NEAR(field.lipschitz_bound(), std::hypot(0.2, 0.1), 1e-12);
  std::vector<Vec2> queries;
  for (int i = 0; i < 20000; ++i) queries.emplace_back(u(rng), u(rng));
  std::vector<double> batch(queries.size());
  field.size_batch(queries, batch);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    EXPECT_NEAR(field.size(queries[i]), linear(queries[i]), 1e-14);
    EXPECT_NEAR(batch[i], linear(queries[i]), 1e-14);
  }
  // At the back-points themselves, the nodal values.
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_NEAR(field.size(points[i]), h[i], 1e-14);
}

TEST(BackgroundMesh, OutsideTakesTheNearestBoundaryPoint) {
  // Back-points on and inside a disc: a hull with many edges.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> points;
  std::vector<double> h;
  for (int i = 0; i < 40; ++i) {
    const double a = 2 * M_PI * (i + 0.3 * u(rng)) / 40;
    points.emplace_back(std::cos(a), std::sin(a));
  }
  for (int i = 0; i < 100; ++i) {
    const double r = std::sqrt(u(rng)) * 0.9, a = 2 * M_PI * u(rng);
    points.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  for (std::size_t i = 0; i < points.size(); ++i) h.push_back(0.1 + u(rng));
  const BackgroundMeshSizeField field(points, h);
  const Triangulation& tri = field.triangulation();
  // Brute force over the hull edges (the ghosts' edges).
  auto nearest_boundary_value = [&](const Vec2& x) {
    double best = std::numeric_limits<double>::infinity(), value = 0.0;
    for (Index t = 0; t < tri.num_triangles(); ++t) {
      if (tri.is_dead(t) || !tri.is_ghost(t)) continue;
      const Index a = tri.vertex(t, 0), b = tri.vertex(t, 1);
      const Vec2 ab = tri.points[b] - tri.points[a];
      const double s = std::clamp((x - tri.points[a]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const double d = (tri.points[a] + s * ab - x).norm();
      if (d < best) best = d, value = h[a] + s * (h[b] - h[a]);
    }
    return value;
  };
  int outside = 0;
  for (int i = 0; i < 5000; ++i) {
    const double r = 1.0 + 3.0 * u(rng), a = 2 * M_PI * u(rng);
    const Vec2 x(r * std::cos(a), r * std::sin(a));
    EXPECT_NEAR(field.size(x), nearest_boundary_value(x), 1e-12) << x.transpose();
    ++outside;
  }
  EXPECT_EQ(outside, 5000);
  // Straight out from a hull vertex (its normal cone): exactly that back-point's value.
  for (int i = 0; i < 40; ++i) {
    const Vec2 p = points[i];
    const Vec2 prev = points[(i + 39) % 40], next = points[(i + 1) % 40];
    const Vec2 n1 = Vec2(p.y() - prev.y(), prev.x() - p.x()).normalized();
    const Vec2 n2 = Vec2(next.y() - p.y(), p.x() - next.x()).normalized();
    const Vec2 x = p + 2.0 * (n1 + n2).normalized();
    EXPECT_EQ(field.size(x), h[i]) << i;
  }
}

TEST(BackgroundMesh, ThreadsGetTheSameValues) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  std::vector<Vec2> points;
  std::vector<double> h;
  for (int i = 0; i < 500; ++i) {
    points.emplace_back(u(rng), u(rng));
    h.push_back(0.05 + 0.5 * points.back().squaredNorm());
  }
  const BackgroundMeshSizeField field(points, h);
  std::vector<Vec2> queries;
  for (int i = 0; i < 20000; ++i) queries.emplace_back(u(rng), u(rng));
  std::vector<double> expected(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i) expected[i] = field.size(queries[i]);
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t k = 0; k < queries.size(); ++k) {
        const std::size_t i = (k * 7919 + static_cast<std::size_t>(t) * 13) % queries.size();
        if (std::abs(field.size(queries[i]) - expected[i]) > 1e-14) ++mismatches[t];
      }
    });
  for (auto& th : threads) th.join();
  for (int m : mismatches) EXPECT_EQ(m, 0);
}

TEST(BackgroundMesh, SourcesTextFileListAndVtu) {
  const auto dir = temp_dir();
  {
    std::ofstream f(dir / "back.txt");
    f << "# x y h\n0 0 0.3\n1, 0, 0.5\n\n1 1 0.4   # comment\n0\t1\t0.2\n";
  }
  SizeFieldRegistry registry;
  register_builtin_size_fields(registry);
  SizeFieldContext context;
  context.base_dir = dir;
  ParamTable t("size");
  t.set("type", "background_mesh").set("file", "back.txt");
  const SizeFieldPtr from_text = registry.create(t, context);
  EXPECT_NEAR(from_text->size(Vec2(1, 0)), 0.5, 1e-15);
  EXPECT_NEAR(from_text->size(Vec2(0, 1)), 0.2, 1e-15);

  ParamTable l("size");
  l.set("type", "background_mesh")
      .set("points", std::vector<double>{0, 0, 0.3, 1, 0, 0.5, 1, 1, 0.4, 0, 1, 0.2});
  const SizeFieldPtr from_list = registry.create(l, context);
  for (const Vec2& x : {Vec2(0.2, 0.3), Vec2(0.9, 0.1), Vec2(-1, 2)})
    EXPECT_DOUBLE_EQ(from_list->size(x), from_text->size(x));

  // A VTU with a point array "size" (any 2D mesh; only its points and the array are used).
  Mesh2 mesh;
  MeshFields fields;
  std::vector<double> values;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) {
      mesh.points.emplace_back(0.25 * i, 0.25 * j);
      values.push_back(linear(mesh.points.back()));
    }
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const Index v = j * 5 + i;
      mesh.tri2vert.insert(mesh.tri2vert.end(), {v, v + 1, v + 6, v, v + 6, v + 5});
    }
  fields.point_fields.push_back(Field::scalar("size", values));
  write_vtu(dir / "back.vtu", mesh, fields);
  ParamTable v("size");
  v.set("type", "background_mesh").set("file", "back.vtu").set("array", "size");
  const SizeFieldPtr from_vtu = registry.create(v, context);
  EXPECT_NEAR(from_vtu->size(Vec2(0.33, 0.71)), linear(Vec2(0.33, 0.71)), 1e-14);
  // The default array name is h: absent here, an error naming the key and the arrays present.
  ParamTable w("size", {"case.toml", 2, 1});
  w.set("type", "background_mesh").set("file", "back.vtu", {"case.toml", 3, 8});
  try {
    registry.create(w, context);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("case.toml:3:8: size.file:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("size"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(BackgroundMesh, BadInputIsAnErrorNamingTheKeyAndFile) {
  const auto dir = temp_dir();
  SizeFieldRegistry registry;
  register_builtin_size_fields(registry);
  SizeFieldContext context;
  context.base_dir = dir;
  auto message = [&](const ParamTable& t) -> std::string {
    try {
      registry.create(t, context);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  ParamTable missing("size");
  missing.set("type", "background_mesh").set("file", "nowhere.txt", {"case.toml", 7, 8});
  EXPECT_NE(message(missing).find("case.toml:7:8: size.file: the file 'nowhere.txt' does not exist"),
            std::string::npos)
      << message(missing);
  {
    std::ofstream f(dir / "bad.txt");
    f << "0 0 0.1\n1 0 0.1\n1 1 oops\n";
  }
  ParamTable bad("size");
  bad.set("type", "background_mesh").set("file", "bad.txt", {"case.toml", 8, 8});
  EXPECT_NE(message(bad).find("bad.txt:3: 'oops' is not a number"), std::string::npos) << message(bad);
  ParamTable collinear("size");
  collinear.set("type", "background_mesh")
      .set("points", std::vector<double>{0, 0, 1, 1, 1, 1, 2, 2, 1}, {"case.toml", 9, 10});
  EXPECT_NE(message(collinear).find("case.toml:9:10: size.points: background mesh: the 3 "
                                    "back-points are collinear"),
            std::string::npos)
      << message(collinear);
  ParamTable negative("size");
  negative.set("type", "background_mesh")
      .set("points", std::vector<double>{0, 0, 1, 1, 0, -1, 0, 1, 1}, {"case.toml", 10, 10});
  EXPECT_NE(message(negative).find("size h = -1"), std::string::npos) << message(negative);
  ParamTable both("size");
  both.set("type", "background_mesh").set("file", "bad.txt").set("points", std::vector<double>{});
  EXPECT_NE(message(both).find("exactly one"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rebay
