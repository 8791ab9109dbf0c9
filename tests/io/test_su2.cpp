// SU2 native mesh files: round trips, meshio as an independent reader, bad input.
#include <array>
#include <set>

#include "io/su2_reader.hpp"
#include "io/su2_writer.hpp"
#include "io_test_util.hpp"

namespace rebay {
namespace {

using test::contains;
using test::error_of;

TEST(Su2, RoundTrip2D) {
  const test::TempDir dir("su2_2d");
  const Mesh2 mesh = test::square_mesh(5);
  write_su2(dir / "m.su2", mesh);
  const std::string text = test::read_text(dir / "m.su2");
  EXPECT_TRUE(contains(text, "NDIME= 2\n"));
  EXPECT_TRUE(contains(text, "NELEM= 50\n"));
  EXPECT_TRUE(contains(text, "NPOIN= 36\n"));
  EXPECT_TRUE(contains(text, "NMARK= 4\n"));
  EXPECT_TRUE(contains(text, "MARKER_TAG= left\nMARKER_ELEMS= 5\n3 "));
  const Su2Mesh back = read_su2(dir / "m.su2");
  ASSERT_EQ(back.dim, 2);
  EXPECT_EQ(back.mesh2.points, mesh.points);  // exact: shortest round-trip decimals
  EXPECT_EQ(back.mesh2.tri2vert, mesh.tri2vert);
  EXPECT_EQ(back.mesh2.bedge2vert, mesh.bedge2vert);  // markers are written in order, so edges too
  EXPECT_EQ(back.mesh2.bedge2marker, mesh.bedge2marker);
  EXPECT_EQ(back.mesh2.marker_names, mesh.marker_names);
}

TEST(Su2, RoundTrip3D) {
  const test::TempDir dir("su2_3d");
  const Mesh3 mesh = test::cube_mesh(2);
  write_su2(dir / "c.su2", mesh);
  const Su2Mesh back = read_su2(dir / "c.su2");
  ASSERT_EQ(back.dim, 3);
  EXPECT_EQ(back.mesh3.points, mesh.points);
  EXPECT_EQ(back.mesh3.tet2vert, mesh.tet2vert);
  EXPECT_EQ(back.mesh3.num_boundary_faces(), mesh.num_boundary_faces());
  EXPECT_EQ(back.mesh3.marker_names, mesh.marker_names);
  // Same faces with the same markers (grouped by marker in the file).
  std::multiset<std::pair<std::array<Index, 3>, Index>> a, b;
  for (Index f = 0; f < mesh.num_boundary_faces(); ++f) {
    a.insert({{mesh.bface2vert[3 * f], mesh.bface2vert[3 * f + 1], mesh.bface2vert[3 * f + 2]}, mesh.bface2marker[f]});
    b.insert({{back.mesh3.bface2vert[3 * f], back.mesh3.bface2vert[3 * f + 1], back.mesh3.bface2vert[3 * f + 2]},
              back.mesh3.bface2marker[f]});
  }
  EXPECT_EQ(a, b);
}

TEST(Su2, MeshioReadsCountsAndMarkers) {
  const std::string py = test::python_with_meshio();
  if (py.empty()) GTEST_SKIP() << "python3-meshio is not installed";
  const test::TempDir dir("su2_meshio");
  const Mesh2 mesh = test::square_mesh(4);
  write_su2(dir / "m.su2", mesh);
  // meshio 5 reads SU2 marker tags as integers (1, 2, ... in file order) and warns with the names.
  const std::string script =
      "import meshio, collections\n"
      "m = meshio.read('" + (dir / "m.su2").string() + "')\n"
      "print('points', len(m.points))\n"
      "for b, t in zip(m.cells, m.cell_data['su2:tag']):\n"
      "    print(b.type, len(b.data), dict(sorted(collections.Counter(t.tolist()).items())))\n";
  test::write_text(dir / "check.py", script);
  const auto [code, out] = test::run(py + " " + (dir / "check.py").string());
  ASSERT_EQ(code, 0) << out;
  EXPECT_TRUE(contains(out, "points 25")) << out;
  EXPECT_TRUE(contains(out, "triangle 32 {0: 32}")) << out;
  EXPECT_TRUE(contains(out, "line 16 {1: 4, 2: 4, 3: 4, 4: 4}")) << out;
  for (const char* name : {"bottom", "right", "top", "left"})
    EXPECT_TRUE(contains(out, std::string(" ") + name + " will be replaced")) << out;  // meshio saw each name
}

TEST(Su2, AcceptsVariantsOfTheFormat) {
  const test::TempDir dir("su2_variants");
  // No index columns, NPOIN with a second count, comments, blank lines, CW triangle, FFD keywords.
  test::write_text(dir / "v.su2",
                   "% comment\nNDIME=2\n\nNELEM= 2\n5 0 2 1\n5 0 3 2\nNPOIN= 4 4\n0 0\n1 0\n1 1\n0 1\n"
                   "NMARK= 1\nMARKER_TAG= far field\nMARKER_ELEMS= 4\n3 0 1\n3 1 2\n3 2 3\n3 3 0\nFFD_NBOX= 0\n");
  const Su2Mesh m = read_su2(dir / "v.su2");
  ASSERT_EQ(m.dim, 2);
  EXPECT_EQ(m.mesh2.num_points(), 4);
  EXPECT_EQ(m.mesh2.tri2vert, (std::vector<Index>{0, 1, 2, 0, 2, 3}));  // made CCW
  EXPECT_EQ(m.mesh2.marker_names, std::vector<std::string>{"far field"});
  EXPECT_EQ(m.mesh2.num_boundary_edges(), 4);
  // Written back, the name becomes one SU2 word.
  write_su2(dir / "w.su2", m.mesh2);
  EXPECT_TRUE(contains(test::read_text(dir / "w.su2"), "MARKER_TAG= far_field\n"));
}

struct BadCase {
  const char* name;
  std::string text;
  const char* line;     // ":<line>:" expected in the message
  const char* message;  // a part of the message
};

TEST(Su2, BadInputNamesFileAndLine) {
  const test::TempDir dir("su2_bad");
  const std::string good_head = "NDIME= 2\nNELEM= 2\n5 0 1 2\n5 0 2 3\nNPOIN= 4\n0 0\n1 0\n1 1\n0 1\n";
  const BadCase cases[] = {
      {"truncated_points", "NDIME= 2\nNELEM= 2\n5 0 1 2\n5 0 2 3\nNPOIN= 4\n0 0\n1 0\n", ":7:", "truncated"},
      {"truncated_elems", "NDIME= 2\nNELEM= 3\n5 0 1 2\n", ":3:", "truncated"},
      {"too_few_elems", "NDIME= 2\nNELEM= 3\n5 0 1 2\n5 0 2 3\nNPOIN= 4\n0 0\n1 0\n1 1\n0 1\n", ":5:",
       "announces 3 elements, but the section ends after 2"},
      {"too_many_elems", "NDIME= 2\nNELEM= 1\n5 0 1 2\n5 0 2 3\nNPOIN= 4\n0 0\n1 0\n1 1\n0 1\n", ":4:",
       "more lines than the section's count"},
      {"quad", "NDIME= 2\nNELEM= 1\n9 0 1 2 3\nNPOIN= 4\n0 0\n1 0\n1 1\n0 1\n", ":3:", "quadrilateral"},
      {"unknown_type", "NDIME= 2\nNELEM= 1\n77 0 1 2\n", ":3:", "unknown SU2 element type 77"},
      {"bad_index", "NDIME= 2\nNELEM= 1\n5 0 1 9\nNPOIN= 3\n0 0\n1 0\n1 1\n", ":3:", "uses point 9"},
      {"bad_number", "NDIME= 2\nNELEM= 1\n5 0 1 2\nNPOIN= 3\n0 0\n1 x\n1 1\n", ":6:", "'x'"},
      {"missing_marker", good_head + "NMARK= 2\nMARKER_TAG= a\nMARKER_ELEMS= 1\n3 0 1\n", ":13:",
       "MARKER_TAG= for marker 2 of NMARK= 2"},
      {"marker_count", good_head + "NMARK= 1\nMARKER_TAG= a\nMARKER_ELEMS= 3\n3 0 1\n3 1 2\n", ":14:",
       "truncated"},
      {"wrong_marker_type", good_head + "NMARK= 1\nMARKER_TAG= a\nMARKER_ELEMS= 1\n5 0 1 2\n", ":13:",
       "only lines (type 3)"},
      {"ndime", "NDIME= 4\n", ":1:", "NDIME= 4"},
  };
  for (const BadCase& c : cases) {
    const auto path = dir / (std::string(c.name) + ".su2");
    test::write_text(path, c.text);
    const std::string e = error_of([&] { read_su2(path); });
    EXPECT_TRUE(contains(e, path.string() + c.line)) << c.name << ": " << e;
    EXPECT_TRUE(contains(e, c.message)) << c.name << ": " << e;
  }
}

}  // namespace
}  // namespace rebay
