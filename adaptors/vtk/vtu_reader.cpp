#include "vtk/vtu_reader.hpp"

#include <string>

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "core/error.hpp"
#include "io/field_checks.hpp"
#include "io/mesh_import.hpp"

namespace rebay {

namespace {

struct ErrorCollector {
  std::string text;
  static void callback(vtkObject*, unsigned long, void* client, void* call) {
    auto* self = static_cast<ErrorCollector*>(client);
    if (call != nullptr) self->text += static_cast<const char*>(call);
  }
};

bool is_integer_type(int vtk_type) {
  switch (vtk_type) {
    case VTK_CHAR: case VTK_SIGNED_CHAR: case VTK_UNSIGNED_CHAR: case VTK_SHORT:
    case VTK_UNSIGNED_SHORT: case VTK_INT: case VTK_UNSIGNED_INT: case VTK_LONG:
    case VTK_UNSIGNED_LONG: case VTK_LONG_LONG: case VTK_UNSIGNED_LONG_LONG: case VTK_ID_TYPE:
      return true;
    default:
      return false;
  }
}

// The tuples `ids` (all if empty) of a VTK array as a Field.
Field from_vtk(vtkDataArray* a, const std::vector<vtkIdType>* ids, const std::filesystem::path& path) {
  Field f;
  f.name = a->GetName() != nullptr ? a->GetName() : "";
  f.components = a->GetNumberOfComponents();
  const vtkIdType n = ids != nullptr ? static_cast<vtkIdType>(ids->size()) : a->GetNumberOfTuples();
  const auto tuple = [&](vtkIdType i) { return ids != nullptr ? (*ids)[static_cast<std::size_t>(i)] : i; };
  if (is_integer_type(a->GetDataType())) {
    std::vector<std::int32_t> v(static_cast<std::size_t>(n * f.components));
    for (vtkIdType i = 0; i < n; ++i)
      for (int c = 0; c < f.components; ++c) {
        const double x = a->GetComponent(tuple(i), c);
        REBAY_CHECK(x >= -2147483648.0 && x <= 2147483647.0,
                    "'" << path.string() << "': integer array '" << f.name << "' holds " << x
                        << ", outside the 32-bit range rebay reads");
        v[static_cast<std::size_t>(i * f.components + c)] = static_cast<std::int32_t>(x);
      }
    f.values = std::move(v);
  } else {
    std::vector<double> v(static_cast<std::size_t>(n * f.components));
    for (vtkIdType i = 0; i < n; ++i)
      for (int c = 0; c < f.components; ++c)
        v[static_cast<std::size_t>(i * f.components + c)] = a->GetComponent(tuple(i), c);
    f.values = std::move(v);
  }
  return f;
}

std::vector<Index> int_values(vtkDataArray* a) {
  std::vector<Index> v;
  if (a == nullptr) return v;
  const vtkIdType n = a->GetNumberOfTuples() * a->GetNumberOfComponents();
  v.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
    v[static_cast<std::size_t>(i)] =
        static_cast<Index>(a->GetComponent(i / a->GetNumberOfComponents(), static_cast<int>(i % a->GetNumberOfComponents())));
  return v;
}

}  // namespace

VtuMesh read_vtu(const std::filesystem::path& path) {
  std::error_code ec;
  REBAY_CHECK(std::filesystem::is_regular_file(path, ec),
              "cannot read '" << path.string() << "': no such file");
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  ErrorCollector errors;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(&ErrorCollector::callback);
  observer->SetClientData(&errors);
  reader->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  REBAY_CHECK(errors.text.empty() && grid != nullptr,
              "'" << path.string() << "' is not a readable VTU file: " << errors.text);

  const vtkIdType np = grid->GetNumberOfPoints();
  const vtkIdType nc = grid->GetNumberOfCells();
  std::vector<vtkIdType> domain, boundary;
  int dim = 0;
  for (vtkIdType c = 0; c < nc; ++c) {
    const int type = grid->GetCellType(c);
    if (type == VTK_TETRA) {
      dim = 3;
    } else if (type == VTK_TRIANGLE) {
      dim = std::max(dim, 2);
    } else if (type != VTK_LINE && type != VTK_VERTEX && type != VTK_POLY_VERTEX) {
      REBAY_FAIL("'" << path.string() << "': cell " << c << " has VTK cell type " << type
                     << "; rebay reads triangles (5), tetrahedra (10), lines (3) and vertices (1)");
    }
  }
  REBAY_CHECK(dim >= 2, "'" << path.string() << "' has no triangles or tetrahedra (" << nc
                            << " cells); a 2D or 3D mesh is needed");
  const int domain_type = dim == 3 ? VTK_TETRA : VTK_TRIANGLE;
  const int boundary_type = dim == 3 ? VTK_TRIANGLE : VTK_LINE;
  for (vtkIdType c = 0; c < nc; ++c) {
    const int type = grid->GetCellType(c);
    if (type == domain_type) domain.push_back(c);
    else if (type == boundary_type) boundary.push_back(c);
  }

  VtuMesh out;
  out.dim = dim;
  std::vector<Index> elem2vert, belem2vert;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c : domain) {
    grid->GetCellPoints(c, ids);
    for (vtkIdType j = 0; j < ids->GetNumberOfIds(); ++j) elem2vert.push_back(static_cast<Index>(ids->GetId(j)));
  }
  for (vtkIdType c : boundary) {
    grid->GetCellPoints(c, ids);
    for (vtkIdType j = 0; j < ids->GetNumberOfIds(); ++j) belem2vert.push_back(static_cast<Index>(ids->GetId(j)));
  }

  // Fields.
  vtkPointData* pd = grid->GetPointData();
  std::vector<Index> point_markers;
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i) {
    vtkDataArray* a = pd->GetArray(i);
    if (a == nullptr || a->GetName() == nullptr) continue;  // non-numeric arrays are skipped
    if (std::string(a->GetName()) == "boundary_marker") {
      point_markers = int_values(a);
      continue;
    }
    out.fields.point_fields.push_back(from_vtk(a, nullptr, path));
  }
  vtkCellData* cd = grid->GetCellData();
  for (int i = 0; i < cd->GetNumberOfArrays(); ++i) {
    vtkDataArray* a = cd->GetArray(i);
    if (a == nullptr || a->GetName() == nullptr) continue;
    out.fields.cell_fields.push_back(from_vtk(a, domain.size() == static_cast<std::size_t>(nc) ? nullptr : &domain, path));
  }

  // Markers and exact boundary from rebay's field data.
  std::vector<std::string> names;
  vtkFieldData* fd = grid->GetFieldData();
  if (auto* a = vtkStringArray::SafeDownCast(fd->GetAbstractArray("marker_names"))) {
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i) names.push_back(a->GetValue(i));
  }
  const char* b2v = dim == 3 ? "boundary_face2vert" : "boundary_edge2vert";
  const char* b2m = dim == 3 ? "boundary_face2marker" : "boundary_edge2marker";
  vtkDataArray* fd_b2v = fd->GetArray(b2v);
  vtkDataArray* fd_b2m = fd->GetArray(b2m);
  const bool exact = fd_b2v != nullptr && fd_b2m != nullptr;

  auto fill = [&](auto& mesh, const std::vector<Index>& bverts, int per) {
    mesh.marker_names = names;
    auto& b2vert = [&]() -> std::vector<Index>& {
      if constexpr (std::is_same_v<std::decay_t<decltype(mesh)>, Mesh2>) return mesh.bedge2vert;
      else return mesh.bface2vert;
    }();
    auto& b2marker = [&]() -> std::vector<Index>& {
      if constexpr (std::is_same_v<std::decay_t<decltype(mesh)>, Mesh2>) return mesh.bedge2marker;
      else return mesh.bface2marker;
    }();
    if (exact) {
      b2vert = int_values(fd_b2v);
      b2marker = int_values(fd_b2m);
      REBAY_CHECK(b2vert.size() == b2marker.size() * static_cast<std::size_t>(per),
                  "'" << path.string() << "': field data " << b2v << " and " << b2m << " disagree in size");
    } else if (!bverts.empty()) {
      b2vert = bverts;
      b2marker.assign(bverts.size() / static_cast<std::size_t>(per), 0);
      if (mesh.marker_names.empty()) mesh.marker_names = {"boundary"};
    } else {
      io::derive_boundary(mesh, point_markers);
    }
    // Marker indices without a name get a generated one.
    for (Index m : b2marker)
      while (m >= static_cast<Index>(mesh.marker_names.size()) && m < (1 << 20))
        mesh.marker_names.push_back("marker_" + std::to_string(mesh.marker_names.size()));
  };

  if (dim == 2) {
    Mesh2& mesh = out.mesh2;
    mesh.points.resize(static_cast<std::size_t>(np));
    for (vtkIdType i = 0; i < np; ++i) {
      double x[3];
      grid->GetPoint(i, x);
      REBAY_CHECK(x[2] == 0.0, "'" << path.string() << "': point " << i << " has z = " << x[2]
                                   << "; a 2D mesh must lie in the plane z = 0");
      mesh.points[static_cast<std::size_t>(i)] = Vec2(x[0], x[1]);
    }
    mesh.tri2vert = std::move(elem2vert);
    io::check_and_orient(mesh, path);  // orient first: derive_boundary relies on CCW triangles
    fill(mesh, belem2vert, 2);
    io::check_and_orient(mesh, path);
  } else {
    Mesh3& mesh = out.mesh3;
    mesh.points.resize(static_cast<std::size_t>(np));
    for (vtkIdType i = 0; i < np; ++i) {
      double x[3];
      grid->GetPoint(i, x);
      mesh.points[static_cast<std::size_t>(i)] = Vec3(x[0], x[1], x[2]);
    }
    mesh.tet2vert = std::move(elem2vert);
    io::check_and_orient(mesh, path);
    fill(mesh, belem2vert, 3);
    io::check_and_orient(mesh, path);
  }
  return out;
}

VtuPointScalar read_vtu_point_scalar(const std::filesystem::path& path, std::string_view name) {
  VtuMesh in = read_vtu(path);
  REBAY_CHECK(in.dim == 2, "'" << path.string() << "' is a 3D mesh; a 2D background mesh is needed");
  const Field& f = io::require_point_field(in.fields, name, path);
  REBAY_CHECK(f.components == 1, "'" << path.string() << "': point array '" << name << "' has "
                                      << f.components << " components; a scalar is needed");
  VtuPointScalar out;
  out.values.resize(f.num_tuples());
  for (std::size_t i = 0; i < out.values.size(); ++i) out.values[i] = f.as_double(i);
  out.mesh = std::move(in.mesh2);
  return out;
}

}  // namespace rebay
