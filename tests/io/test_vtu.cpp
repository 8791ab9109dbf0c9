// VTU and PVD: rebay's writer read back by VTK's own reader (independent of rebay's reader), and
// rebay's reader on rebay's and on foreign files.
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkXMLUtilities.h>

#include "io/field_checks.hpp"
#include "io_test_util.hpp"
#include "vtk/pvd_writer.hpp"
#include "vtk/vtu_reader.hpp"
#include "vtk/vtu_writer.hpp"

namespace rebay {
namespace {

using test::contains;
using test::error_of;

MeshFields sample_fields(const Mesh2& m) {
  MeshFields f;
  std::vector<double> h, rho;
  std::vector<Vec2> vel;
  std::vector<std::int32_t> status;
  for (Index i = 0; i < m.num_points(); ++i) {
    const Vec2& p = m.points[i];
    h.push_back(0.1 + 0.05 * p.x() + 1e-17 * i);
    vel.emplace_back(p.y(), -p.x());
    status.push_back(i % 3 - 1);
  }
  for (Index t = 0; t < m.num_triangles(); ++t) rho.push_back(1.0 + 0.001 * t);
  f.point_fields.push_back(Field::scalar("h", h));
  f.point_fields.push_back(Field::vectors("velocity", vel));
  f.point_fields.push_back(Field::integers("status", status));
  f.cell_fields.push_back(Field::scalar("density", rho));
  std::vector<std::int32_t> cell_id(static_cast<std::size_t>(m.num_triangles()));
  for (std::size_t t = 0; t < cell_id.size(); ++t) cell_id[t] = static_cast<std::int32_t>(t * 7);
  f.cell_fields.push_back(Field::integers("cell_id", cell_id));
  return f;
}

vtkSmartPointer<vtkUnstructuredGrid> vtk_read(const std::filesystem::path& p) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(p.string().c_str());
  reader->Update();
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  return grid;
}

TEST(Vtu, VtkReaderSeesMeshMarkersAndNamedArrays) {
  const test::TempDir dir("vtu_vtk");
  const Mesh2 mesh = test::square_mesh(5);
  const MeshFields fields = sample_fields(mesh);
  write_vtu(dir / "m.vtu", mesh, fields);
  EXPECT_TRUE(contains(test::read_text(dir / "m.vtu"), "vtkZLibDataCompressor"));
  EXPECT_TRUE(contains(test::read_text(dir / "m.vtu"), "format=\"appended\""));

  auto grid = vtk_read(dir / "m.vtu");
  ASSERT_EQ(grid->GetNumberOfPoints(), mesh.num_points());
  ASSERT_EQ(grid->GetNumberOfCells(), mesh.num_triangles());  // triangles only
  for (Index i = 0; i < mesh.num_points(); ++i) {
    double x[3];
    grid->GetPoint(i, x);
    EXPECT_EQ(x[0], mesh.points[i].x());
    EXPECT_EQ(x[1], mesh.points[i].y());
    EXPECT_EQ(x[2], 0.0);
  }
  vtkNew<vtkIdList> ids;
  for (Index t = 0; t < mesh.num_triangles(); ++t) {
    EXPECT_EQ(grid->GetCellType(t), VTK_TRIANGLE);
    grid->GetCellPoints(t, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 3);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(ids->GetId(j), mesh.tri2vert[3 * t + j]);
  }
  // Point arrays: boundary_marker, h (double), velocity (2 components), status (int).
  vtkPointData* pd = grid->GetPointData();
  vtkDataArray* bm = pd->GetArray("boundary_marker");
  ASSERT_NE(bm, nullptr);
  EXPECT_EQ(bm->GetDataType(), VTK_INT);
  const auto pm = mesh.point_markers();
  for (Index i = 0; i < mesh.num_points(); ++i) EXPECT_EQ(bm->GetTuple1(i), pm[i]);
  vtkDataArray* h = pd->GetArray("h");
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(h->GetDataType(), VTK_DOUBLE);
  for (Index i = 0; i < mesh.num_points(); ++i) EXPECT_EQ(h->GetTuple1(i), fields.point_fields[0].real()[i]);
  vtkDataArray* vel = pd->GetArray("velocity");
  ASSERT_NE(vel, nullptr);
  EXPECT_EQ(vel->GetNumberOfComponents(), 2);
  EXPECT_EQ(vel->GetComponent(3, 1), -mesh.points[3].x());
  vtkDataArray* status = pd->GetArray("status");
  ASSERT_NE(status, nullptr);
  EXPECT_EQ(status->GetDataType(), VTK_INT);
  EXPECT_EQ(status->GetTuple1(4), 4 % 3 - 1);
  // Cell arrays.
  vtkDataArray* rho = grid->GetCellData()->GetArray("density");
  ASSERT_NE(rho, nullptr);
  EXPECT_EQ(rho->GetTuple1(9), 1.0 + 0.001 * 9);
  ASSERT_NE(grid->GetCellData()->GetArray("cell_id"), nullptr);
  EXPECT_EQ(grid->GetCellData()->GetArray("cell_id")->GetTuple1(3), 21.0);
  // Field data: marker names and the exact boundary.
  auto* names = vtkStringArray::SafeDownCast(grid->GetFieldData()->GetAbstractArray("marker_names"));
  ASSERT_NE(names, nullptr);
  ASSERT_EQ(names->GetNumberOfValues(), 4);
  EXPECT_EQ(names->GetValue(0), "bottom");
  EXPECT_EQ(names->GetValue(3), "left");
  vtkDataArray* b2v = grid->GetFieldData()->GetArray("boundary_edge2vert");
  ASSERT_NE(b2v, nullptr);
  EXPECT_EQ(b2v->GetNumberOfTuples(), mesh.num_boundary_edges());
  EXPECT_EQ(b2v->GetNumberOfComponents(), 2);
}

TEST(Vtu, RoundTripThroughRebayReader) {
  const test::TempDir dir("vtu_round");
  const Mesh2 mesh = test::square_mesh(4);
  const MeshFields fields = sample_fields(mesh);
  for (bool ascii : {false, true}) {
    const auto path = dir / (ascii ? "a.vtu" : "b.vtu");
    write_vtu(path, mesh, fields, VtuOptions{!ascii, ascii});
    const VtuMesh back = read_vtu(path);
    ASSERT_EQ(back.dim, 2);
    EXPECT_EQ(back.mesh2.points, mesh.points);
    EXPECT_EQ(back.mesh2.tri2vert, mesh.tri2vert);
    EXPECT_EQ(back.mesh2.bedge2vert, mesh.bedge2vert);
    EXPECT_EQ(back.mesh2.bedge2marker, mesh.bedge2marker);
    EXPECT_EQ(back.mesh2.marker_names, mesh.marker_names);
    ASSERT_EQ(back.fields.point_fields.size(), 3u);  // boundary_marker is not returned
    EXPECT_EQ(back.fields.point_fields[0].name, "h");
    EXPECT_EQ(back.fields.point_fields[0].real(), fields.point_fields[0].real());
    EXPECT_EQ(back.fields.point_fields[1].components, 2);
    EXPECT_EQ(back.fields.point_fields[1].real(), fields.point_fields[1].real());
    ASSERT_TRUE(back.fields.point_fields[2].is_integer());
    EXPECT_EQ(back.fields.point_fields[2].integer(), fields.point_fields[2].integer());
    ASSERT_EQ(back.fields.cell_fields.size(), 2u);
    EXPECT_EQ(back.fields.cell_fields[0].real(), fields.cell_fields[0].real());
    EXPECT_EQ(back.fields.cell_fields[1].integer(), fields.cell_fields[1].integer());
  }
}

TEST(Vtu, BackgroundMeshArrayAndMissingArrayError) {
  const test::TempDir dir("vtu_bg");
  const Mesh2 mesh = test::square_mesh(3);
  write_vtu(dir / "bg.vtu", mesh, sample_fields(mesh));
  const VtuPointScalar bg = read_vtu_point_scalar(dir / "bg.vtu");
  EXPECT_EQ(bg.mesh.num_points(), mesh.num_points());
  ASSERT_EQ(bg.values.size(), mesh.points.size());
  EXPECT_DOUBLE_EQ(bg.values[1], 0.1 + 0.05 * mesh.points[1].x());

  const std::string e = error_of([&] { read_vtu_point_scalar(dir / "bg.vtu", "size"); });
  EXPECT_TRUE(contains(e, "bg.vtu")) << e;
  EXPECT_TRUE(contains(e, "'size'")) << e;
  EXPECT_TRUE(contains(e, "h, velocity, status")) << e;  // the arrays present
  EXPECT_TRUE(contains(e, "density")) << e;
  const std::string vec = error_of([&] { read_vtu_point_scalar(dir / "bg.vtu", "velocity"); });
  EXPECT_TRUE(contains(vec, "2 components")) << vec;
  const std::string none = error_of([&] { read_vtu(dir / "missing.vtu"); });
  EXPECT_TRUE(contains(none, "missing.vtu")) << none;
  test::write_text(dir / "junk.vtu", "<VTKFile type=\"UnstructuredGrid\"><oops");
  const std::string junk = error_of([&] { read_vtu(dir / "junk.vtu"); });
  EXPECT_TRUE(contains(junk, "junk.vtu")) << junk;
}

// A VTU not written by rebay: clockwise triangles, a point array "h", no field data.
TEST(Vtu, ForeignFileGetsOrientedAndABoundary) {
  const test::TempDir dir("vtu_foreign");
  const Mesh2 mesh = test::square_mesh(3);
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> pts;
  for (const Vec2& p : mesh.points) pts->InsertNextPoint(p.x(), p.y(), 0.0);
  grid->SetPoints(pts);
  for (Index t = 0; t < mesh.num_triangles(); ++t) {
    const vtkIdType v[3] = {mesh.tri2vert[3 * t], mesh.tri2vert[3 * t + 2], mesh.tri2vert[3 * t + 1]};  // CW
    grid->InsertNextCell(VTK_TRIANGLE, 3, v);
  }
  vtkNew<vtkDoubleArray> h;
  h->SetName("h");
  for (Index i = 0; i < mesh.num_points(); ++i) h->InsertNextValue(0.5);
  grid->GetPointData()->AddArray(h);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName((dir / "foreign.vtu").string().c_str());
  w->SetInputData(grid);
  ASSERT_EQ(w->Write(), 1);

  const VtuMesh back = read_vtu(dir / "foreign.vtu");
  ASSERT_EQ(back.dim, 2);
  EXPECT_EQ(back.mesh2.num_triangles(), mesh.num_triangles());
  // Oriented CCW again: each triangle equals the original up to rotation.
  for (Index t = 0; t < mesh.num_triangles(); ++t) {
    const Index* a = &back.mesh2.tri2vert[3 * t];
    const Index* b = &mesh.tri2vert[3 * t];
    const bool same = (a[0] == b[0] && a[1] == b[1]) || (a[0] == b[1] && a[1] == b[2]) || (a[0] == b[2] && a[1] == b[0]);
    EXPECT_TRUE(same) << "triangle " << t;
  }
  EXPECT_EQ(back.mesh2.num_boundary_edges(), mesh.num_boundary_edges());
  EXPECT_EQ(back.mesh2.marker_names, std::vector<std::string>{"boundary"});
  // Derived boundary edges have the domain on the left: each is a CCW edge of a triangle.
  for (Index e = 0; e < back.mesh2.num_boundary_edges(); ++e) {
    const Index a = back.mesh2.bedge2vert[2 * e], b = back.mesh2.bedge2vert[2 * e + 1];
    bool found = false;
    for (Index t = 0; t < back.mesh2.num_triangles() && !found; ++t)
      for (int k = 0; k < 3; ++k)
        found |= back.mesh2.tri2vert[3 * t + k] == a && back.mesh2.tri2vert[3 * t + (k + 1) % 3] == b;
    EXPECT_TRUE(found) << "edge " << e;
  }
}

TEST(Vtu, Mesh3RoundTripAndBoundaryFile) {
  const test::TempDir dir("vtu_3d");
  const Mesh3 mesh = test::cube_mesh(2);
  ASSERT_EQ(mesh.num_tets(), 48);
  ASSERT_EQ(mesh.num_boundary_faces(), 6 * 8);
  MeshFields fields;
  std::vector<double> h(mesh.points.size(), 0.25);
  fields.point_fields.push_back(Field::scalar("h", h));
  fields.point_fields.push_back(Field::vectors("x", mesh.points));
  write_vtu(dir / "cube.vtu", mesh, fields);
  auto grid = vtk_read(dir / "cube.vtu");
  EXPECT_EQ(grid->GetNumberOfCells(), 48);
  EXPECT_EQ(grid->GetCellType(0), VTK_TETRA);
  EXPECT_EQ(grid->GetPointData()->GetArray("x")->GetNumberOfComponents(), 3);

  const VtuMesh back = read_vtu(dir / "cube.vtu");
  ASSERT_EQ(back.dim, 3);
  EXPECT_EQ(back.mesh3.points, mesh.points);
  EXPECT_EQ(back.mesh3.tet2vert, mesh.tet2vert);
  EXPECT_EQ(back.mesh3.bface2vert, mesh.bface2vert);
  EXPECT_EQ(back.mesh3.bface2marker, mesh.bface2marker);
  EXPECT_EQ(back.mesh3.marker_names, mesh.marker_names);
  ASSERT_EQ(back.fields.point_fields.size(), 2u);

  write_boundary_vtu(dir / "cube_boundary.vtu", mesh);
  auto bgrid = vtk_read(dir / "cube_boundary.vtu");
  EXPECT_EQ(bgrid->GetNumberOfCells(), 48);
  EXPECT_EQ(bgrid->GetCellType(0), VTK_TRIANGLE);
  ASSERT_NE(bgrid->GetCellData()->GetArray("marker"), nullptr);

  const Mesh2 m2 = test::square_mesh(2);
  write_boundary_vtu(dir / "square_boundary.vtu", m2);
  auto lines = vtk_read(dir / "square_boundary.vtu");
  EXPECT_EQ(lines->GetNumberOfCells(), m2.num_boundary_edges());
  EXPECT_EQ(lines->GetCellType(0), VTK_LINE);
  EXPECT_EQ(lines->GetCellData()->GetArray("marker")->GetTuple1(m2.num_boundary_edges() - 1), 3.0);
}

TEST(Vtu, BadFieldsAreErrorsAndLeaveNoFile) {
  const test::TempDir dir("vtu_bad");
  const Mesh2 mesh = test::square_mesh(2);
  MeshFields short_field;
  short_field.point_fields.push_back(Field::scalar("h", {1.0, 2.0}));
  const std::string e = error_of([&] { write_vtu(dir / "m.vtu", mesh, short_field); });
  EXPECT_TRUE(contains(e, "'h' has 2 values")) << e;
  MeshFields reserved;
  reserved.point_fields.push_back(Field::integers("boundary_marker", std::vector<std::int32_t>(mesh.points.size(), 0)));
  EXPECT_THROW(write_vtu(dir / "m.vtu", mesh, reserved), Error);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  EXPECT_THROW(write_vtu(dir / "nodir" / "m.vtu", mesh), Error);
}

TEST(Pvd, CollectionListsCyclesAndIsReadableXml) {
  const test::TempDir dir("pvd");
  const Mesh2 mesh = test::square_mesh(2);
  PvdSeries series(dir / "case.pvd");
  for (int cycle = 0; cycle < 3; ++cycle) {
    const auto vtu = dir / ("cycle_00" + std::to_string(cycle) + ".vtu");
    write_vtu(vtu, mesh);
    series.add(cycle, vtu);
    // After each cycle the PVD on disk lists exactly the cycles so far.
    vtkSmartPointer<vtkXMLDataElement> root;
    root.TakeReference(vtkXMLUtilities::ReadElementFromFile((dir / "case.pvd").string().c_str()));
    ASSERT_NE(root, nullptr);
    EXPECT_STREQ(root->GetName(), "VTKFile");
    EXPECT_STREQ(root->GetAttribute("type"), "Collection");
    vtkXMLDataElement* coll = root->FindNestedElementWithName("Collection");
    ASSERT_NE(coll, nullptr);
    ASSERT_EQ(coll->GetNumberOfNestedElements(), cycle + 1);
    for (int k = 0; k <= cycle; ++k) {
      vtkXMLDataElement* ds = coll->GetNestedElement(k);
      EXPECT_STREQ(ds->GetName(), "DataSet");
      double t = -1;
      ds->GetScalarAttribute("timestep", t);
      EXPECT_EQ(t, k);
      const std::string file = ds->GetAttribute("file");
      EXPECT_EQ(file, "cycle_00" + std::to_string(k) + ".vtu");  // relative to the PVD
      // Each listed file opens with VTK's reader.
      auto grid = vtk_read(dir / file);
      EXPECT_EQ(grid->GetNumberOfCells(), mesh.num_triangles());
    }
  }
  write_pvd(dir / "t.pvd", {{0.125, dir / "a.vtu", 0}, {1e-7, dir / "sub/b.vtu", 1}});
  // A path relative to the working directory is rewritten relative to the PVD.
  const auto from_cwd = std::filesystem::relative(dir / "c.vtu");
  ASSERT_TRUE(from_cwd.is_relative());
  write_pvd(dir / "r.pvd", {{0.0, from_cwd, 0}});
  EXPECT_TRUE(contains(test::read_text(dir / "r.pvd"), "file=\"c.vtu\"")) << test::read_text(dir / "r.pvd");
  const std::string text = test::read_text(dir / "t.pvd");
  EXPECT_TRUE(contains(text, "timestep=\"0.125\"")) << text;
  EXPECT_TRUE(contains(text, "timestep=\"1e-07\"")) << text;
  EXPECT_TRUE(contains(text, "file=\"sub/b.vtu\"")) << text;
  EXPECT_TRUE(contains(text, "<?xml version=\"1.0\"?>")) << text;
}

}  // namespace
}  // namespace rebay
