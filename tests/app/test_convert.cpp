// `rebay convert IN OUT` between VTU, SU2 and Gmsh MSH keeps points, triangles and boundary markers;
// `rebay mesh --format` names its files by the format's extension; bad names are refused before any
// file is read or written.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "io/mesh_formats.hpp"
#include "run_command.hpp"

namespace rebay {
namespace {

using testing::fresh_directory;
using testing::run_rebay;

const std::filesystem::path kCases = std::filesystem::path(REBAY_SOURCE_DIR) / "cases";

// Same points (to 1e-12), same triangles, same boundary edges with the same marker names.
void expect_same_mesh(const Mesh2& a, const Mesh2& b, const std::string& what) {
  ASSERT_EQ(a.num_points(), b.num_points()) << what;
  ASSERT_EQ(a.tri2vert, b.tri2vert) << what;
  for (Index i = 0; i < a.num_points(); ++i) ASSERT_LT((a.points[i] - b.points[i]).norm(), 1e-12) << what << " point " << i;
  ASSERT_EQ(a.num_boundary_edges(), b.num_boundary_edges()) << what;
  // The edges may come in another order: compare (v0, v1, marker name) sets.
  auto edges = [](const Mesh2& m) {
    std::vector<std::tuple<Index, Index, std::string>> e;
    for (Index k = 0; k < m.num_boundary_edges(); ++k)
      e.emplace_back(m.bedge2vert[2 * k], m.bedge2vert[2 * k + 1], m.marker_names[m.bedge2marker[k]]);
    std::sort(e.begin(), e.end());
    return e;
  };
  EXPECT_EQ(edges(a), edges(b)) << what;
}

TEST(Convert, RoundTripsThroughEveryFormatKeepingMarkers) {
  const auto dir = fresh_directory("convert_round_trip");
  const auto meshed = run_rebay("mesh " + (kCases / "five_circles").string() + " -o " + dir.string() +
                                " --format vtu --format su2");
  ASSERT_EQ(meshed.exit_code, 0) << meshed.output;
  const Mesh2 original = read_mesh(dir / "mesh.su2").mesh2;
  ASSERT_GT(original.num_triangles(), 1000);
  const std::vector<std::string> markers{"circles", "outer"};
  std::vector<std::string> names = original.marker_names;
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, markers);

  // su2 -> msh (4.1) -> msh (binary) -> msh22 -> vtu -> su2
  const std::vector<std::pair<std::string, std::string>> chain{
      {"mesh.su2", "a.msh"}, {"a.msh", "b.msh --format msh-binary"}, {"b.msh", "c.msh --format msh22"},
      {"c.msh", "d.vtu"},    {"d.vtu", "e.su2"}};
  for (const auto& [from, to] : chain) {
    const auto r = run_rebay("convert " + (dir / from).string() + " " + (dir / to).string());
    ASSERT_EQ(r.exit_code, 0) << from << " -> " << to << "\n" << r.output;
    EXPECT_NE(r.output.find("markers: "), std::string::npos) << r.output;
    const std::string out = to.substr(0, to.find(' '));
    expect_same_mesh(original, read_mesh(dir / out).mesh2, from + " -> " + out);
  }
  // The VTU written by `rebay mesh` converts to the same mesh as its SU2.
  ASSERT_EQ(run_rebay("convert " + (dir / "mesh.vtu").string() + " " + (dir / "f.su2").string()).exit_code, 0);
  expect_same_mesh(original, read_mesh(dir / "f.su2").mesh2, "mesh.vtu -> f.su2");
}

TEST(Convert, RefusesBadNamesWithoutWriting) {
  const auto dir = fresh_directory("convert_bad");
  const auto meshed = run_rebay("mesh " + (kCases / "ellipse_uniform").string() + " --size 0.2 -o " + dir.string() +
                                " --format su2");
  ASSERT_EQ(meshed.exit_code, 0) << meshed.output;
  // It names the files it wrote, and only those.
  EXPECT_NE(meshed.output.find("-> " + (dir / "mesh.su2").string()), std::string::npos) << meshed.output;
  EXPECT_EQ(meshed.output.find("mesh.vtu"), std::string::npos) << meshed.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "mesh.vtu"));
  const auto unknown = run_rebay("convert " + (dir / "mesh.su2").string() + " " + (dir / "out.obj").string());
  EXPECT_EQ(unknown.exit_code, 1) << unknown.output;
  EXPECT_NE(unknown.output.find("out.obj"), std::string::npos) << unknown.output;
  EXPECT_NE(unknown.output.find(".vtu, .su2 or .msh"), std::string::npos) << unknown.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.obj"));

  const auto missing = run_rebay("convert " + (dir / "absent.su2").string() + " " + (dir / "out.msh").string());
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_NE(missing.output.find("absent.su2: no such file"), std::string::npos) << missing.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.msh"));

  const auto format = run_rebay("convert " + (dir / "mesh.su2").string() + " " + (dir / "out.msh").string() +
                                " --format stl");
  EXPECT_EQ(format.exit_code, 1) << format.output;
  EXPECT_NE(format.output.find("unknown mesh format 'stl'"), std::string::npos) << format.output;

  // A truncated input names itself and leaves no output.
  {
    std::ifstream in(dir / "mesh.su2");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir / "cut.su2") << text.substr(0, text.size() / 2);
  }
  const auto cut = run_rebay("convert " + (dir / "cut.su2").string() + " " + (dir / "out.vtu").string());
  EXPECT_EQ(cut.exit_code, 1) << cut.output;
  EXPECT_NE(cut.output.find("cut.su2"), std::string::npos) << cut.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.vtu"));

  const auto self = run_rebay("convert " + (dir / "mesh.su2").string() + " " + (dir / "mesh.su2").string());
  EXPECT_EQ(self.exit_code, 1) << self.output;
  EXPECT_NE(self.output.find("would overwrite the input"), std::string::npos) << self.output;
}

TEST(MeshFormats, FilesAreNamedByExtensionAndClashesRefused) {
  const auto dir = fresh_directory("mesh_format_names");
  const std::string mesh = "mesh " + (kCases / "ellipse_uniform").string() + " --size 0.25 -o " + dir.string();
  const auto binary = run_rebay(mesh + " --format msh-binary");
  ASSERT_EQ(binary.exit_code, 0) << binary.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "mesh.msh"));
  {
    std::ifstream in(dir / "mesh.msh", std::ios::binary);
    std::string head(64, '\0');
    in.read(head.data(), 64);
    EXPECT_NE(head.find("4.1 1 8"), std::string::npos) << "binary MSH 4.1 header expected: " << head;
  }
  const auto clash = run_rebay(mesh + " --format msh --format msh-binary");
  EXPECT_EQ(clash.exit_code, 1) << clash.output;
  EXPECT_NE(clash.output.find("'msh' and 'msh-binary' would both write a .msh file"), std::string::npos)
      << clash.output;
}

}  // namespace
}  // namespace rebay
