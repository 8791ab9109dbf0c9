#include "io/mesh_formats.hpp"

#include <algorithm>
#include <cctype>

#include "core/error.hpp"
#include "io/gmsh_reader.hpp"
#include "io/gmsh_writer.hpp"
#include "io/su2_reader.hpp"
#include "io/su2_writer.hpp"
#include "vtk/vtu_reader.hpp"
#include "vtk/vtu_writer.hpp"

namespace rebay {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

template <class Mesh>
void write_any(const std::filesystem::path& path, const Mesh& mesh, const MeshFields& fields,
               std::optional<MeshFormat> format) {
  switch (format ? *format : mesh_format_from_extension(path)) {
    case MeshFormat::Vtu: write_vtu(path, mesh, fields); break;
    case MeshFormat::Su2: write_su2(path, mesh); break;
    case MeshFormat::Gmsh: write_gmsh(path, mesh, fields); break;
    case MeshFormat::GmshBinary: write_gmsh(path, mesh, fields, GmshWriteOptions{true, "domain", false}); break;
    case MeshFormat::Gmsh22: write_gmsh(path, mesh, fields, GmshWriteOptions{false, "domain", true}); break;
  }
}

template <class Mesh>
std::vector<std::filesystem::path> write_files(const std::filesystem::path& dir, const std::string& stem,
                                               const Mesh& mesh, const MeshFields& fields,
                                               const std::vector<MeshFormat>& formats) {
  std::vector<std::filesystem::path> paths;
  for (MeshFormat format : formats) {
    paths.push_back(dir / (stem + mesh_format_extension(format)));
    write_any(paths.back(), mesh, fields, format);
  }
  return paths;
}

}  // namespace

MeshFormat parse_mesh_format(std::string_view name) {
  const std::string n = lower(name);
  if (n == "vtu") return MeshFormat::Vtu;
  if (n == "su2") return MeshFormat::Su2;
  if (n == "msh" || n == "gmsh" || n == "msh41") return MeshFormat::Gmsh;
  if (n == "msh-binary" || n == "gmsh-binary" || n == "msh41-binary") return MeshFormat::GmshBinary;
  if (n == "msh22") return MeshFormat::Gmsh22;
  REBAY_FAIL("unknown mesh format '" << name << "'; known formats: vtu, su2, msh, msh-binary, msh22");
}

MeshFormat mesh_format_from_extension(const std::filesystem::path& path) {
  const std::string ext = lower(path.extension().string());
  if (ext == ".vtu") return MeshFormat::Vtu;
  if (ext == ".su2") return MeshFormat::Su2;
  if (ext == ".msh") return MeshFormat::Gmsh;
  REBAY_FAIL("'" << path.string() << "': cannot tell the mesh format from the extension '" << ext
                 << "'; use .vtu, .su2 or .msh (or name the format)");
}

std::string mesh_format_extension(MeshFormat format) {
  switch (format) {
    case MeshFormat::Vtu: return ".vtu";
    case MeshFormat::Su2: return ".su2";
    case MeshFormat::Gmsh:
    case MeshFormat::GmshBinary:
    case MeshFormat::Gmsh22: return ".msh";
  }
  return "";
}

std::string mesh_format_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::Vtu: return "vtu";
    case MeshFormat::Su2: return "su2";
    case MeshFormat::Gmsh: return "msh";
    case MeshFormat::GmshBinary: return "msh-binary";
    case MeshFormat::Gmsh22: return "msh22";
  }
  return "";
}

std::vector<MeshFormat> parse_mesh_formats(const std::vector<std::string>& names) {
  std::vector<MeshFormat> formats;
  std::vector<std::string> given;
  for (const std::string& name : names) {
    const MeshFormat format = parse_mesh_format(name);
    bool repeated = false;
    for (std::size_t i = 0; i < formats.size(); ++i) {
      if (formats[i] == format) repeated = true;
      else if (mesh_format_extension(formats[i]) == mesh_format_extension(format))
        REBAY_FAIL("the formats '" << given[i] << "' and '" << name << "' would both write a "
                                   << mesh_format_extension(format) << " file; choose one");
    }
    if (!repeated) formats.push_back(format), given.push_back(name);
  }
  return formats;
}

std::vector<std::filesystem::path> write_mesh_files(const std::filesystem::path& dir, const std::string& stem,
                                                    const Mesh2& mesh, const MeshFields& fields,
                                                    const std::vector<MeshFormat>& formats) {
  return write_files(dir, stem, mesh, fields, formats);
}

std::vector<std::filesystem::path> write_mesh_files(const std::filesystem::path& dir, const std::string& stem,
                                                    const Mesh3& mesh, const MeshFields& fields,
                                                    const std::vector<MeshFormat>& formats) {
  return write_files(dir, stem, mesh, fields, formats);
}

void write_mesh(const std::filesystem::path& path, const Mesh2& mesh, const MeshFields& fields,
                std::optional<MeshFormat> format) {
  write_any(path, mesh, fields, format);
}

void write_mesh(const std::filesystem::path& path, const Mesh3& mesh, const MeshFields& fields,
                std::optional<MeshFormat> format) {
  write_any(path, mesh, fields, format);
}

void write_mesh(const std::filesystem::path& path, const MeshData& data, std::optional<MeshFormat> format) {
  if (data.dim == 3) write_any(path, data.mesh3, data.fields, format);
  else write_any(path, data.mesh2, data.fields, format);
}

MeshData read_mesh(const std::filesystem::path& path) {
  MeshData out;
  switch (mesh_format_from_extension(path)) {
    case MeshFormat::Vtu: {
      VtuMesh v = read_vtu(path);
      out.dim = v.dim;
      out.mesh2 = std::move(v.mesh2);
      out.mesh3 = std::move(v.mesh3);
      out.fields = std::move(v.fields);
      break;
    }
    case MeshFormat::Su2: {
      Su2Mesh s = read_su2(path);
      out.dim = s.dim;
      out.mesh2 = std::move(s.mesh2);
      out.mesh3 = std::move(s.mesh3);
      break;
    }
    case MeshFormat::Gmsh:
    case MeshFormat::GmshBinary:
    case MeshFormat::Gmsh22: {
      const GmshMesh msh = read_gmsh(path);
      if (!msh.tets.elem2vert.empty()) {
        out.dim = 3;
        out.mesh3 = gmsh_to_mesh3(msh, &out.fields);
      } else {
        out.dim = 2;
        out.mesh2 = gmsh_to_mesh2(msh, &out.fields);
      }
      break;
    }
  }
  return out;
}

void convert_mesh(const std::filesystem::path& in, const std::filesystem::path& out,
                  std::optional<MeshFormat> format) {
  const MeshFormat target = format ? *format : mesh_format_from_extension(out);  // fail before reading
  write_mesh(out, read_mesh(in), target);
}

}  // namespace rebay
