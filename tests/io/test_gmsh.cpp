// Gmsh .msh: round trips (ASCII and binary), Gmsh itself and meshio as independent readers, Gmsh-made
// boundary and 2D meshes (MSH 4.1 and 2.2, ASCII and binary) read by rebay, and bad input.
#include <cmath>
#include <set>

#include "io/boundary_domain.hpp"
#include "io/gmsh_reader.hpp"
#include "io/su2_reader.hpp"
#include "io/su2_writer.hpp"
#include "rebay/mesher.hpp"
#include "io/gmsh_writer.hpp"
#include "io_test_util.hpp"

namespace rebay {
namespace {

using test::contains;
using test::error_of;

const std::filesystem::path kGeo = std::filesystem::path(REBAY_SOURCE_DIR) / "tests/io/data/square_hole.geo";

MeshFields point_and_cell_fields(const Mesh2& m) {
  MeshFields f;
  std::vector<double> h;
  std::vector<Vec2> vel;
  for (const Vec2& p : m.points) {
    h.push_back(0.05 + 0.1 * p.x() * p.y());
    vel.emplace_back(p.x(), 2.0 * p.y());
  }
  f.point_fields.push_back(Field::scalar("h", h));
  f.point_fields.push_back(Field::vectors("velocity", vel));
  std::vector<double> area(static_cast<std::size_t>(m.num_triangles()));
  for (std::size_t t = 0; t < area.size(); ++t) area[t] = 1.0 / static_cast<double>(t + 3);
  f.cell_fields.push_back(Field::scalar("indicator", area));
  return f;
}

// The file names of the three variants written: 4.1 ASCII, 4.1 binary, 2.2 ASCII.
const char* const kVariantNames[3] = {"v41.msh", "v41_binary.msh", "v22.msh"};

// Runs gmsh; returns its output, failing the test if it fails.
std::string gmsh(const std::string& args) {
  const auto [code, out] = test::run("gmsh " + args);
  EXPECT_EQ(code, 0) << "gmsh " << args << "\n" << out;
  return out;
}

TEST(Gmsh, RoundTrip2DAsciiAndBinary) {
  const test::TempDir dir("msh_round");
  const Mesh2 mesh = test::square_mesh(5);
  const MeshFields fields = point_and_cell_fields(mesh);
  for (int variant = 0; variant < 3; ++variant) {  // 4.1 ASCII, 4.1 binary, 2.2 ASCII
    const bool binary = variant == 1;
    const auto path = dir / kVariantNames[variant];
    write_gmsh(path, mesh, fields, GmshWriteOptions{binary, "fluid", variant == 2});
    const GmshMesh msh = read_gmsh(path);
    EXPECT_EQ(msh.version, variant == 2 ? 2.2 : 4.1);
    EXPECT_EQ(msh.binary, binary);
    MeshFields back_fields;
    const Mesh2 back = gmsh_to_mesh2(msh, &back_fields);
    EXPECT_EQ(back.points, mesh.points);
    EXPECT_EQ(back.tri2vert, mesh.tri2vert);
    EXPECT_EQ(back.bedge2vert, mesh.bedge2vert);
    EXPECT_EQ(back.bedge2marker, mesh.bedge2marker);
    EXPECT_EQ(back.marker_names, mesh.marker_names);
    ASSERT_EQ(back_fields.point_fields.size(), 2u);
    EXPECT_EQ(back_fields.point_fields[0].name, "h");
    EXPECT_EQ(back_fields.point_fields[0].real(), fields.point_fields[0].real());
    const Field& vel = back_fields.point_fields[1];
    ASSERT_EQ(vel.components, 3);  // Gmsh vectors have 3 components
    for (Index i = 0; i < mesh.num_points(); ++i) {
      EXPECT_EQ(vel.real()[3 * i], mesh.points[i].x());
      EXPECT_EQ(vel.real()[3 * i + 1], 2.0 * mesh.points[i].y());
      EXPECT_EQ(vel.real()[3 * i + 2], 0.0);
    }
    ASSERT_EQ(back_fields.cell_fields.size(), 1u);
    EXPECT_EQ(back_fields.cell_fields[0].real(), fields.cell_fields[0].real());
    // The physical names include the domain.
    std::set<std::string> names;
    for (const auto& p : msh.physical_names) names.insert(std::to_string(p.dim) + ":" + p.name);
    EXPECT_EQ(names, (std::set<std::string>{"1:bottom", "1:right", "1:top", "1:left", "2:fluid"}));
  }
}

TEST(Gmsh, RoundTrip3D) {
  const test::TempDir dir("msh_3d");
  const Mesh3 mesh = test::cube_mesh(2);
  for (bool binary : {false, true}) {
    const auto path = dir / (binary ? "b.msh" : "a.msh");
    write_gmsh(path, mesh, {}, GmshWriteOptions{binary, "domain", false});
    const Mesh3 back = gmsh_to_mesh3(read_gmsh(path));
    EXPECT_EQ(back.points, mesh.points);
    EXPECT_EQ(back.tet2vert, mesh.tet2vert);
    EXPECT_EQ(back.num_boundary_faces(), mesh.num_boundary_faces());
    EXPECT_EQ(back.marker_names, mesh.marker_names);
    std::multiset<std::pair<std::array<Index, 3>, Index>> a, b;
    for (Index f = 0; f < mesh.num_boundary_faces(); ++f) {
      a.insert({{mesh.bface2vert[3 * f], mesh.bface2vert[3 * f + 1], mesh.bface2vert[3 * f + 2]}, mesh.bface2marker[f]});
      b.insert({{back.bface2vert[3 * f], back.bface2vert[3 * f + 1], back.bface2vert[3 * f + 2]}, back.bface2marker[f]});
    }
    EXPECT_EQ(a, b);
    const std::string out = gmsh("-check " + path.string());
    EXPECT_TRUE(contains(out, "48 elements") || contains(out, "96 elements")) << out;
    EXPECT_FALSE(contains(out, "Error")) << out;
    EXPECT_FALSE(contains(out, "Warning")) << out;
  }
}

TEST(Gmsh, GmshCheckAcceptsOurFiles) {
  const test::TempDir dir("msh_check");
  const Mesh2 mesh = test::square_mesh(4);
  for (int variant = 0; variant < 3; ++variant) {  // 4.1 ASCII, 4.1 binary, 2.2 ASCII
    const bool binary = variant == 1;
    const auto path = dir / kVariantNames[variant];
    write_gmsh(path, mesh, point_and_cell_fields(mesh), GmshWriteOptions{binary, "domain", variant == 2});
    const std::string out = gmsh("-check " + path.string());
    EXPECT_TRUE(contains(out, "25 nodes")) << out;
    EXPECT_TRUE(contains(out, "48 elements")) << out;  // 32 triangles + 16 lines
    EXPECT_TRUE(contains(out, "Done checking mesh coherence")) << out;
    EXPECT_FALSE(contains(out, "Error")) << out;
    EXPECT_FALSE(contains(out, "Warning")) << out;
    // Gmsh reads it and saves it again (with our physical groups) in MSH 2.2.
    const auto again = dir / (std::string("again_") + kVariantNames[variant]);
    gmsh(path.string() + " -save -format msh22 -o " + again.string());
    const Mesh2 back = gmsh_to_mesh2(read_gmsh(again));
    EXPECT_EQ(back.num_points(), mesh.num_points());
    EXPECT_EQ(back.num_triangles(), mesh.num_triangles());
    EXPECT_EQ(back.num_boundary_edges(), mesh.num_boundary_edges());
    EXPECT_EQ(back.marker_names, mesh.marker_names);
  }
}

TEST(Gmsh, MeshioReadsPointsCellsNamesAndData) {
  const std::string py = test::python_with_meshio();
  if (py.empty()) GTEST_SKIP() << "python3-meshio is not installed";
  const test::TempDir dir("msh_meshio");
  const Mesh2 mesh = test::square_mesh(4);
  for (int variant = 0; variant < 3; ++variant) {  // 4.1 ASCII, 4.1 binary, 2.2 ASCII
    const bool binary = variant == 1;
    const auto path = dir / kVariantNames[variant];
    // (meshio 5.0 cannot read $ElementData in MSH 2.2 files at all, Gmsh's own included: it splits
    // the values by the length of its (type, cells) tuples; so only point data for 2.2.)
    MeshFields fields = point_and_cell_fields(mesh);
    if (variant == 2) fields.cell_fields.clear();
    write_gmsh(path, mesh, fields, GmshWriteOptions{binary, "domain", variant == 2});
    const std::string script =
        "import meshio\n"
        "m = meshio.read('" + path.string() + "')\n"
        "print('points', len(m.points))\n"
        "for b in m.cells: print('cells', b.type, len(b.data))\n"
        "for k in sorted(m.field_data): print('name', k, list(m.field_data[k]))\n"
        "for k in sorted(m.cell_sets): print('set', k, sum(len(x) for x in m.cell_sets[k] if x is not None))\n"
        "import collections\n"
        "for b, t in zip(m.cells, m.cell_data['gmsh:physical']):\n"
        "    print('physical', b.type, dict(sorted(collections.Counter(t.tolist()).items())))\n"
        "print('h', m.point_data['h'].shape, m.point_data['h'][7])\n";
    test::write_text(dir / "check.py", script);
    const auto [code, out] = test::run(py + " " + (dir / "check.py").string());
    ASSERT_EQ(code, 0) << out;
    EXPECT_TRUE(contains(out, "points 25")) << out;
    EXPECT_TRUE(contains(out, "cells triangle 32")) << out;
    EXPECT_TRUE(contains(out, variant == 2 ? "cells line 16" : "cells line 4")) << out;  // 4.1: a block per curve
    EXPECT_TRUE(contains(out, "name bottom [1, 1]")) << out;
    EXPECT_TRUE(contains(out, "name left [4, 1]")) << out;
    EXPECT_TRUE(contains(out, "name domain [5, 2]")) << out;
    if (variant == 2) {
      EXPECT_TRUE(contains(out, "physical line {1: 4, 2: 4, 3: 4, 4: 4}")) << out;
    } else {
      for (int k = 1; k <= 4; ++k)
        EXPECT_TRUE(contains(out, "physical line {" + std::to_string(k) + ": 4}")) << out;
    }
    EXPECT_TRUE(contains(out, "physical triangle {5: 32}")) << out;
    if (variant != 2) {  // meshio builds named cell sets from MSH 4.1 only
      EXPECT_TRUE(contains(out, "set top 4")) << out;
      EXPECT_TRUE(contains(out, "set domain 32")) << out;
    }
    EXPECT_TRUE(contains(out, "h (25,)")) << out;
  }
}

// A boundary made by Gmsh (gmsh -1) in each format it writes, read as closed curves.
TEST(Gmsh, GmshMadeBoundaryMeshAsClosedCurves) {
  const test::TempDir dir("msh_boundary");
  for (const char* format : {"msh41", "msh22"}) {
    for (bool binary : {false, true}) {
      const auto path = dir / (std::string(format) + (binary ? "_bin" : "") + ".msh");
      gmsh("-1 -format " + std::string(format) + (binary ? " -bin " : " ") + kGeo.string() + " -o " + path.string());
      const BoundaryCurves2 b = read_gmsh_boundary(path);
      SCOPED_TRACE(path.string());
      EXPECT_EQ(b.marker_names, (std::vector<std::string>{"farfield", "wall"}));
      ASSERT_EQ(b.loop2vert.size(), 2u);
      for (std::size_t k = 0; k < 2; ++k) {
        const auto& loop = b.loop2vert[k];
        const auto& markers = b.loop_edge2marker[k];
        ASSERT_EQ(loop.size(), markers.size());
        // Each loop is one physical curve: all four sides, or the whole circle.
        EXPECT_EQ(std::set<Index>(markers.begin(), markers.end()).size(), 1u);
        const bool wall = markers[0] == 1;
        for (Index v : loop) {
          const Vec2& p = b.points[v];
          if (wall) EXPECT_NEAR(p.norm(), 0.5, 1e-12);
          else EXPECT_NEAR(std::max(std::abs(p.x()), std::abs(p.y())), 2.0, 1e-12);
        }
        // Consecutive loop points are mesh edges of about the size the .geo asks for.
        for (std::size_t i = 0; i < loop.size(); ++i) {
          const double len = (b.points[loop[(i + 1) % loop.size()]] - b.points[loop[i]]).norm();
          EXPECT_LT(len, wall ? 0.2 : 0.6);
          EXPECT_GT(len, 0.0);
        }
        EXPECT_GE(loop.size(), wall ? 20u : 30u);
      }
      EXPECT_EQ(static_cast<std::size_t>(b.num_edges()), b.points.size());  // closed loops
    }
  }
}

// The end-to-end case: a boundary made by Gmsh, meshed by rebay, written as SU2 with the
// physical curves as markers, read back.
TEST(Gmsh, GmshBoundaryMeshedByRebayKeepsMarkers) {
  const test::TempDir dir("msh_meshed");
  gmsh("-1 -format msh41 " + kGeo.string() + " -o " + (dir / "b.msh").string());
  const BoundaryCurves2 curves = read_gmsh_boundary(dir / "b.msh");
  for (bool keep : {false, true}) {
    SCOPED_TRACE(keep ? "keep all vertices" : "re-sampled");
    const Domain domain = boundary_to_domain(curves, BoundaryToDomainOptions{30.0, keep});
    ASSERT_EQ(domain.loops.size(), 2u);
    EXPECT_EQ(domain.loops[0].name, "farfield");  // the outer loop first
    EXPECT_EQ(domain.loops[0].pieces.size(), keep ? curves.loop2vert[0].size() : 4u);  // split at the corners
    const UniformSizeField size(0.25);
    const Mesh2 mesh = to_mesh2(generate_mesh(domain, size, MesherOptions{}));
    write_su2(dir / "m.su2", mesh);
    const Mesh2 back = read_su2(dir / "m.su2").mesh2;
    ASSERT_EQ(back.marker_names.size(), 2u);
    std::size_t wall = 0, farfield = 0;
    for (Index e = 0; e < back.num_boundary_edges(); ++e) {
      const std::string& name = back.marker_names[back.bedge2marker[e]];
      const Vec2& a = back.points[back.bedge2vert[2 * e]];
      if (name == "wall") {
        ++wall;
        EXPECT_NEAR(a.norm(), 0.5, 0.01);  // on the file's polygon inscribed in the circle
      } else {
        ASSERT_EQ(name, "farfield");
        ++farfield;
        EXPECT_NEAR(std::max(std::abs(a.x()), std::abs(a.y())), 2.0, 1e-12);
      }
    }
    EXPECT_GE(farfield, 4u * 16u);  // 16 / 0.25 per side at least roughly
    EXPECT_GE(wall, keep ? curves.loop2vert[1].size() : 12u);
    EXPECT_GT(back.num_triangles(), 300);
  }
}

// A 2D mesh made by Gmsh (gmsh -2): triangles with the boundary markers of its physical curves.
TEST(Gmsh, GmshMade2DMeshWithMarkers) {
  const test::TempDir dir("msh_2d");
  for (const char* format : {"msh41", "msh22"}) {
    for (bool binary : {false, true}) {
      const auto path = dir / (std::string(format) + (binary ? "_bin" : "") + ".msh");
      gmsh("-2 -format " + std::string(format) + (binary ? " -bin " : " ") + kGeo.string() + " -o " + path.string());
      SCOPED_TRACE(path.string());
      const Mesh2 m = gmsh_to_mesh2(read_gmsh(path));
      EXPECT_GT(m.num_triangles(), 100);
      EXPECT_EQ(m.marker_names, (std::vector<std::string>{"farfield", "wall"}));
      // Euler's formula for a domain with one hole: V - E + F = 0 (F = triangles).
      const Index boundary = m.num_boundary_edges();
      const Index edges = (3 * m.num_triangles() + boundary) / 2;
      EXPECT_EQ(m.num_points() - edges + m.num_triangles(), 0);
      // Boundary edges have the domain on their left: the outer square runs CCW, the hole CW.
      double outer = 0.0, hole = 0.0;
      for (Index e = 0; e < boundary; ++e) {
        const Vec2& a = m.points[m.bedge2vert[2 * e]];
        const Vec2& b = m.points[m.bedge2vert[2 * e + 1]];
        (m.bedge2marker[e] == 0 ? outer : hole) += a.x() * b.y() - a.y() * b.x();
      }
      EXPECT_NEAR(outer / 2, 16.0, 1e-9);
      EXPECT_LT(hole / 2, -0.7);  // about -pi/4 for the polygon inscribed in the circle
    }
  }
}

TEST(Gmsh, NodeDataAsBackgroundMesh) {
  const test::TempDir dir("msh_bg");
  // A Gmsh-made mesh, saved again by rebay with a size view, read back as a background mesh.
  gmsh("-2 -format msh41 " + kGeo.string() + " -o " + (dir / "m.msh").string());
  const Mesh2 m = gmsh_to_mesh2(read_gmsh(dir / "m.msh"));
  MeshFields f;
  std::vector<double> h;
  for (const Vec2& p : m.points) h.push_back(0.02 + 0.1 * p.norm());
  f.point_fields.push_back(Field::scalar("h", h));
  write_gmsh(dir / "bg.msh", m, f);
  MeshFields back;
  const Mesh2 bg = gmsh_to_mesh2(read_gmsh(dir / "bg.msh"), &back);
  ASSERT_EQ(back.point_fields.size(), 1u);
  EXPECT_EQ(back.point_fields[0].real(), h);
  EXPECT_EQ(bg.points, m.points);
  // Gmsh reads the view too.
  const std::string out = gmsh("-check " + (dir / "bg.msh").string());
  EXPECT_FALSE(contains(out, "Error")) << out;
}

struct BadMsh {
  const char* name;
  std::string text;
  const char* line;
  const char* message;
  bool boundary;  // read as a boundary (else as a 2D mesh)
};

TEST(Gmsh, BadInputNamesFileAndLine) {
  const test::TempDir dir("msh_bad");
  const std::string head41 = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  const std::string nodes41 =
      "$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n$EndNodes\n";  // lines 4-15
  const std::string tris41 = "$Elements\n1 2 1 2\n2 1 2 2\n1 1 2 3\n2 1 3 4\n$EndElements\n";  // 16-21
  const std::string head22 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  const std::string nodes22 = "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n$EndNodes\n";  // lines 4-10
  const BadMsh cases[] = {
      {"no_1d_41", head41 + nodes41 + tris41, ":16:", "no 1D elements", true},
      {"no_1d_22", head22 + nodes22 + "$Elements\n1\n1 2 2 0 1 1 2 3\n$EndElements\n", ":11:", "no 1D elements", true},
      {"unknown_type_41", head41 + nodes41 + "$Elements\n1 1 1 1\n2 1 200 1\n1 1 2 3\n$EndElements\n", ":18:",
       "unknown element type 200", false},
      {"quad_22", head22 + nodes22 + "$Elements\n1\n1 3 2 0 1 1 2 3 4\n$EndElements\n", ":13:",
       "element type 3 (4-node quadrangle) is not supported", false},
      {"node_count_41", head41 + "$Nodes\n1 5 1 5\n2 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n$EndNodes\n", ":14:",
       "announces 5 nodes, its blocks hold 4", false},
      {"element_count_41", head41 + nodes41 + "$Elements\n1 3 1 3\n2 1 2 3\n1 1 2 3\n2 1 3 4\n$EndElements\n", ":21:",
       "announces 3 elements, but ends after 2", false},
      {"element_count_22", head22 + nodes22 + "$Elements\n1\n1 2 2 0 1 1 2 3\n2 2 2 0 1 1 3 4\n$EndElements\n",
       ":14:", "expected $EndElements, found '2'", false},
      {"physical_count", head41 + "$PhysicalNames\n2\n1 1 \"wall\"\n$EndPhysicalNames\n", ":7:", "the section ends before its counts say",
       false},
      {"truncated_nodes", head41 + "$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0", ":12:", "truncated", false},
      {"truncated_elements", head41 + nodes41 + "$Elements\n1 2 1 2\n2 1 2 2\n1 1 2 3\n", ":19:", "truncated", false},
      {"unknown_node", head41 + nodes41 + "$Elements\n1 1 1 1\n2 1 2 1\n1 1 2 7\n$EndElements\n", ":19:",
       "node 7, which $Nodes does not define", false},
      {"version", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", ":2:", "version 3 is not supported", false},
      {"not_msh", "hello\n", ":1:", "must start with $MeshFormat", false},
      {"open_curve", head41 + nodes41 + "$Elements\n1 2 1 2\n1 1 1 2\n1 1 2\n2 2 3\n$EndElements\n", "", "closed curves",
       true},
  };
  for (const BadMsh& c : cases) {
    const auto path = dir / (std::string(c.name) + ".msh");
    test::write_text(path, c.text);
    const std::string e = error_of([&] {
      if (c.boundary) read_gmsh_boundary(path);
      else gmsh_to_mesh2(read_gmsh(path));
    });
    EXPECT_TRUE(contains(e, path.string() + c.line)) << c.name << ": " << e;
    EXPECT_TRUE(contains(e, c.message)) << c.name << ": " << e;
  }
  // A truncated binary file (cut inside $Nodes) names the line and the byte.
  const Mesh2 mesh = test::square_mesh(3);
  write_gmsh(dir / "full.msh", mesh, {}, GmshWriteOptions{true, "domain", false});
  const std::string full = test::read_text(dir / "full.msh");
  const std::size_t cut = full.find("$Nodes") + 100;
  test::write_text(dir / "cut.msh", full.substr(0, cut));
  const std::string e = error_of([&] { read_gmsh(dir / "cut.msh"); });
  EXPECT_TRUE(contains(e, (dir / "cut.msh").string() + ":")) << e;
  EXPECT_TRUE(contains(e, "(byte ")) << e;
  EXPECT_TRUE(contains(e, "truncated")) << e;
}

}  // namespace
}  // namespace rebay
