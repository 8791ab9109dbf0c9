#include "vtk/pvd_writer.hpp"

#include <charconv>
#include <string>

#include <vtkIndent.h>
#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUtilities.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace rebay {

namespace {

// `file` (absolute, or relative to the working directory like any path) relative to the PVD's
// directory, as ParaView resolves it.
std::string relative_name(const std::filesystem::path& file, const std::filesystem::path& pvd) {
  std::error_code ec;
  const auto abs_file = std::filesystem::absolute(file, ec);
  if (ec) return file.generic_string();
  const auto base = std::filesystem::absolute(pvd, ec).parent_path();
  if (ec) return file.generic_string();
  const auto rel = abs_file.lexically_normal().lexically_relative(base.lexically_normal());
  return rel.empty() ? abs_file.generic_string() : rel.generic_string();
}

// The shortest decimal that reads back as the same double (vtkXMLDataElement prints 6 digits).
std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

}  // namespace

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
  vtkNew<vtkXMLDataElement> root;
  root->SetName("VTKFile");
  root->SetAttribute("type", "Collection");
  root->SetAttribute("version", "0.1");
  root->SetAttribute("byte_order", "LittleEndian");
  vtkNew<vtkXMLDataElement> collection;
  collection->SetName("Collection");
  for (const PvdEntry& e : entries) {
    vtkNew<vtkXMLDataElement> ds;
    ds->SetName("DataSet");
    ds->SetAttribute("timestep", shortest(e.timestep).c_str());
    ds->SetAttribute("group", "");
    ds->SetIntAttribute("part", e.part);
    ds->SetAttribute("file", relative_name(e.file, path).c_str());
    collection->AddNestedElement(ds);
  }
  root->AddNestedElement(collection);
  atomic_write_stream(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n";
    vtkIndent indent;
    vtkXMLUtilities::FlattenElement(root, out, &indent, 0);
    out << "\n";
  });
}

void PvdSeries::add(double timestep, const std::filesystem::path& file, int part) {
  entries_.push_back(PvdEntry{timestep, file, part});
  write_pvd(path_, entries_);
}

}  // namespace rebay
