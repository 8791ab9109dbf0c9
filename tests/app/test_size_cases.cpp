// The size-field cases of issue 4 end to end: `rebay vdb` writes a grid from a case's geometry that
// `rebay mesh` then meshes with (cases/vdb_sized), and the example plug-in built into build/plugins
// sizes cases/custom_estimator.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "run_command.hpp"
#include "vtk/vtu_reader.hpp"

namespace rebay {
namespace {

using testing::fresh_directory;
using testing::run_rebay;

const std::filesystem::path kCases = std::filesystem::path(REBAY_SOURCE_DIR) / "cases";

const Field& point_field(const VtuMesh& mesh, const std::string& name) {
  const Field* f = mesh.fields.find_point_field(name);
  if (!f) throw std::runtime_error("no point array " + name);
  return *f;
}

// The law of cases/vdb_sized/case.toml's comment.
double vdb_sized_law(const Vec2& x) {
  const double d = std::max(0.0, x.norm() - 0.5);
  return std::min(0.25, 0.02 + 0.25 * std::max(0.0, d - 0.05));
}

void expect_follows_vdb_sized_law(const std::filesystem::path& vtu) {
  const VtuMesh mesh = read_vtu(vtu);
  const Field& h = point_field(mesh, "h");
  ASSERT_EQ(h.num_tuples(), mesh.mesh2.points.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < h.num_tuples(); ++i) {
    // Bilinear between voxel centres 0.02 apart: within growth * voxel diagonal.
    worst = std::max(worst, std::abs(h.as_double(i) - vdb_sized_law(mesh.mesh2.points[i])));
  }
  EXPECT_LT(worst, 0.25 * 0.02 * std::sqrt(2.0) + 1e-6);
}

TEST(SizeCases, VdbWrittenByRebayVdbMeshesTheCase) {
  const auto dir = fresh_directory("vdb_sized");
  // A copy of the case whose grid is written afresh by `rebay vdb`.
  std::filesystem::copy_file(kCases / "vdb_sized" / "case.toml", dir / "case.toml");
  const auto vdb = run_rebay("vdb " + dir.string() +
                             " --h0 0.02 --growth 0.25 --dmin 0.05 --hmax 0.25 --boundaries cylinder --voxel 0.02 -o " +
                             (dir / "size.vdb").string());
  ASSERT_EQ(vdb.exit_code, 0) << vdb.output;
  EXPECT_NE(vdb.output.find("active"), std::string::npos) << vdb.output;
  const auto mesh = run_rebay("mesh " + dir.string() + " -o " + (dir / "out").string());
  ASSERT_EQ(mesh.exit_code, 0) << mesh.output;
  expect_follows_vdb_sized_law(dir / "out" / "mesh.vtu");

  // The shipped grid gives the same sizes.
  const auto shipped = run_rebay("mesh " + (kCases / "vdb_sized").string() + " -o " + (dir / "shipped").string());
  ASSERT_EQ(shipped.exit_code, 0) << shipped.output;
  expect_follows_vdb_sized_law(dir / "shipped" / "mesh.vtu");
}

TEST(SizeCases, VdbCommandRefusals) {
  const auto dir = fresh_directory("vdb_refusals");
  const auto no_h0 = run_rebay("vdb " + (kCases / "vdb_sized").string() + " -o " + (dir / "a.vdb").string());
  EXPECT_EQ(no_h0.exit_code, 1) << no_h0.output;
  EXPECT_NE(no_h0.output.find("--h0"), std::string::npos) << no_h0.output;
  const auto marker = run_rebay("vdb " + (kCases / "vdb_sized").string() + " --h0 0.05 --boundaries wing -o " +
                                (dir / "b.vdb").string());
  EXPECT_EQ(marker.exit_code, 1) << marker.output;
  EXPECT_NE(marker.output.find("wing"), std::string::npos) << marker.output;
  const auto name = run_rebay("vdb " + (kCases / "vdb_sized").string() + " --h0 0.05 -o " + (dir / "c.txt").string());
  EXPECT_EQ(name.exit_code, 1) << name.output;
  EXPECT_NE(name.output.find("name it *.vdb"), std::string::npos) << name.output;
  for (const char* f : {"a.vdb", "b.vdb", "c.txt"}) EXPECT_FALSE(std::filesystem::exists(dir / f)) << f;
}

TEST(SizeCases, CustomEstimatorPluginMeshesTheCase) {
  const auto dir = fresh_directory("custom_estimator");
  const auto r = run_rebay("mesh " + (kCases / "custom_estimator").string() + " -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const VtuMesh mesh = read_vtu(dir / "mesh.vtu");
  const Field& h = point_field(mesh, "h");
  // The ring's profile: h_near on the ring, h_far far from it; the mesh is refined along the ring.
  // The default gradation (0.3) lowers the profile where it is steeper, never raises it, and leaves
  // it alone at the ring's bottom (to the sampled gradation's accuracy, docs/size-fields.md).
  int near_ring = 0, far = 0;
  for (std::size_t i = 0; i < h.num_tuples(); ++i) {
    const double s = (mesh.mesh2.points[i].norm() - 0.5) / 0.08;
    const double expected = 0.08 + (0.008 - 0.08) * std::exp(-s * s);
    ASSERT_LE(h.as_double(i), expected + 1e-12);
    if (std::abs(s) < 0.1) {  // the profile is flatter than g = 0.3 for abs(s) < 0.17
      ASSERT_NEAR(h.as_double(i), expected, 0.01 * expected);
    }
    if (std::abs(s) < 0.5) ++near_ring;
    if (std::abs(s) > 4) ++far;
  }
  EXPECT_GT(near_ring, far);  // a thin ring holds more vertices than the rest of the square

  // A bare library name that is nowhere is told where it was looked for.
  const auto missing_dir = fresh_directory("custom_estimator_missing");
  {
    std::ifstream in(kCases / "custom_estimator" / "case.toml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("libcustom_estimator.so"), 22, "libabsent_plugin.so");
    std::ofstream(missing_dir / "case.toml") << text;
  }
  const auto missing = run_rebay("mesh " + missing_dir.string() + " -o " + (missing_dir / "out").string());
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_NE(missing.output.find("libabsent_plugin.so"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("REBAY_PLUGIN_PATH"), std::string::npos) << missing.output;
  EXPECT_FALSE(std::filesystem::exists(missing_dir / "out" / "mesh.vtu"));
}

}  // namespace
}  // namespace rebay
