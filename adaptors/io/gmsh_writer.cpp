#include "io/gmsh_writer.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/field_checks.hpp"
#include "io/number_format.hpp"

namespace rebay {

namespace {

using io::append_number;

// Output buffer that writes numbers either as text or as raw little-endian binary (MSH binary).
class MshOut {
 public:
  explicit MshOut(bool binary) : binary_(binary) {}
  std::string& str() { return out_; }
  void text(std::string_view s) { out_.append(s); }
  // A size_t in binary, a decimal in ASCII; `sep` follows in ASCII only.
  void size(std::uint64_t v, char sep = ' ') {
    if (binary_) raw(v);
    else { append_number(out_, static_cast<std::int64_t>(v)); out_ += sep; }
  }
  void integer(std::int32_t v, char sep = ' ') {
    if (binary_) raw(v);
    else { append_number(out_, static_cast<std::int64_t>(v)); out_ += sep; }
  }
  void real(double v, char sep = ' ') {
    if (binary_) raw(v);
    else { append_number(out_, v); out_ += sep; }
  }
  // End of a record line: a newline in ASCII (replacing the trailing separator), nothing in binary.
  void end_line() {
    if (binary_) return;
    if (!out_.empty() && out_.back() == ' ') out_.back() = '\n';
    else out_ += '\n';
  }
  // End of a binary section: MSH binary puts a newline before the $End line.
  void end_section(std::string_view end_tag) {
    if (binary_) out_ += '\n';
    out_.append(end_tag);
    out_ += '\n';
  }
  bool binary() const { return binary_; }

 private:
  template <class T>
  void raw(T v) {
    const char* p = reinterpret_cast<const char*>(&v);
    out_.append(p, sizeof(T));
  }
  bool binary_;
  std::string out_;
};

std::string quoted(const std::string& name) {
  std::string q = "\"";
  for (char c : name) q += (c == '"' || c == '\n') ? '\'' : c;
  return q + "\"";
}

struct BBox {
  double lo[3] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                  std::numeric_limits<double>::max()};
  double hi[3] = {std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest(),
                  std::numeric_limits<double>::lowest()};
  void add(const double* x) {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], x[d]);
      hi[d] = std::max(hi[d], x[d]);
    }
  }
  void write(MshOut& out) const {
    const bool empty = lo[0] > hi[0];
    for (int d = 0; d < 3; ++d) out.real(empty ? 0.0 : lo[d]);
    for (int d = 0; d < 3; ++d) out.real(empty ? 0.0 : hi[d]);
  }
};

// The dimension-independent description of what is written.
struct MshModel {
  int dim = 2;
  std::vector<Vec3> points;
  const std::vector<Index>* elem2vert = nullptr;
  int per = 3, elem_type = 2;  // domain elements: vertices each, Gmsh type
  const std::vector<Index>* belem2vert = nullptr;
  const std::vector<Index>* belem2marker = nullptr;
  int bper = 2, belem_type = 1;
  const std::vector<std::string>* marker_names = nullptr;
};

// One view per field; record k (tag k + 1) holds the values of tuple source[k].
void write_views(MshOut& out, const std::vector<Field>& fields, const char* section,
                 const std::vector<std::size_t>& source) {
  for (const Field& f : fields) {
    const int comps = f.components == 1 ? 1 : (f.components <= 3 ? 3 : 9);
    out.text(std::string("$") + section + "\n1\n" + quoted(f.name) + "\n1\n0\n3\n0\n");
    std::string ints;
    append_number(ints, comps);
    ints += '\n';
    append_number(ints, static_cast<std::int64_t>(source.size()));
    ints += '\n';
    out.text(ints);
    for (std::size_t k = 0; k < source.size(); ++k) {
      out.integer(static_cast<std::int32_t>(k + 1));  // MSH <= 4.1 data records: int tags
      for (int c = 0; c < comps; ++c) out.real(c < f.components ? f.as_double(source[k], c) : 0.0);
      out.end_line();
    }
    out.end_section(std::string("$End") + section);
  }
}

// For each boundary element, the domain element it is a side of (the first one found), so that
// element views cover every element as meshio requires; 0 if it is no side of any element.
std::vector<std::size_t> adjacent_cells(const std::vector<Index>& elem2vert, int per,
                                        const std::vector<Index>& belem2vert, int bper) {
  std::map<std::vector<Index>, std::size_t> side2cell;
  const std::size_t ne = elem2vert.size() / static_cast<std::size_t>(per);
  std::vector<Index> side(static_cast<std::size_t>(bper));
  for (std::size_t e = 0; e < ne; ++e)
    for (int skip = 0; skip < per; ++skip) {  // the side opposite vertex `skip`
      std::size_t k = 0;
      for (int j = 0; j < per; ++j)
        if (j != skip) side[k++] = elem2vert[e * static_cast<std::size_t>(per) + static_cast<std::size_t>(j)];
      std::sort(side.begin(), side.end());
      side2cell.emplace(side, e);
    }
  const std::size_t nb = belem2vert.size() / static_cast<std::size_t>(bper);
  std::vector<std::size_t> out(nb, 0);
  for (std::size_t b = 0; b < nb; ++b) {
    for (int j = 0; j < bper; ++j) side[static_cast<std::size_t>(j)] = belem2vert[b * static_cast<std::size_t>(bper) + static_cast<std::size_t>(j)];
    std::sort(side.begin(), side.end());
    const auto it = side2cell.find(side);
    if (it != side2cell.end()) out[b] = it->second;
  }
  return out;
}

void write_msh(const std::filesystem::path& path, const MshModel& m, const MeshFields& fields,
               const GmshWriteOptions& options) {
  const auto& names = *m.marker_names;
  const std::size_t nm = names.size();
  const std::size_t ne = m.elem2vert->size() / static_cast<std::size_t>(m.per);
  const std::size_t nb = m.belem2marker->size();
  for (Index k : *m.belem2marker)
    REBAY_CHECK(k >= 0 && static_cast<std::size_t>(k) < nm,
                "writing '" << path.string() << "': boundary marker " << k << " has no name");
  REBAY_CHECK(!options.domain_name.empty(), "writing '" << path.string() << "': empty domain name");

  // Used markers, their elements and bounding boxes.
  std::vector<std::vector<std::size_t>> marker2belems(nm);
  for (std::size_t b = 0; b < nb; ++b) marker2belems[static_cast<std::size_t>((*m.belem2marker)[b])].push_back(b);
  std::vector<std::size_t> used;
  for (std::size_t k = 0; k < nm; ++k)
    if (!marker2belems[k].empty()) used.push_back(k);
  const int bdim = m.dim - 1;
  const auto domain_tag = static_cast<std::int32_t>(nm + 1);

  REBAY_CHECK(!(options.binary && options.version22),
              "writing '" << path.string() << "': MSH 2.2 is written in ASCII only; use MSH 4.1 for binary");
  MshOut out(options.binary);
  out.text(options.version22 ? "$MeshFormat\n2.2 0 8\n"
                             : (options.binary ? "$MeshFormat\n4.1 1 8\n" : "$MeshFormat\n4.1 0 8\n"));
  if (options.binary) {
    const std::int32_t one = 1;
    out.str().append(reinterpret_cast<const char*>(&one), sizeof(one));
    out.text("\n");
  }
  out.text("$EndMeshFormat\n");

  // $PhysicalNames is ASCII in both modes.
  {
    std::string s = "$PhysicalNames\n";
    append_number(s, static_cast<std::int64_t>(used.size() + 1));
    s += '\n';
    for (std::size_t k : used) {
      append_number(s, bdim);
      s += ' ';
      append_number(s, static_cast<std::int64_t>(k + 1));
      s += ' ' + quoted(names[k].empty() ? "marker_" + std::to_string(k) : names[k]) + '\n';
    }
    append_number(s, m.dim);
    s += ' ';
    append_number(s, static_cast<std::int64_t>(domain_tag));
    s += ' ' + quoted(options.domain_name) + "\n$EndPhysicalNames\n";
    out.text(s);
  }

  const std::size_t np = m.points.size();
  const std::size_t total = nb + ne;
  if (options.version22) {
    // MSH 2.2: nodes "tag x y z", elements "tag type 2 physical entity nodes...".
    std::string& o = out.str();
    o += "$Nodes\n";
    append_number(o, static_cast<std::int64_t>(np));
    o += '\n';
    for (std::size_t i = 0; i < np; ++i) {
      append_number(o, static_cast<std::int64_t>(i + 1));
      for (int d = 0; d < 3; ++d) {
        o += ' ';
        append_number(o, m.points[i][d]);
      }
      o += '\n';
    }
    o += "$EndNodes\n$Elements\n";
    append_number(o, static_cast<std::int64_t>(total));
    o += '\n';
    std::int64_t tag = 1;
    auto element = [&](int type, std::int64_t physical, std::int64_t entity, const Index* v, int per) {
      append_number(o, tag++);
      o += ' ';
      append_number(o, type);
      o += " 2 ";
      append_number(o, physical);
      o += ' ';
      append_number(o, entity);
      for (int j = 0; j < per; ++j) {
        o += ' ';
        append_number(o, static_cast<std::int64_t>(v[j]) + 1);
      }
      o += '\n';
    };
    for (std::size_t k : used)
      for (std::size_t b : marker2belems[k])
        element(m.belem_type, static_cast<std::int64_t>(k + 1), static_cast<std::int64_t>(k + 1),
                &(*m.belem2vert)[b * static_cast<std::size_t>(m.bper)], m.bper);
    for (std::size_t e = 0; e < ne; ++e)
      element(m.elem_type, domain_tag, 1, &(*m.elem2vert)[e * static_cast<std::size_t>(m.per)], m.per);
    o += "$EndElements\n";
  } else {
    // $Entities: no points; one curve (2D) or surface (3D) per used marker; one domain entity.
    out.text("$Entities\n");
    {
      const std::size_t counts[4] = {0, m.dim == 2 ? used.size() : 0, m.dim == 2 ? 1 : used.size(),
                                     m.dim == 3 ? 1u : 0u};
      for (int d = 0; d < 4; ++d) out.size(counts[d], d < 3 ? ' ' : '\n');
      for (std::size_t k : used) {
        BBox box;
        for (std::size_t b : marker2belems[k])
          for (int j = 0; j < m.bper; ++j)
            box.add(m.points[static_cast<std::size_t>((*m.belem2vert)[b * static_cast<std::size_t>(m.bper) + static_cast<std::size_t>(j)])].data());
        out.integer(static_cast<std::int32_t>(k + 1));
        box.write(out);
        out.size(1);
        out.integer(static_cast<std::int32_t>(k + 1));
        out.size(0);  // no bounding entities of lower dimension
        out.end_line();
      }
      BBox box;
      for (const Vec3& p : m.points) box.add(p.data());
      out.integer(1);
      box.write(out);
      out.size(1);
      out.integer(domain_tag);
      out.size(used.size());
      for (std::size_t k : used) out.integer(static_cast<std::int32_t>(k + 1));
      out.end_line();
    }
    out.end_section("$EndEntities");

    // $Nodes: one block, all nodes classified on the domain entity; tags 1..n.
    out.text("$Nodes\n");
    out.size(np ? 1 : 0);
    out.size(np);
    out.size(np ? 1 : 0);
    out.size(np, '\n');
    if (np) {
      out.integer(m.dim);
      out.integer(1);
      out.integer(0);
      out.size(np, '\n');
      for (std::size_t i = 0; i < np; ++i) out.size(i + 1, '\n');
      for (const Vec3& p : m.points) {
        out.real(p.x());
        out.real(p.y());
        out.real(p.z(), '\n');
      }
    }
    out.end_section("$EndNodes");

    // $Elements: one block per used marker, then the domain; element tags 1.. in that order.
    out.text("$Elements\n");
    out.size(used.size() + (ne ? 1 : 0));
    out.size(total);
    out.size(total ? 1 : 0);
    out.size(total, '\n');
    std::size_t tag = 1;
    for (std::size_t k : used) {
      out.integer(bdim);
      out.integer(static_cast<std::int32_t>(k + 1));
      out.integer(m.belem_type);
      out.size(marker2belems[k].size(), '\n');
      for (std::size_t b : marker2belems[k]) {
        out.size(tag++);
        for (int j = 0; j < m.bper; ++j)
          out.size(static_cast<std::uint64_t>((*m.belem2vert)[b * static_cast<std::size_t>(m.bper) + static_cast<std::size_t>(j)]) + 1);
        out.end_line();
      }
    }
    if (ne) {
      out.integer(m.dim);
      out.integer(1);
      out.integer(m.elem_type);
      out.size(ne, '\n');
      for (std::size_t e = 0; e < ne; ++e) {
        out.size(tag++);
        for (int j = 0; j < m.per; ++j)
          out.size(static_cast<std::uint64_t>((*m.elem2vert)[e * static_cast<std::size_t>(m.per) + static_cast<std::size_t>(j)]) + 1);
        out.end_line();
      }
    }
    out.end_section("$EndElements");
  }

  std::vector<std::size_t> node_source(np);
  for (std::size_t i = 0; i < np; ++i) node_source[i] = i;
  write_views(out, fields.point_fields, "NodeData", node_source);
  if (!fields.cell_fields.empty()) {
    // Element tags 1.. in the order written: boundary elements take their cell's values.
    const std::vector<std::size_t> adjacent = adjacent_cells(*m.elem2vert, m.per, *m.belem2vert, m.bper);
    std::vector<std::size_t> elem_source;
    elem_source.reserve(total);
    for (std::size_t k : used)
      for (std::size_t b : marker2belems[k]) elem_source.push_back(adjacent[b]);
    for (std::size_t e = 0; e < ne; ++e) elem_source.push_back(e);
    write_views(out, fields.cell_fields, "ElementData", elem_source);
  }

  atomic_write_stream(path, [&](std::ostream& stream) {
    stream.write(out.str().data(), static_cast<std::streamsize>(out.str().size()));
  });
}

}  // namespace

void write_gmsh(const std::filesystem::path& path, const Mesh2& mesh, const MeshFields& fields,
                const GmshWriteOptions& options) {
  io::check_fields(fields, mesh.num_points(), mesh.num_triangles(), path);
  MshModel m;
  m.dim = 2;
  m.points.reserve(mesh.points.size());
  for (const Vec2& p : mesh.points) m.points.emplace_back(p.x(), p.y(), 0.0);
  m.elem2vert = &mesh.tri2vert;
  m.per = 3;
  m.elem_type = 2;
  m.belem2vert = &mesh.bedge2vert;
  m.belem2marker = &mesh.bedge2marker;
  m.bper = 2;
  m.belem_type = 1;
  m.marker_names = &mesh.marker_names;
  write_msh(path, m, fields, options);
}

void write_gmsh(const std::filesystem::path& path, const Mesh3& mesh, const MeshFields& fields,
                const GmshWriteOptions& options) {
  io::check_fields(fields, mesh.num_points(), mesh.num_tets(), path);
  MshModel m;
  m.dim = 3;
  m.points = mesh.points;
  m.elem2vert = &mesh.tet2vert;
  m.per = 4;
  m.elem_type = 4;
  m.belem2vert = &mesh.bface2vert;
  m.belem2marker = &mesh.bface2marker;
  m.bper = 3;
  m.belem_type = 2;
  m.marker_names = &mesh.marker_names;
  write_msh(path, m, fields, options);
}

}  // namespace rebay
