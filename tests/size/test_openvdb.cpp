#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include <gtest/gtest.h>
#include <openvdb/openvdb.h>

#include "core/error.hpp"
#include "openvdb/vdb_size_field.hpp"
#include "openvdb/vdb_size_writer.hpp"
#include "size/distance.hpp"
#include "size/registry.hpp"
#include "size/register_size_fields.hpp"
#include "test_scratch.hpp"

namespace rebay {
namespace {

constexpr double kVoxel = 0.1;
const Vec2 kOrigin(-0.35, 0.2);  // world position of voxel (0, 0, 0)

double analytic(const Vec2& x) { return 0.5 + 0.1 * std::sin(3 * x.x()) + 0.05 * x.y() * x.y(); }
Vec2 centre(int i, int j) { return kOrigin + kVoxel * Vec2(i, j); }

std::filesystem::path temp_dir() {
  const auto dir = testing::scratch_path("vdb");
  std::filesystem::create_directories(dir);
  return dir;
}

// A grid of the analytic field at the voxel centres i in [0, 20), j in [0, 15), layers k = -1..1.
std::filesystem::path write_test_grid(const std::filesystem::path& dir) {
  ensure_openvdb_initialized();
  auto grid = openvdb::FloatGrid::create(2.0f);
  auto transform = openvdb::math::Transform::createLinearTransform(kVoxel);
  transform->postTranslate(openvdb::Vec3d(kOrigin.x(), kOrigin.y(), 0.0));
  grid->setTransform(transform);
  grid->setName("h");
  auto acc = grid->getAccessor();
  for (int k = -1; k <= 1; ++k)
    for (int j = 0; j < 15; ++j)
      for (int i = 0; i < 20; ++i)
        acc.setValue(openvdb::Coord(i, j, k), static_cast<float>(analytic(centre(i, j)) + 0.3 * k));
  auto other = openvdb::Vec3SGrid::create();
  other->setName("velocity");
  auto ints = openvdb::Int32Grid::create(1);
  ints->setName("count");
  auto negative = openvdb::FloatGrid::create(1.0f);
  negative->setName("negative");
  negative->getAccessor().setValue(openvdb::Coord(3, 4, 0), -0.5f);
  const auto path = dir / "sizes.vdb";
  openvdb::io::File file(path.string());
  file.write({grid, other, ints, negative});
  file.close();
  return path;
}

TEST(OpenVdb, SamplesMatchVoxelCentresAndTrilinearInterpolation) {
  const auto dir = temp_dir();
  const SizeFieldPtr field = read_vdb_size_field(write_test_grid(dir));
  for (int j = 0; j < 15; ++j)
    for (int i = 0; i < 20; ++i)
      EXPECT_NEAR(field->size(centre(i, j)), analytic(centre(i, j)), 1e-6) << i << " " << j;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 2000; ++n) {
    const int i = static_cast<int>(u(rng) * 19), j = static_cast<int>(u(rng) * 14);
    const double a = u(rng), b = u(rng);
    const Vec2 x = centre(i, j) + kVoxel * Vec2(a, b);
    const double expected = (1 - a) * (1 - b) * analytic(centre(i, j)) +
                            a * (1 - b) * analytic(centre(i + 1, j)) +
                            (1 - a) * b * analytic(centre(i, j + 1)) +
                            a * b * analytic(centre(i + 1, j + 1));
    EXPECT_NEAR(field->size(x), expected, 2e-6) << x.transpose();
  }
  // Outside the active voxels: the background value.
  EXPECT_FLOAT_EQ(static_cast<float>(field->size(Vec2(10, 10))), 2.0f);
  EXPECT_FLOAT_EQ(static_cast<float>(field->size(centre(-5, 3))), 2.0f);
  // Half a voxel outside the last active column: halfway to the background.
  EXPECT_NEAR(field->size(centre(19, 3) + Vec2(0.5 * kVoxel, 0)),
              0.5 * (analytic(centre(19, 3)) + 2.0), 2e-6);
  std::filesystem::remove_all(dir);
}

TEST(OpenVdb, ThreadsGetTheSameValues) {
  const auto dir = temp_dir();
  const SizeFieldPtr field = read_vdb_size_field(write_test_grid(dir));
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-0.5, 2.5);
  std::vector<Vec2> xs;
  for (int i = 0; i < 20000; ++i) xs.emplace_back(u(rng), u(rng));
  std::vector<double> expected(xs.size());
  field->size_batch(xs, expected);
  std::vector<int> bad(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t k = 0; k < xs.size(); ++k) {
        const std::size_t i = (k * 104729 + static_cast<std::size_t>(t)) % xs.size();
        if (field->size(xs[i]) != expected[i]) ++bad[t];
      }
    });
  for (auto& th : threads) th.join();
  for (int b : bad) EXPECT_EQ(b, 0);
  std::filesystem::remove_all(dir);
}

TEST(OpenVdb, BadGridsAreErrorsNamingKeyAndFile) {
  const auto dir = temp_dir();
  write_test_grid(dir);
  SizeFieldRegistry registry;
  register_builtin_size_fields(registry);
  SizeFieldContext context;
  context.base_dir = dir;
  auto message = [&](const std::string& file, const std::string& grid) -> std::string {
    ParamTable t("size", {"case.toml", 4, 1});
    t.set("type", "openvdb").set("file", file, {"case.toml", 5, 8});
    if (!grid.empty()) t.set("grid", grid, {"case.toml", 6, 8});
    try {
      registry.create(t, context);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message("sizes.vdb", ""), "");
  EXPECT_NE(message("missing.vdb", "").find("case.toml:5:8: size.file: the file 'missing.vdb' does "
                                            "not exist"),
            std::string::npos);
  const std::string name = message("sizes.vdb", "hh");
  EXPECT_NE(name.find("case.toml:5:8: size.file: the file"), std::string::npos) << name;
  EXPECT_NE(name.find("has no grid named 'hh' (grids present: 'count', 'h', 'negative', 'velocity')"),
            std::string::npos)
      << name;
  EXPECT_NE(message("sizes.vdb", "velocity").find("holds vec3s values (Tree_vec3s_5_4_3); a FloatGrid"), std::string::npos)
      << message("sizes.vdb", "velocity");
  EXPECT_NE(message("sizes.vdb", "count").find("holds int32 values"), std::string::npos);
  EXPECT_NE(message("sizes.vdb", "negative").find("has the value -0.5 at voxel [3, 4, 0]"),
            std::string::npos)
      << message("sizes.vdb", "negative");
  {
    std::ofstream f(dir / "text.vdb");
    f << "not a grid\n";
  }
  EXPECT_NE(message("text.vdb", "").find("cannot read the grid file"), std::string::npos)
      << message("text.vdb", "");
  std::filesystem::remove_all(dir);
}

TEST(OpenVdb, WrittenDistanceGridMatchesTheDistanceField) {
  const auto dir = temp_dir();
  std::vector<BoundaryPolyline> curves(2);
  curves[0].marker = "wall";
  for (int i = 0; i < 50; ++i) {
    const double a = 2 * M_PI * i / 50;
    curves[0].points.emplace_back(0.3 * std::cos(a), 0.1 * std::sin(a));
  }
  curves[1].marker = "farfield";
  curves[1].points = {Vec2(-2, -2), Vec2(2, -2), Vec2(2, 2), Vec2(-2, 2)};
  const DistanceSizeLaw law{0.02, 0.25, 0.3, 0.0};
  const std::vector<std::string> wall = {"wall"};
  VdbSizeGridOptions options;
  options.voxel_size = 0.01;
  const VdbSizeGridStats stats =
      write_distance_size_vdb(dir / "size.vdb", curves, wall, law, options);
  EXPECT_GT(stats.active_voxels, 1000);
  EXPECT_LT(stats.active_voxels, stats.nx * stats.ny);
  const SizeFieldPtr grid = read_vdb_size_field(dir / "size.vdb");
  const DistanceSizeField direct(segments_of(curves, wall), law);
  // At voxel centres: the law within float precision.
  const Vec2 lo = Vec2(-2, -2) - Vec2(0.02, 0.02);
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> vi(0, static_cast<int>(stats.nx) - 1), vj(0, static_cast<int>(stats.ny) - 1);
  for (int n = 0; n < 3000; ++n) {
    const Vec2 x = lo + 0.01 * Vec2(vi(rng), vj(rng));
    EXPECT_NEAR(grid->size(x), direct.size(x), 1e-6 * direct.size(x)) << x.transpose();
  }
  // Between centres the grid is bilinear: close to the law (which is Lipschitz with 0.25).
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int n = 0; n < 3000; ++n) {
    const Vec2 x(u(rng), u(rng));
    EXPECT_NEAR(grid->size(x), direct.size(x), 0.25 * 0.01 * 0.75) << x.transpose();
  }
  // Far outside the covered box: the background hmax.
  EXPECT_FLOAT_EQ(static_cast<float>(grid->size(Vec2(50, 50))), 0.3f);
  // Errors: unknown marker, infinite hmax.
  const std::vector<std::string> bad = {"wing"};
  EXPECT_THROW(write_distance_size_vdb(dir / "x.vdb", curves, bad, law, options), Error);
  DistanceSizeLaw open = law;
  open.hmax = std::numeric_limits<double>::infinity();
  EXPECT_THROW(write_distance_size_vdb(dir / "x.vdb", curves, wall, open, options), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.vdb"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rebay
