#include "vtk/vtu_writer.hpp"

#include <string>

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/field_checks.hpp"

namespace rebay {

namespace {

constexpr const char* kReservedNames[] = {"boundary_marker"};

vtkSmartPointer<vtkPoints> make_points(const std::vector<Vec2>& pts) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), pts[i].x(), pts[i].y(), 0.0);
  return points;
}

vtkSmartPointer<vtkPoints> make_points(const std::vector<Vec3>& pts) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), pts[i].x(), pts[i].y(), pts[i].z());
  return points;
}

// Cells of one type with `per` vertices each, from a flat index array.
void set_cells(vtkUnstructuredGrid* grid, const std::vector<Index>& elem2vert, int per, int type) {
  const vtkIdType n = static_cast<vtkIdType>(elem2vert.size()) / per;
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(n + 1);
  for (vtkIdType i = 0; i <= n; ++i) offsets->SetValue(i, i * per);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(elem2vert.size()));
  for (std::size_t i = 0; i < elem2vert.size(); ++i)
    connectivity->SetValue(static_cast<vtkIdType>(i), elem2vert[i]);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfValues(n);
  types->FillValue(static_cast<unsigned char>(type));
  grid->SetCells(types, cells);
}

vtkSmartPointer<vtkIntArray> int_array(const char* name, const std::vector<Index>& values,
                                       int components) {
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()) / components);
  for (std::size_t i = 0; i < values.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), values[i]);
  return a;
}

vtkSmartPointer<vtkDataArray> to_vtk(const Field& f) {
  vtkSmartPointer<vtkDataArray> a;
  if (f.is_integer()) {
    auto ia = vtkSmartPointer<vtkIntArray>::New();
    ia->SetNumberOfComponents(f.components);
    ia->SetNumberOfTuples(static_cast<vtkIdType>(f.num_tuples()));
    const auto& v = f.integer();
    for (std::size_t i = 0; i < v.size(); ++i) ia->SetValue(static_cast<vtkIdType>(i), v[i]);
    a = ia;
  } else {
    auto da = vtkSmartPointer<vtkDoubleArray>::New();
    da->SetNumberOfComponents(f.components);
    da->SetNumberOfTuples(static_cast<vtkIdType>(f.num_tuples()));
    const auto& v = f.real();
    for (std::size_t i = 0; i < v.size(); ++i) da->SetValue(static_cast<vtkIdType>(i), v[i]);
    a = da;
  }
  a->SetName(f.name.c_str());
  return a;
}

void add_fields(vtkUnstructuredGrid* grid, const MeshFields& fields, const std::filesystem::path& path) {
  for (const Field& f : fields.point_fields) {
    for (const char* reserved : kReservedNames)
      REBAY_CHECK(f.name != reserved, "writing '" << path.string() << "': the point array name '"
                                                  << f.name << "' is reserved by the VTU writer");
    grid->GetPointData()->AddArray(to_vtk(f));
  }
  for (const Field& f : fields.cell_fields) grid->GetCellData()->AddArray(to_vtk(f));
}

void add_marker_names(vtkUnstructuredGrid* grid, const std::vector<std::string>& names) {
  vtkNew<vtkStringArray> a;
  a->SetName("marker_names");
  a->SetNumberOfValues(static_cast<vtkIdType>(names.size()));
  for (std::size_t i = 0; i < names.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), names[i]);
  grid->GetFieldData()->AddArray(a);
}

// VTK reports errors through events; collect them so a failure becomes one rebay::Error.
struct ErrorCollector {
  std::string text;
  static void callback(vtkObject*, unsigned long, void* client, void* call) {
    auto* self = static_cast<ErrorCollector*>(client);
    if (call != nullptr) self->text += static_cast<const char*>(call);
  }
};

void write_grid(vtkUnstructuredGrid* grid, const std::filesystem::path& path, const VtuOptions& options) {
  atomic_write(path, [&](const std::filesystem::path& tmp) {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    ErrorCollector errors;
    vtkNew<vtkCallbackCommand> observer;
    observer->SetCallback(&ErrorCollector::callback);
    observer->SetClientData(&errors);
    writer->AddObserver(vtkCommand::ErrorEvent, observer);
    writer->SetFileName(tmp.string().c_str());
    writer->SetInputData(grid);
    writer->SetHeaderTypeToUInt64();
    if (options.ascii) {
      writer->SetDataModeToAscii();
    } else {
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOff();  // raw binary
    }
    if (options.compress && !options.ascii) {
      writer->SetCompressorTypeToZLib();
      writer->SetCompressionLevel(1);  // 1M triangles: 1.5 s instead of 2.1 s at level 5, 2% larger
    }
    else writer->SetCompressorTypeToNone();
    const int ok = writer->Write();
    REBAY_CHECK(ok == 1 && errors.text.empty(),
                "VTK could not write '" << path.string() << "': "
                                        << (errors.text.empty() ? std::string("unknown error") : errors.text));
  });
}

}  // namespace

void write_vtu(const std::filesystem::path& path, const Mesh2& mesh, const MeshFields& fields,
               const VtuOptions& options) {
  io::check_fields(fields, mesh.num_points(), mesh.num_triangles(), path);
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(make_points(mesh.points));
  set_cells(grid, mesh.tri2vert, 3, VTK_TRIANGLE);
  grid->GetPointData()->AddArray(int_array("boundary_marker", mesh.point_markers(), 1));
  add_fields(grid, fields, path);
  add_marker_names(grid, mesh.marker_names);
  grid->GetFieldData()->AddArray(int_array("boundary_edge2vert", mesh.bedge2vert, 2));
  grid->GetFieldData()->AddArray(int_array("boundary_edge2marker", mesh.bedge2marker, 1));
  write_grid(grid, path, options);
}

void write_vtu(const std::filesystem::path& path, const Mesh3& mesh, const MeshFields& fields,
               const VtuOptions& options) {
  io::check_fields(fields, mesh.num_points(), mesh.num_tets(), path);
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(make_points(mesh.points));
  set_cells(grid, mesh.tet2vert, 4, VTK_TETRA);
  grid->GetPointData()->AddArray(int_array("boundary_marker", mesh.point_markers(), 1));
  add_fields(grid, fields, path);
  add_marker_names(grid, mesh.marker_names);
  grid->GetFieldData()->AddArray(int_array("boundary_face2vert", mesh.bface2vert, 3));
  grid->GetFieldData()->AddArray(int_array("boundary_face2marker", mesh.bface2marker, 1));
  write_grid(grid, path, options);
}

void write_boundary_vtu(const std::filesystem::path& path, const Mesh2& mesh,
                        const VtuOptions& options) {
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(make_points(mesh.points));
  set_cells(grid, mesh.bedge2vert, 2, VTK_LINE);
  grid->GetCellData()->AddArray(int_array("marker", mesh.bedge2marker, 1));
  add_marker_names(grid, mesh.marker_names);
  write_grid(grid, path, options);
}

void write_boundary_vtu(const std::filesystem::path& path, const Mesh3& mesh,
                        const VtuOptions& options) {
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(make_points(mesh.points));
  set_cells(grid, mesh.bface2vert, 3, VTK_TRIANGLE);
  grid->GetCellData()->AddArray(int_array("marker", mesh.bface2marker, 1));
  add_marker_names(grid, mesh.marker_names);
  write_grid(grid, path, options);
}

}  // namespace rebay
