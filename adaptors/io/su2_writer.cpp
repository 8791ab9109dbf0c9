#include "io/su2_writer.hpp"

#include <cctype>
#include <string>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/number_format.hpp"

namespace rebay {

namespace {

using io::append_number;

std::string su2_tag(const std::string& name, std::size_t index) {
  if (name.empty()) return "marker_" + std::to_string(index);
  std::string tag = name;
  for (char& c : tag)
    if (std::isspace(static_cast<unsigned char>(c)) || c == '=' || c == '%') c = '_';
  return tag;
}

// The common layout; `dim` 2 or 3, elements of `per` vertices of SU2 type `elem_type`, boundary
// elements of `bper` vertices of type `belem_type`.
template <class Point>
void write_su2_text(const std::filesystem::path& path, int dim, const std::vector<Point>& points,
                    const std::vector<Index>& elem2vert, int per, int elem_type,
                    const std::vector<Index>& belem2vert, const std::vector<Index>& belem2marker,
                    int bper, int belem_type, const std::vector<std::string>& marker_names) {
  const std::size_t ne = elem2vert.size() / static_cast<std::size_t>(per);
  const std::size_t nb = belem2marker.size();
  for (Index m : belem2marker)
    REBAY_CHECK(m >= 0 && m < static_cast<Index>(marker_names.size()),
                "writing '" << path.string() << "': boundary marker " << m << " has no name");
  std::vector<std::size_t> count(marker_names.size(), 0);
  for (Index m : belem2marker) ++count[static_cast<std::size_t>(m)];
  std::size_t used = 0;
  for (std::size_t c : count) used += c > 0 ? 1 : 0;

  std::string out;
  out.reserve(64 + ne * 40 + points.size() * 48 + nb * 20);
  out += "% SU2 mesh written by rebay\n%\n% Problem dimension\n%\nNDIME= ";
  append_number(out, dim);
  out += "\n%\n% Inner element connectivity\n%\nNELEM= ";
  append_number(out, static_cast<std::int64_t>(ne));
  out += '\n';
  for (std::size_t e = 0; e < ne; ++e) {
    append_number(out, elem_type);
    for (int j = 0; j < per; ++j) {
      out += ' ';
      append_number(out, elem2vert[e * static_cast<std::size_t>(per) + static_cast<std::size_t>(j)]);
    }
    out += ' ';
    append_number(out, static_cast<std::int64_t>(e));
    out += '\n';
  }
  out += "%\n% Node coordinates\n%\nNPOIN= ";
  append_number(out, static_cast<std::int64_t>(points.size()));
  out += '\n';
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int d = 0; d < dim; ++d) {
      append_number(out, points[i][d]);
      out += ' ';
    }
    append_number(out, static_cast<std::int64_t>(i));
    out += '\n';
  }
  out += "%\n% Boundary elements\n%\nNMARK= ";
  append_number(out, static_cast<std::int64_t>(used));
  out += '\n';
  for (std::size_t m = 0; m < marker_names.size(); ++m) {
    if (count[m] == 0) continue;
    out += "MARKER_TAG= " + su2_tag(marker_names[m], m) + "\nMARKER_ELEMS= ";
    append_number(out, static_cast<std::int64_t>(count[m]));
    out += '\n';
    for (std::size_t b = 0; b < nb; ++b) {
      if (belem2marker[b] != static_cast<Index>(m)) continue;
      append_number(out, belem_type);
      for (int j = 0; j < bper; ++j) {
        out += ' ';
        append_number(out, belem2vert[b * static_cast<std::size_t>(bper) + static_cast<std::size_t>(j)]);
      }
      out += '\n';
    }
  }
  atomic_write_stream(path, [&](std::ostream& stream) { stream.write(out.data(), static_cast<std::streamsize>(out.size())); });
}

}  // namespace

void write_su2(const std::filesystem::path& path, const Mesh2& mesh) {
  write_su2_text(path, 2, mesh.points, mesh.tri2vert, 3, 5, mesh.bedge2vert, mesh.bedge2marker, 2, 3,
                 mesh.marker_names);
}

void write_su2(const std::filesystem::path& path, const Mesh3& mesh) {
  write_su2_text(path, 3, mesh.points, mesh.tet2vert, 4, 10, mesh.bface2vert, mesh.bface2marker, 3, 5,
                 mesh.marker_names);
}

}  // namespace rebay
