#include "io/su2_reader.hpp"

#include <charconv>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "io/mesh_import.hpp"
#include "io/text_scanner.hpp"

namespace rebay {

namespace {

using io::TextScanner;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Splits a data line into at most `max` numbers; returns how many were found.
template <class T>
int split_numbers(TextScanner& in, std::string_view line, T* out, int max, const char* what) {
  int n = 0;
  std::size_t i = 0;
  while (true) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (n == max)
      REBAY_SCAN_FAIL(in, "too many values on this " << what << " line (at most " << max << " expected): '"
                                                     << line << "'");
    std::string_view tok = line.substr(i, j - i);
    if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
    const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), out[n]);
    if (ec != std::errc() || end != tok.data() + tok.size())
      REBAY_SCAN_FAIL(in, "expected a number in this " << what << " line, found '" << line.substr(i, j - i)
                                                       << "'");
    ++n;
    i = j;
  }
  return n;
}

// The next line that is neither blank nor a comment.
std::optional<std::string_view> next_content_line(TextScanner& in) {
  while (auto line = in.next_line()) {
    const std::string_view t = trim(*line);
    if (t.empty() || t.front() == '%') continue;
    return t;
  }
  return std::nullopt;
}

std::string_view require_line(TextScanner& in, const std::string& what) {
  auto line = next_content_line(in);
  if (!line) in.fail_eof(what);
  return *line;
}

// "KEY= value" -> (KEY, value); false if the line has no '='.
bool split_keyword(std::string_view line, std::string_view& key, std::string_view& value) {
  const std::size_t eq = line.find('=');
  if (eq == std::string_view::npos) return false;
  key = trim(line.substr(0, eq));
  value = trim(line.substr(eq + 1));
  return true;
}

std::int64_t count_value(TextScanner& in, std::string_view key, std::string_view value) {
  std::int64_t v[2] = {0, 0};
  const int n = split_numbers(in, value, v, 2, "count");
  if (n < 1 || v[0] < 0) REBAY_SCAN_FAIL(in, key << "= needs a non-negative count, found '" << value << "'");
  return v[0];
}

const char* su2_type_name(std::int64_t type) {
  switch (type) {
    case 1: return "vertex";
    case 3: return "line";
    case 5: return "triangle";
    case 9: return "quadrilateral";
    case 10: return "tetrahedron";
    case 12: return "hexahedron";
    case 13: return "prism";
    case 14: return "pyramid";
    default: return nullptr;
  }
}

int su2_type_nodes(std::int64_t type) {
  switch (type) {
    case 3: return 2;
    case 5: return 3;
    case 10: return 4;
    default: return 0;
  }
}

struct Block {
  std::vector<Index> elem2vert;
  std::vector<int> elem2line;  // line number of each element, for index errors found later
};

// Reads `count` element lines of `wanted` type into `block`.
void read_elements(TextScanner& in, std::int64_t count, std::int64_t wanted, const std::string& where,
                   Block& block, std::vector<Index>* markers = nullptr, Index marker = 0) {
  const int per = su2_type_nodes(wanted);
  for (std::int64_t e = 0; e < count; ++e) {
    const std::string_view line =
        require_line(in, "element " + std::to_string(e + 1) + " of " + std::to_string(count) + " in " + where);
    if (line.find('=') != std::string_view::npos)
      REBAY_SCAN_FAIL(in, where << " announces " << count << " elements, but the section ends after " << e
                                << " (found '" << line << "')");
    std::int64_t v[10];
    const int n = split_numbers(in, line, v, 10, "element");
    if (n >= 1 && v[0] != wanted) {
      const char* name = su2_type_name(v[0]);
      if (name == nullptr) REBAY_SCAN_FAIL(in, "unknown SU2 element type " << v[0] << " in " << where);
      REBAY_SCAN_FAIL(in, "element type " << v[0] << " (" << name << ") in " << where << "; rebay reads only "
                                          << su2_type_name(wanted) << "s (type " << wanted << ") here");
    }
    if (n != per + 1 && n != per + 2)
      REBAY_SCAN_FAIL(in, "a " << su2_type_name(wanted) << " line needs the type and " << per
                               << " point indices (and an optional element index); found " << n
                               << " values");
    for (int j = 0; j < per; ++j) {
      if (v[1 + j] < 0 || v[1 + j] > 0x7fffffff) REBAY_SCAN_FAIL(in, "point index " << v[1 + j] << " is out of range");
      block.elem2vert.push_back(static_cast<Index>(v[1 + j]));
    }
    block.elem2line.push_back(in.line());
    if (markers != nullptr) markers->push_back(marker);
  }
}

void check_block(const TextScanner& in, const Block& block, int per, std::int64_t npoin, const char* what) {
  for (std::size_t i = 0; i < block.elem2vert.size(); ++i) {
    if (block.elem2vert[i] >= npoin)
      throw Error(in.path().string() + ":" + std::to_string(block.elem2line[i / static_cast<std::size_t>(per)]) +
                  ": " + what + " uses point " + std::to_string(block.elem2vert[i]) + ", but NPOIN= " +
                  std::to_string(npoin) + " (points 0.." + std::to_string(npoin - 1) + ")");
  }
}

}  // namespace

Su2Mesh read_su2(const std::filesystem::path& path) {
  TextScanner in(path);
  int dim = 0;
  std::int64_t npoin = -1, nmark = -1;
  Block elems, belems;
  std::vector<Index> belem2marker;
  std::vector<std::string> names;
  std::vector<double> coords;
  bool have_elems = false;

  while (auto maybe = next_content_line(in)) {
    std::string_view key, value;
    if (!split_keyword(*maybe, key, value))
      REBAY_SCAN_FAIL(in, "expected a 'KEYWORD= value' line (NDIME, NELEM, NPOIN, NMARK, MARKER_TAG), found '"
                              << *maybe << "' (more lines than the section's count announced?)");
    if (key == "NDIME") {
      const std::int64_t d = count_value(in, key, value);
      if (d != 2 && d != 3) REBAY_SCAN_FAIL(in, "NDIME= " << value << "; 2 or 3 is needed");
      dim = static_cast<int>(d);
    } else if (key == "NZONE") {
      if (count_value(in, key, value) != 1)
        REBAY_SCAN_FAIL(in, "NZONE= " << value << ": multi-zone SU2 files are not supported; one zone is needed");
    } else if (key == "IZONE") {
      // single zone marker, nothing to do
    } else if (key == "NELEM") {
      if (dim == 0) REBAY_SCAN_FAIL(in, "NELEM= before NDIME=; the file must start with NDIME= 2 or 3");
      if (have_elems) REBAY_SCAN_FAIL(in, "a second NELEM= section");
      have_elems = true;
      read_elements(in, count_value(in, key, value), dim == 2 ? 5 : 10, "NELEM", elems);
    } else if (key == "NPOIN") {
      if (dim == 0) REBAY_SCAN_FAIL(in, "NPOIN= before NDIME=; the file must start with NDIME= 2 or 3");
      if (npoin >= 0) REBAY_SCAN_FAIL(in, "a second NPOIN= section");
      npoin = count_value(in, key, value);
      if (npoin > 0x7fffffff) REBAY_SCAN_FAIL(in, "NPOIN= " << npoin << " is more than rebay's 32-bit indices hold");
      coords.reserve(static_cast<std::size_t>(npoin * dim));
      for (std::int64_t i = 0; i < npoin; ++i) {
        const std::string_view line =
            require_line(in, "point " + std::to_string(i + 1) + " of NPOIN= " + std::to_string(npoin));
        if (line.find('=') != std::string_view::npos)
          REBAY_SCAN_FAIL(in, "NPOIN= announces " << npoin << " points, but the section ends after "
                                        << i << " (found '" << line << "')");
        double v[5];
        const int n = split_numbers(in, line, v, 5, "point");
        if (n < dim || n > dim + 2)
          REBAY_SCAN_FAIL(in, "a point line needs " << dim << " coordinates (and optional indices); found "
                                                    << n << " values (" << npoin << " points announced, this is point "
                                                    << i + 1 << ")");
        coords.insert(coords.end(), v, v + dim);
      }
    } else if (key == "NMARK") {
      if (dim == 0) REBAY_SCAN_FAIL(in, "NMARK= before NDIME=");
      if (nmark >= 0) REBAY_SCAN_FAIL(in, "a second NMARK= section");
      nmark = count_value(in, key, value);
      for (std::int64_t m = 0; m < nmark; ++m) {
        const std::string where = "marker " + std::to_string(m + 1) + " of NMARK= " + std::to_string(nmark);
        std::string_view k, tag;
        std::string_view line = require_line(in, "MARKER_TAG= for " + where);
        if (!split_keyword(line, k, tag) || k != "MARKER_TAG")
          REBAY_SCAN_FAIL(in, "expected 'MARKER_TAG= <name>' for " << where << ", found '" << line << "'");
        if (tag.empty()) REBAY_SCAN_FAIL(in, "MARKER_TAG= without a name");
        std::string_view count;
        line = require_line(in, "MARKER_ELEMS= for marker '" + std::string(tag) + "'");
        if (!split_keyword(line, k, count) || k != "MARKER_ELEMS")
          REBAY_SCAN_FAIL(in, "expected 'MARKER_ELEMS= <count>' after MARKER_TAG= " << tag << ", found '" << line
                                                                                   << "'");
        const std::int64_t nb = count_value(in, k, count);
        Index marker = kNone;
        for (std::size_t i = 0; i < names.size(); ++i)
          if (names[i] == tag) marker = static_cast<Index>(i);
        if (marker == kNone) {
          marker = static_cast<Index>(names.size());
          names.emplace_back(tag);
        }
        read_elements(in, nb, dim == 2 ? 3 : 5, "marker '" + std::string(tag) + "'", belems, &belem2marker,
                      marker);
      }
    } else if (key == "MARKER_TAG" || key == "MARKER_ELEMS") {
      REBAY_SCAN_FAIL(in, key << "= outside the NMARK= section (more markers than NMARK= announced?)");
    }
    // Other keywords (FFD_NBOX=, FFD_NLEVEL=, ...) carry nothing rebay needs.
  }

  REBAY_CHECK(dim != 0, path.string() << ": no NDIME= line; not an SU2 mesh file");
  REBAY_CHECK(have_elems, path.string() << ": no NELEM= section");
  REBAY_CHECK(npoin >= 0, path.string() << ": no NPOIN= section");
  const int per = dim == 2 ? 3 : 4;
  check_block(in, elems, per, npoin, dim == 2 ? "a triangle" : "a tetrahedron");
  check_block(in, belems, per - 1, npoin, "a boundary element");

  Su2Mesh out;
  out.dim = dim;
  if (dim == 2) {
    Mesh2& mesh = out.mesh2;
    mesh.points.resize(static_cast<std::size_t>(npoin));
    for (std::size_t i = 0; i < mesh.points.size(); ++i) mesh.points[i] = Vec2(coords[2 * i], coords[2 * i + 1]);
    mesh.tri2vert = std::move(elems.elem2vert);
    mesh.bedge2vert = std::move(belems.elem2vert);
    mesh.bedge2marker = std::move(belem2marker);
    mesh.marker_names = std::move(names);
    io::check_and_orient(mesh, path);
  } else {
    Mesh3& mesh = out.mesh3;
    mesh.points.resize(static_cast<std::size_t>(npoin));
    for (std::size_t i = 0; i < mesh.points.size(); ++i)
      mesh.points[i] = Vec3(coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]);
    mesh.tet2vert = std::move(elems.elem2vert);
    mesh.bface2vert = std::move(belems.elem2vert);
    mesh.bface2marker = std::move(belem2marker);
    mesh.marker_names = std::move(names);
    io::check_and_orient(mesh, path);
  }
  return out;
}

}  // namespace rebay
