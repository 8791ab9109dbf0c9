// The single entry point: write_mesh / read_mesh / convert_mesh dispatching on the extension.
#include <set>

#include "io/mesh_formats.hpp"
#include "io_test_util.hpp"

namespace rebay {
namespace {

using test::contains;
using test::error_of;

// Boundary edges as a set of (sorted vertex pair, marker name), independent of order and direction.
std::set<std::tuple<Index, Index, std::string>> edges_of(const Mesh2& m) {
  std::set<std::tuple<Index, Index, std::string>> out;
  for (Index e = 0; e < m.num_boundary_edges(); ++e) {
    const Index a = m.bedge2vert[2 * e], b = m.bedge2vert[2 * e + 1];
    out.emplace(std::min(a, b), std::max(a, b), m.marker_names[m.bedge2marker[e]]);
  }
  return out;
}

TEST(MeshFormats, FormatNamesAndExtensions) {
  EXPECT_EQ(parse_mesh_format("VTU"), MeshFormat::Vtu);
  EXPECT_EQ(parse_mesh_format("su2"), MeshFormat::Su2);
  EXPECT_EQ(parse_mesh_format("msh"), MeshFormat::Gmsh);
  EXPECT_EQ(parse_mesh_format("msh-binary"), MeshFormat::GmshBinary);
  EXPECT_EQ(mesh_format_from_extension("a/b.Msh"), MeshFormat::Gmsh);
  EXPECT_EQ(mesh_format_extension(MeshFormat::GmshBinary), ".msh");
  const std::string e = error_of([] { parse_mesh_format("cgns"); });
  EXPECT_EQ(parse_mesh_format("msh22"), MeshFormat::Gmsh22);
  EXPECT_TRUE(contains(e, "'cgns'") && contains(e, "vtu, su2, msh, msh-binary, msh22")) << e;
  const std::string x = error_of([] { mesh_format_from_extension("mesh.stl"); });
  EXPECT_TRUE(contains(x, "mesh.stl") && contains(x, ".vtu, .su2 or .msh")) << x;
}

TEST(MeshFormats, ConvertChainKeepsMeshMarkersAndFields) {
  const test::TempDir dir("formats_chain");
  const Mesh2 mesh = test::square_mesh(6);
  MeshFields fields;
  std::vector<double> h;
  for (const Vec2& p : mesh.points) h.push_back(0.1 + p.x());
  fields.point_fields.push_back(Field::scalar("h", h));
  write_mesh(dir / "start.vtu", mesh, fields);
  // vtu -> msh (ASCII) -> su2 -> msh (binary, by name) -> vtu
  convert_mesh(dir / "start.vtu", dir / "a.msh");
  convert_mesh(dir / "a.msh", dir / "b.su2");
  convert_mesh(dir / "b.su2", dir / "c.msh", MeshFormat::GmshBinary);
  convert_mesh(dir / "c.msh", dir / "d.vtu");
  convert_mesh(dir / "start.vtu", dir / "e.msh", MeshFormat::Gmsh22);
  for (const char* name : {"start.vtu", "a.msh", "b.su2", "c.msh", "d.vtu", "e.msh"}) {
    SCOPED_TRACE(name);
    const MeshData d = read_mesh(dir / name);
    ASSERT_EQ(d.dim, 2);
    EXPECT_EQ(d.mesh2.points, mesh.points);
    EXPECT_EQ(d.mesh2.tri2vert, mesh.tri2vert);
    EXPECT_EQ(edges_of(d.mesh2), edges_of(mesh));
    const std::string n = name;
    if (n == "a.msh" || n == "start.vtu" || n == "e.msh") {  // the SU2 step drops fields
      ASSERT_EQ(d.fields.point_fields.size(), 1u);
      EXPECT_EQ(d.fields.point_fields[0].real(), h);
    }
  }
  EXPECT_TRUE(read_mesh(dir / "d.vtu").fields.empty());
  // The binary file is binary.
  EXPECT_TRUE(contains(test::read_text(dir / "c.msh"), "4.1 1 8"));
}

TEST(MeshFormats, Convert3D) {
  const test::TempDir dir("formats_3d");
  const Mesh3 cube = test::cube_mesh(2);
  write_mesh(dir / "c.su2", cube);
  convert_mesh(dir / "c.su2", dir / "c.msh");
  convert_mesh(dir / "c.msh", dir / "c.vtu");
  const MeshData d = read_mesh(dir / "c.vtu");
  ASSERT_EQ(d.dim, 3);
  EXPECT_EQ(d.mesh3.points, cube.points);
  EXPECT_EQ(d.mesh3.tet2vert, cube.tet2vert);
  EXPECT_EQ(d.mesh3.num_boundary_faces(), cube.num_boundary_faces());
  EXPECT_EQ(d.mesh3.marker_names, cube.marker_names);
}

TEST(MeshFormats, GmshMadeMeshToSu2KeepsPhysicalNames) {
  const test::TempDir dir("formats_gmsh");
  const auto geo = std::filesystem::path(REBAY_SOURCE_DIR) / "tests/io/data/square_hole.geo";
  const auto [code, out] = test::run("gmsh -2 -format msh22 " + geo.string() + " -o " + (dir / "g.msh").string());
  ASSERT_EQ(code, 0) << out;
  convert_mesh(dir / "g.msh", dir / "g.su2");
  const MeshData g = read_mesh(dir / "g.msh");
  const MeshData s = read_mesh(dir / "g.su2");
  EXPECT_EQ(s.mesh2.marker_names, (std::vector<std::string>{"farfield", "wall"}));
  EXPECT_EQ(s.mesh2.points, g.mesh2.points);
  EXPECT_EQ(s.mesh2.tri2vert, g.mesh2.tri2vert);
  EXPECT_EQ(edges_of(s.mesh2), edges_of(g.mesh2));
  const std::string text = test::read_text(dir / "g.su2");
  EXPECT_TRUE(contains(text, "MARKER_TAG= farfield\n") && contains(text, "MARKER_TAG= wall\n"));
}

TEST(MeshFormats, FailedWritesLeaveNoFile) {
  const test::TempDir dir("formats_fail");
  Mesh2 bad = test::square_mesh(2);
  bad.bedge2marker[0] = 7;  // no such marker
  for (const char* name : {"x.su2", "x.msh"}) {
    const std::string e = error_of([&] { write_mesh(dir / name, bad); });
    EXPECT_TRUE(contains(e, name) && contains(e, "marker 7")) << e;
  }
  MeshFields wrong;
  wrong.cell_fields.push_back(Field::scalar("rho", {1.0}));
  for (const char* name : {"y.vtu", "y.msh"}) EXPECT_THROW(write_mesh(dir / name, test::square_mesh(2), wrong), Error);
  EXPECT_THROW(convert_mesh(dir / "none.vtu", dir / "z.su2"), Error);
  EXPECT_THROW(convert_mesh(dir / "none.vtu", dir / "z.obj"), Error);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace rebay
