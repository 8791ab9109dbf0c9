// Parsing of MSH 2.2 and 4.1 files (ASCII and binary) into GmshMesh. The conversions to a boundary
// or a mesh are in gmsh_convert.cpp.
#include "io/gmsh_reader.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>

#include "core/error.hpp"
#include "io/text_scanner.hpp"

namespace rebay {

namespace {

using io::TextScanner;

// Nodes of an element type, 0 for types rebay does not read.
int supported_nodes(int type) {
  switch (type) {
    case 1: return 2;   // 2-node line
    case 2: return 3;   // 3-node triangle
    case 4: return 4;   // 4-node tetrahedron
    case 15: return 1;  // 1-node point (ignored)
    default: return 0;
  }
}

std::string type_description(int type) {
  static const char* const kNames[] = {
      nullptr, "2-node line", "3-node triangle", "4-node quadrangle", "4-node tetrahedron",
      "8-node hexahedron", "6-node prism", "5-node pyramid", "3-node second-order line",
      "6-node second-order triangle", "9-node second-order quadrangle",
      "10-node second-order tetrahedron", "27-node second-order hexahedron",
      "18-node second-order prism", "14-node second-order pyramid", "1-node point",
      "8-node second-order quadrangle", "20-node second-order hexahedron",
      "15-node second-order prism", "13-node second-order pyramid"};
  if (type >= 1 && type <= 19) return kNames[type];
  if (type > 19 && type <= 140) return "a higher-order or special element";
  return "";
}

// node / element tag -> index: a dense table when the tags are compact, else a hash map.
class TagMap {
 public:
  void build(const std::vector<std::int64_t>& tags, TextScanner& in, const char* what) {
    std::int64_t lo = 0, hi = -1;
    if (!tags.empty()) {
      lo = *std::min_element(tags.begin(), tags.end());
      hi = *std::max_element(tags.begin(), tags.end());
    }
    if (lo < 0) REBAY_SCAN_FAIL(in, "negative " << what << " tag " << lo);
    dense_ = hi < static_cast<std::int64_t>(4 * tags.size() + 1024);
    if (dense_) table_.assign(static_cast<std::size_t>(hi + 1), kNone);
    else map_.reserve(tags.size());
    for (std::size_t i = 0; i < tags.size(); ++i) {
      Index& slot = dense_ ? table_[static_cast<std::size_t>(tags[i])] : map_.try_emplace(tags[i], kNone).first->second;
      if (slot != kNone) REBAY_SCAN_FAIL(in, "duplicate " << what << " tag " << tags[i]);
      slot = static_cast<Index>(i);
    }
  }
  Index find(std::int64_t tag) const {
    if (dense_) return (tag >= 0 && tag < static_cast<std::int64_t>(table_.size())) ? table_[static_cast<std::size_t>(tag)] : kNone;
    const auto it = map_.find(tag);
    return it == map_.end() ? kNone : it->second;
  }

 private:
  bool dense_ = true;
  std::vector<Index> table_;
  std::unordered_map<std::int64_t, Index> map_;
};

class MshParser {
 public:
  MshParser(const std::filesystem::path& path, GmshMesh& out) : in_(path), out_(out) { out_.path = path; }

  void parse() {
    bool have_nodes = false;
    while (!in_.at_end()) {
      const std::string tok(in_.token("a section"));
      if (out_.version == 0.0 && tok != "$MeshFormat")
        REBAY_SCAN_FAIL(in_, "the file must start with $MeshFormat; found '" << tok << "' (not a Gmsh .msh file?)");
      if (tok.empty() || tok[0] != '$')
        REBAY_SCAN_FAIL(in_, "expected a section header such as $Nodes, found '"
                                 << tok << "' (a count in the previous section does not match its data?)");
      const std::string name = tok.substr(1);
      if (name == "MeshFormat") read_mesh_format();
      else if (name == "PhysicalNames") read_physical_names();
      else if (name == "Entities" && v4()) read_entities();
      else if (name == "PartitionedEntities")
        REBAY_SCAN_FAIL(in_, "partitioned meshes are not supported; save the mesh unpartitioned");
      else if (name == "Nodes") { v4() ? read_nodes41() : read_nodes22(); have_nodes = true; }
      else if (name == "Elements") {
        if (!have_nodes) REBAY_SCAN_FAIL(in_, "$Elements before $Nodes");
        v4() ? read_elements41() : read_elements22();
      }
      else if (name == "NodeData") read_view(true);
      else if (name == "ElementData") read_view(false);
      else skip_section(name);
    }
    if (out_.version == 0.0) in_.fail_eof("$MeshFormat");
    if (!have_nodes) REBAY_SCAN_FAIL(in_, "the file has no $Nodes section");
  }

 private:
  bool v4() const { return out_.version >= 4.0; }
  bool binary() const { return out_.binary; }

  void expect_end(const std::string& name) {
    if (binary()) in_.skip_line_end();
    const std::string want = "$End" + name;
    const std::string_view tok = in_.token(want);
    if (tok != want)
      REBAY_SCAN_FAIL(in_, "expected " << want << ", found '" << tok
                                       << "' (the section holds more data than its counts announce?)");
  }

  // True (with the line of the '$' token for the message) if the section ends where data is due.
  bool section_ends_here() {
    if (binary() || !in_.peek_token().starts_with("$")) return false;
    in_.token("");
    return true;
  }

  void skip_section(const std::string& name) {
    if (!in_.skip_past("$End" + name)) in_.fail_eof("$End" + name);
  }

  // A count, a tag or an int: binary size_t / int, or an ASCII integer.
  std::int64_t size_value(const char* what) {
    if (!binary()) return in_.integer(what);
    const auto v = in_.raw<std::uint64_t>(what);
    if (v > static_cast<std::uint64_t>(INT64_MAX)) REBAY_SCAN_FAIL(in_, what << " is " << v << ", out of range");
    return static_cast<std::int64_t>(v);
  }
  std::int64_t int_value(const char* what) {
    return binary() ? in_.raw<std::int32_t>(what) : in_.integer(what);
  }
  double real_value(const char* what) { return binary() ? in_.raw<double>(what) : in_.real(what); }

  std::int64_t count(std::int64_t v, const char* what, std::int64_t limit = 0x7fffffff) {
    if (v < 0 || v > limit) REBAY_SCAN_FAIL(in_, what << " is " << v << ", which is not a valid count");
    return v;
  }

  void read_mesh_format() {
    const double version = in_.real("the MSH version");
    const std::int64_t file_type = in_.integer("the file type (0 ASCII, 1 binary)");
    const std::int64_t data_size = in_.integer("the data size");
    if (version >= 2.0 && version < 3.0) {
      out_.version = 2.2;
    } else if (version == 4.1) {
      out_.version = 4.1;
    } else {
      REBAY_SCAN_FAIL(in_, "MSH version " << version
                                          << " is not supported; rebay reads 2.2 and 4.1 (gmsh -format msh41 or msh22)");
    }
    if (file_type != 0 && file_type != 1) REBAY_SCAN_FAIL(in_, "file type " << file_type << "; 0 (ASCII) or 1 (binary) expected");
    if (data_size != 8) REBAY_SCAN_FAIL(in_, "data size " << data_size << "; only 8 is supported");
    out_.binary = file_type == 1;
    if (binary()) {
      in_.set_binary(true);
      in_.skip_line_end();
      const auto one = in_.raw<std::int32_t>("the binary endianness marker");
      if (one != 1) REBAY_SCAN_FAIL(in_, "the binary file is not little-endian (marker " << one << "); not supported");
    }
    expect_end("MeshFormat");
  }

  void read_physical_names() {
    const std::int64_t n = count(in_.integer("the number of physical names"), "the number of physical names");
    for (std::int64_t i = 0; i < n; ++i) {
      GmshPhysicalName p;
      p.dim = static_cast<int>(in_.integer("a physical dimension"));
      p.tag = static_cast<int>(in_.integer("a physical tag"));
      if (p.dim < 0 || p.dim > 3) REBAY_SCAN_FAIL(in_, "physical dimension " << p.dim << "; 0 to 3 expected");
      p.name = in_.quoted("a physical name");
      out_.physical_names.push_back(std::move(p));
    }
    const std::string_view tok = in_.token("$EndPhysicalNames");
    if (tok != "$EndPhysicalNames")
      REBAY_SCAN_FAIL(in_, "expected $EndPhysicalNames after " << n << " names, found '" << tok
                                                                << "' (wrong count of physical names?)");
  }

  void read_entities() {
    if (binary()) in_.skip_line_end();
    std::int64_t num[4];
    for (auto& v : num) v = count(size_value("an entity count"), "an entity count");
    for (int d = 0; d < 4; ++d) {
      for (std::int64_t i = 0; i < num[d]; ++i) {
        const auto tag = static_cast<int>(int_value("an entity tag"));
        for (int k = 0; k < (d == 0 ? 3 : 6); ++k) real_value("an entity coordinate");
        const std::int64_t nphys = count(size_value("the number of physical tags"), "the number of physical tags", 100000);
        for (std::int64_t k = 0; k < nphys; ++k) {
          const auto phys = static_cast<int>(int_value("a physical tag"));
          if (k == 0) entity2physical_[{d, tag}] = phys;
        }
        if (d > 0) {
          const std::int64_t nb = count(size_value("the number of bounding entities"), "the number of bounding entities", 100000000);
          for (std::int64_t k = 0; k < nb; ++k) int_value("a bounding entity tag");
        }
      }
    }
    expect_end("Entities");
  }

  void finish_nodes(std::int64_t announced) {
    if (static_cast<std::int64_t>(out_.nodes.size()) != announced)
      REBAY_SCAN_FAIL(in_, "the $Nodes header announces " << announced << " nodes, its blocks hold "
                                                          << out_.nodes.size());
    tag2node_.build(out_.node_tags, in_, "node");
  }

  void read_nodes41() {
    if (binary()) in_.skip_line_end();
    const std::int64_t blocks = count(size_value("the number of node blocks"), "the number of node blocks");
    const std::int64_t total = count(size_value("the number of nodes"), "the number of nodes");
    size_value("the minimum node tag");
    size_value("the maximum node tag");
    out_.nodes.reserve(static_cast<std::size_t>(total));
    out_.node_tags.reserve(static_cast<std::size_t>(total));
    for (std::int64_t b = 0; b < blocks; ++b) {
      const auto dim = int_value("a node block's entity dimension");
      int_value("a node block's entity tag");
      const auto parametric = int_value("a node block's parametric flag");
      const std::int64_t n = count(size_value("a node block's size"), "a node block's size");
      if (static_cast<std::int64_t>(out_.nodes.size()) + n > total)
        REBAY_SCAN_FAIL(in_, "node block " << b + 1 << " holds " << n << " nodes, more than the " << total
                                           << " the $Nodes header announces");
      const std::size_t first = out_.nodes.size();
      for (std::int64_t i = 0; i < n; ++i) out_.node_tags.push_back(size_value("a node tag"));
      const int extra = parametric != 0 ? static_cast<int>(std::clamp<std::int64_t>(dim, 0, 3)) : 0;
      out_.nodes.resize(first + static_cast<std::size_t>(n));
      for (std::int64_t i = 0; i < n; ++i) {
        Vec3& x = out_.nodes[first + static_cast<std::size_t>(i)];
        for (int d = 0; d < 3; ++d) x[d] = real_value("a node coordinate");
        for (int k = 0; k < extra; ++k) real_value("a parametric coordinate");
      }
    }
    finish_nodes(total);
    expect_end("Nodes");
  }

  void read_nodes22() {
    const std::int64_t n = count(in_.integer("the number of nodes"), "the number of nodes");
    if (binary()) in_.skip_line_end();
    out_.nodes.resize(static_cast<std::size_t>(n));
    out_.node_tags.resize(static_cast<std::size_t>(n));
    for (std::int64_t i = 0; i < n; ++i) {
      if (section_ends_here())
        REBAY_SCAN_FAIL(in_, "the $Nodes section announces " << n << " nodes, but ends after " << i);
      out_.node_tags[static_cast<std::size_t>(i)] = int_value("a node tag");
      for (int d = 0; d < 3; ++d) out_.nodes[static_cast<std::size_t>(i)][d] = real_value("a node coordinate");
    }
    finish_nodes(n);
    expect_end("Nodes");
  }

  void check_type(int type) {
    if (supported_nodes(type) > 0) return;
    const std::string what = type_description(type);
    if (what.empty()) REBAY_SCAN_FAIL(in_, "unknown element type " << type);
    REBAY_SCAN_FAIL(in_, "element type " << type << " (" << what
                                         << ") is not supported; rebay reads 2-node lines (1), 3-node triangles "
                                            "(2) and 4-node tetrahedra (4), and ignores points (15)");
  }

  // Appends one element of `type` with file node tags `tags`.
  void add_element(int type, std::int64_t tag, const std::int64_t* node_tags, int physical, int entity) {
    GmshElements* target = nullptr;
    switch (type) {
      case 1: target = &out_.lines; break;
      case 2: target = &out_.triangles; break;
      case 4: target = &out_.tets; break;
      default: return;  // points
    }
    const int n = supported_nodes(type);
    for (int j = 0; j < n; ++j) {
      const Index v = tag2node_.find(node_tags[j]);
      if (v == kNone) REBAY_SCAN_FAIL(in_, "element " << tag << " uses node " << node_tags[j] << ", which $Nodes does not define");
      target->elem2vert.push_back(v);
    }
    target->elem2physical.push_back(physical);
    target->elem2entity.push_back(entity);
    target->elem2tag.push_back(tag);
  }

  void read_elements41() {
    out_.elements_line = in_.line();
    if (binary()) in_.skip_line_end();
    const std::int64_t blocks = count(size_value("the number of element blocks"), "the number of element blocks");
    const std::int64_t total = count(size_value("the number of elements"), "the number of elements", INT64_MAX);
    size_value("the minimum element tag");
    size_value("the maximum element tag");
    std::int64_t seen = 0;
    std::int64_t nodes[4];
    for (std::int64_t b = 0; b < blocks; ++b) {
      const auto dim = static_cast<int>(int_value("an element block's entity dimension"));
      const auto entity = static_cast<int>(int_value("an element block's entity tag"));
      const auto type = static_cast<int>(int_value("an element block's element type"));
      const std::int64_t n = count(size_value("an element block's size"), "an element block's size", INT64_MAX);
      check_type(type);
      if (seen + n > total)
        REBAY_SCAN_FAIL(in_, "element block " << b + 1 << " holds " << n << " elements, more than the " << total
                                              << " the $Elements header announces");
      const auto it = entity2physical_.find({dim, entity});
      const int physical = it == entity2physical_.end() ? 0 : it->second;
      const int nn = supported_nodes(type);
      for (std::int64_t i = 0; i < n; ++i) {
        if (section_ends_here())
          REBAY_SCAN_FAIL(in_, "element block " << b + 1 << " announces " << n << " elements, but ends after " << i);
        const std::int64_t tag = size_value("an element tag");
        for (int j = 0; j < nn; ++j) nodes[j] = size_value("an element's node tag");
        add_element(type, tag, nodes, physical, entity);
      }
      seen += n;
    }
    if (seen != total)
      REBAY_SCAN_FAIL(in_, "the $Elements header announces " << total << " elements, its blocks hold " << seen);
    expect_end("Elements");
  }

  void read_elements22() {
    out_.elements_line = in_.line();
    const std::int64_t total = count(in_.integer("the number of elements"), "the number of elements");
    std::int64_t nodes[4];
    std::vector<std::int64_t> tags;
    if (!binary()) {
      for (std::int64_t i = 0; i < total; ++i) {
        if (section_ends_here())
          REBAY_SCAN_FAIL(in_, "the $Elements section announces " << total << " elements, but ends after " << i);
        const std::int64_t tag = in_.integer("an element tag");
        const auto type = static_cast<int>(in_.integer("an element type"));
        check_type(type);
        const std::int64_t ntags = count(in_.integer("the number of element tags"), "the number of element tags", 1000);
        tags.resize(static_cast<std::size_t>(ntags));
        for (auto& t : tags) t = in_.integer("an element tag value");
        for (int j = 0; j < supported_nodes(type); ++j) nodes[j] = in_.integer("an element's node tag");
        add_element(type, tag, nodes, ntags > 0 ? static_cast<int>(tags[0]) : 0,
                    ntags > 1 ? static_cast<int>(tags[1]) : 0);
      }
    } else {
      in_.skip_line_end();
      std::int64_t seen = 0;
      while (seen < total) {
        const auto type = in_.raw<std::int32_t>("an element-type header");
        const std::int64_t n = count(in_.raw<std::int32_t>("the number of elements that follow"), "the number of elements that follow");
        const std::int64_t ntags = count(in_.raw<std::int32_t>("the number of element tags"), "the number of element tags", 1000);
        check_type(type);
        if (seen + n > total)
          REBAY_SCAN_FAIL(in_, "an element block holds " << n << " elements, more than the " << total << " announced");
        tags.resize(static_cast<std::size_t>(ntags));
        for (std::int64_t i = 0; i < n; ++i) {
          const std::int64_t tag = in_.raw<std::int32_t>("an element tag");
          for (auto& t : tags) t = in_.raw<std::int32_t>("an element tag value");
          for (int j = 0; j < supported_nodes(type); ++j) nodes[j] = in_.raw<std::int32_t>("an element's node tag");
          add_element(type, tag, nodes, ntags > 0 ? static_cast<int>(tags[0]) : 0,
                      ntags > 1 ? static_cast<int>(tags[1]) : 0);
        }
        seen += n;
      }
    }
    expect_end("Elements");
  }

  void read_view(bool on_nodes) {
    const char* section = on_nodes ? "NodeData" : "ElementData";
    GmshView view;
    view.on_nodes = on_nodes;
    const std::int64_t nstr = count(in_.integer("the number of string tags"), "the number of string tags", 1000);
    for (std::int64_t i = 0; i < nstr; ++i) {
      std::string s = in_.quoted("a string tag");
      if (i == 0) view.name = std::move(s);
    }
    const std::int64_t nreal = count(in_.integer("the number of real tags"), "the number of real tags", 1000);
    for (std::int64_t i = 0; i < nreal; ++i) in_.real("a real tag");
    const std::int64_t nint = count(in_.integer("the number of integer tags"), "the number of integer tags", 1000);
    std::int64_t ints[3] = {0, 1, 0};
    for (std::int64_t i = 0; i < nint; ++i) {
      const std::int64_t v = in_.integer("an integer tag");
      if (i < 3) ints[i] = v;
    }
    if (nint < 3) REBAY_SCAN_FAIL(in_, "$" << section << " needs 3 integer tags (time step, components, count); found " << nint);
    const std::int64_t step = ints[0];
    const int comps = static_cast<int>(ints[1]);
    if (comps < 1 || comps > 9) REBAY_SCAN_FAIL(in_, "$" << section << " '" << view.name << "' has " << comps << " components; 1 to 9 expected");
    const std::int64_t n = count(ints[2], "the number of values");
    if (view.name.empty()) view.name = on_nodes ? "node_data" : "element_data";
    view.components = comps;
    if (binary()) in_.skip_line_end();
    view.tags.resize(static_cast<std::size_t>(n));
    view.values.resize(static_cast<std::size_t>(n * comps));
    for (std::int64_t i = 0; i < n; ++i) {
      if (section_ends_here())
        REBAY_SCAN_FAIL(in_, "$" << section << " '" << view.name << "' announces " << n << " values, but ends after " << i);
      view.tags[static_cast<std::size_t>(i)] = int_value(on_nodes ? "a node tag" : "an element tag");
      for (int c = 0; c < comps; ++c) view.values[static_cast<std::size_t>(i * comps + c)] = real_value("a value");
    }
    expect_end(section);

    // Keep the last time step of each view; blocks of the same step (partitions) are merged.
    for (std::size_t k = 0; k < out_.views.size(); ++k) {
      GmshView& old = out_.views[k];
      if (old.name != view.name || old.on_nodes != on_nodes) continue;
      if (step < view_steps_[k]) return;
      if (step == view_steps_[k] && old.components == comps) {
        old.tags.insert(old.tags.end(), view.tags.begin(), view.tags.end());
        old.values.insert(old.values.end(), view.values.begin(), view.values.end());
      } else {
        old = std::move(view);
        view_steps_[k] = step;
      }
      return;
    }
    out_.views.push_back(std::move(view));
    view_steps_.push_back(step);
  }

  TextScanner in_;
  GmshMesh& out_;
  TagMap tag2node_;
  std::map<std::pair<int, int>, int> entity2physical_;
  std::vector<std::int64_t> view_steps_;
};

}  // namespace

std::string GmshMesh::marker_name(int dim, int physical, int entity) const {
  if (physical == 0) {
    static const char* const kKinds[] = {"point", "curve", "surface", "volume"};
    return std::string(kKinds[std::clamp(dim, 0, 3)]) + "_" + std::to_string(entity);
  }
  for (const GmshPhysicalName& p : physical_names)
    if (p.dim == dim && p.tag == physical) return p.name;
  return "physical_" + std::to_string(physical);
}

GmshMesh read_gmsh(const std::filesystem::path& path) {
  GmshMesh out;
  MshParser parser(path, out);
  parser.parse();
  return out;
}

}  // namespace rebay
