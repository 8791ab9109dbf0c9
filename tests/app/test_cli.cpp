// The rebay program end to end: triangulate and mesh write VTU that VTK's reader opens with the
// named arrays; --json prints the documented keys; --help works on every command; bad input exits
// non-zero naming the file and the line, and writes nothing.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "run_command.hpp"
#include "vtk/vtu_reader.hpp"

namespace rebay {
namespace {

using testing::fresh_directory;
using testing::run_rebay;

// The VTU's XML header (plain text before the appended binary data) declares the array.
bool vtu_declares_array(const std::filesystem::path& path, const std::string& name) {
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = text.substr(0, text.find("<AppendedData"));
  return text.find("Name=\"" + name + "\"") != std::string::npos;
}

TEST(Cli, HelpOnEveryCommand) {
  for (const char* command : {"", "triangulate", "mesh"}) {
    const auto r = run_rebay(std::string(command) + " --help");
    EXPECT_EQ(r.exit_code, 0) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << r.output;
  }
  EXPECT_NE(run_rebay("").exit_code, 0);  // a subcommand is required
}

TEST(Cli, TriangulateWritesAVtuAndJson) {
  const auto dir = fresh_directory("triangulate");
  {
    std::ofstream points(dir / "points.txt");
    points << "# a random set, a blank line and a duplicate\n\n";
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 500; ++i) points << u(rng) << " " << u(rng) << "\n";
    points << "0.25 0.5\n0.25 0.5   # repeated\n";
  }
  const auto r = run_rebay("triangulate " + (dir / "points.txt").string() + " -o " + (dir / "out.vtu").string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* key : {"\"points\": 502", "\"triangles\": ", "\"duplicates\": 1", "\"seconds\": "})
    EXPECT_NE(r.output.find(key), std::string::npos) << key << " in " << r.output;
  const VtuMesh vtu = read_vtu(dir / "out.vtu");
  EXPECT_EQ(vtu.mesh2.num_points(), 502);
  // Euler for a convex hull with H vertices: T = 2 V - 2 - H (V = 501 distinct points).
  const long hull = vtu.mesh2.num_boundary_edges();
  EXPECT_EQ(vtu.mesh2.num_triangles(), 2 * 501 - 2 - hull);
  EXPECT_TRUE(vtu_declares_array(dir / "out.vtu", "boundary_marker"));
}

TEST(Cli, TriangulateRejectsABadLineAndWritesNothing) {
  const auto dir = fresh_directory("triangulate_bad");
  {
    std::ofstream points(dir / "bad.txt");
    points << "0 0\n1 0\n0 one\n";
  }
  const auto r = run_rebay("triangulate " + (dir / "bad.txt").string() + " -o " + (dir / "out.vtu").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("bad.txt:3:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'one' is not a finite number"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.vtu"));
}

TEST(Cli, MeshACaseWritesVtuPngAndQuality) {
  const auto dir = fresh_directory("mesh_case");
  const auto r = run_rebay("mesh " + std::string(REBAY_SOURCE_DIR) + "/cases/five_circles -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const VtuMesh vtu = read_vtu(dir / "mesh.vtu");
  EXPECT_GT(vtu.mesh2.num_triangles(), 1000);
  const Field* quality = vtu.fields.find_cell_field("quality");
  ASSERT_NE(quality, nullptr);
  EXPECT_EQ(static_cast<Index>(quality->num_tuples()), vtu.mesh2.num_triangles());
  EXPECT_TRUE(vtu_declares_array(dir / "mesh.vtu", "boundary_marker"));
  EXPECT_TRUE(vtu_declares_array(dir / "mesh.vtu", "h"));
  EXPECT_TRUE(std::filesystem::file_size(dir / "mesh.png") > 1000);
  std::ifstream json(dir / "quality.json");
  const std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  for (const char* key : {"\"cells\"", "\"sigma_histogram\"", "\"fraction_sigma_ge_0.95\"", "\"min_angle_deg\"",
                          "\"edge_length_ratio\""})
    EXPECT_NE(text.find(key), std::string::npos) << key;
}

TEST(Cli, MeshAPolyFile) {
  const auto dir = fresh_directory("mesh_poly");
  {
    std::ofstream poly(dir / "square_hole.poly");
    poly << "# a square with a square hole\n8 2 0 1\n1 0 0 1\n2 4 0 1\n3 4 4 1\n4 0 4 1\n"
            "5 1.5 1.5 2\n6 2.5 1.5 2\n7 2.5 2.5 2\n8 1.5 2.5 2\n"
            "8 1\n1 1 2 1\n2 2 3 1\n3 3 4 1\n4 4 1 1\n5 5 6 2\n6 6 7 2\n7 7 8 2\n8 8 5 2\n1\n1 2 2\n";
  }
  const auto r = run_rebay("mesh " + (dir / "square_hole.poly").string() + " --size 0.2 -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const VtuMesh vtu = read_vtu(dir / "mesh.vtu");
  EXPECT_GT(vtu.mesh2.num_triangles(), 300);
  EXPECT_EQ(vtu.mesh2.marker_names.size(), 2u);
  // Without --size it is a clear error.
  const auto bad = run_rebay("mesh " + (dir / "square_hole.poly").string());
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("--size"), std::string::npos);
}

TEST(Cli, CaseErrorsNameTheFileTheLineAndTheKey) {
  const auto dir = fresh_directory("mesh_bad_case");
  {
    std::ofstream toml(dir / "case.toml");
    toml << "[[geometry.boundary]]\ntype = \"circle\"\ncenter = [0, 0]\nradius = 1.0\n\n[size]\ntype = \"uniform\"\nh = 0.1\n\n"
            "[mesher]\nmethdo = 2\n";
  }
  const auto r = run_rebay("mesh " + dir.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("case.toml:11:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("method"), std::string::npos) << r.output;  // the suggestion
  EXPECT_FALSE(std::filesystem::exists(dir / "output"));
}

}  // namespace
}  // namespace rebay

namespace rebay {
namespace {

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(Cli, MeshingIsDeterministic) {
  const auto a = testing::fresh_directory("determinism_a");
  const auto b = testing::fresh_directory("determinism_b");
  const std::string mesh_case = std::string(REBAY_SOURCE_DIR) + "/cases/multi_element_airfoil";
  ASSERT_EQ(testing::run_rebay("mesh " + mesh_case + " -o " + a.string()).exit_code, 0);
  ASSERT_EQ(testing::run_rebay("mesh " + mesh_case + " -o " + b.string()).exit_code, 0);
  const std::string va = file_bytes(a / "mesh.vtu"), vb = file_bytes(b / "mesh.vtu");
  EXPECT_GT(va.size(), 10000u);
  EXPECT_TRUE(va == vb) << "two runs wrote different mesh.vtu files";
  EXPECT_TRUE(file_bytes(a / "quality.json") == file_bytes(b / "quality.json"));
}

}  // namespace
}  // namespace rebay
