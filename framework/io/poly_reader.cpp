#include "io/poly_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.hpp"
#include "geometry/predicates.hpp"
#include "io/text_lines.hpp"

namespace rebay {

namespace {

// The non-empty, comment-free lines of the file with their numbers.
struct Lines {
  std::vector<std::pair<std::size_t, std::vector<std::string_view>>> rows;
  std::size_t next = 0;
  const std::string& source;

  Lines(std::string_view text, const std::string& src) : source(src) {
    std::size_t start = 0, number = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      ++number;
      auto fields = split_fields(text.substr(start, end - start));
      if (!fields.empty()) rows.emplace_back(number, std::move(fields));
      if (end == text.size()) break;
      start = end + 1;
    }
  }
  const std::vector<std::string_view>& take(const char* what) {
    REBAY_CHECK(next < rows.size(), source << ": the file ends where " << what << " was expected");
    return rows[next++].second;
  }
  std::size_t line() const { return rows[next - 1].first; }
  long long integer(std::string_view field, const char* what) {
    long long v = 0;
    REBAY_CHECK(parse_int(field, v), source << ":" << line() << ": " << what << ": '" << std::string(field)
                                            << "' is not an integer");
    return v;
  }
  double real(std::string_view field, const char* what) {
    double v = 0;
    REBAY_CHECK(parse_double(field, v), source << ":" << line() << ": " << what << ": '" << std::string(field)
                                               << "' is not a finite number");
    return v;
  }
  bool done() const { return next >= rows.size(); }
};

}  // namespace

PolyFile parse_poly(std::string_view text, const std::string& source) {
  Lines lines(text, source);
  PolyFile poly;
  const auto& header = lines.take("the vertex header '<count> 2 <attributes> <markers>'");
  REBAY_CHECK(header.size() >= 2, source << ":" << lines.line() << ": the vertex header needs '<count> 2 ...'");
  const long long nv = lines.integer(header[0], "vertex count");
  REBAY_CHECK(nv >= 0, source << ":" << lines.line() << ": negative vertex count");
  REBAY_CHECK(lines.integer(header[1], "dimension") == 2, source << ":" << lines.line() << ": dimension must be 2");
  REBAY_CHECK(nv != 0, source << ":" << lines.line()
                              << ": vertices listed in a separate .node file are not supported; put them in the .poly");
  const long long attributes = header.size() > 2 ? lines.integer(header[2], "attribute count") : 0;
  REBAY_CHECK(attributes >= 0, source << ":" << lines.line() << ": negative attribute count " << attributes);
  const long long markers = header.size() > 3 ? lines.integer(header[3], "marker flag") : 0;
  long long first_id = -1;
  for (long long i = 0; i < nv; ++i) {
    const auto& f = lines.take("a vertex line '<id> <x> <y>'");
    REBAY_CHECK(static_cast<long long>(f.size()) >= 3 + attributes + (markers ? 1 : 0) - (markers ? 1 : 0),
                source << ":" << lines.line() << ": a vertex line needs '<id> <x> <y>'");
    const long long id = lines.integer(f[0], "vertex id");
    if (i == 0) {
      REBAY_CHECK(id == 0 || id == 1, source << ":" << lines.line() << ": vertex ids must start at 0 or 1");
      first_id = id;
    }
    REBAY_CHECK(id == first_id + i, source << ":" << lines.line() << ": vertex id " << id << ", expected "
                                           << first_id + i);
    poly.vertices.emplace_back(lines.real(f[1], "x"), lines.real(f[2], "y"));
  }
  const auto& seg_header = lines.take("the segment header '<count> <markers>'");
  const long long ns = lines.integer(seg_header[0], "segment count");
  const long long seg_markers = seg_header.size() > 1 ? lines.integer(seg_header[1], "marker flag") : 0;
  for (long long i = 0; i < ns; ++i) {
    const auto& f = lines.take("a segment line '<id> <a> <b> [marker]'");
    REBAY_CHECK(f.size() >= 3, source << ":" << lines.line() << ": a segment line needs '<id> <a> <b>'");
    std::array<long long, 3> s{lines.integer(f[1], "endpoint") - first_id, lines.integer(f[2], "endpoint") - first_id,
                               (seg_markers && f.size() > 3) ? lines.integer(f[3], "marker") : 0};
    for (int k = 0; k < 2; ++k)
      REBAY_CHECK(s[k] >= 0 && s[k] < nv, source << ":" << lines.line() << ": endpoint " << s[k] + first_id
                                                  << " is not a vertex id");
    REBAY_CHECK(s[0] != s[1], source << ":" << lines.line() << ": a segment joins a vertex to itself");
    poly.segments.push_back(s);
  }
  if (!lines.done()) {
    const auto& hole_header = lines.take("the hole count");
    const long long nh = lines.integer(hole_header[0], "hole count");
    for (long long i = 0; i < nh; ++i) {
      const auto& f = lines.take("a hole line '<id> <x> <y>'");
      REBAY_CHECK(f.size() >= 3, source << ":" << lines.line() << ": a hole line needs '<id> <x> <y>'");
      poly.holes.emplace_back(lines.real(f[1], "x"), lines.real(f[2], "y"));
    }
  }
  return poly;
}

PolyFile read_poly_file(const std::filesystem::path& path) {
  return parse_poly(read_text_file(path), path.string());
}

Domain poly_to_domain(const PolyFile& poly, const std::string& source,
                      const std::map<long long, std::string>& marker_names) {
  const std::size_t nv = poly.vertices.size();
  std::vector<std::vector<std::size_t>> vert2seg(nv);
  for (std::size_t s = 0; s < poly.segments.size(); ++s)
    for (int k = 0; k < 2; ++k) vert2seg[poly.segments[s][k]].push_back(s);
  for (std::size_t v = 0; v < nv; ++v) {
    REBAY_CHECK(vert2seg[v].size() == 2, source << ": vertex " << v << " (" << poly.vertices[v].x() << ", "
                                                << poly.vertices[v].y() << ") is on " << vert2seg[v].size()
                                                << " segments; rebay needs every vertex on exactly two "
                                                   "(closed boundary loops)");
  }
  auto marker_name = [&](long long m) {
    const auto it = marker_names.find(m);
    return it != marker_names.end() ? it->second : "marker_" + std::to_string(m);
  };
  std::vector<char> used(poly.segments.size(), 0);
  struct Loop {
    std::vector<Vec2> points;
    std::vector<std::string> markers;
    double area = 0;
  };
  std::vector<Loop> loops;
  for (std::size_t s0 = 0; s0 < poly.segments.size(); ++s0) {
    if (used[s0]) continue;
    Loop loop;
    std::size_t s = s0;
    std::size_t v = static_cast<std::size_t>(poly.segments[s0][0]);
    while (!used[s]) {
      used[s] = 1;
      loop.points.push_back(poly.vertices[v]);
      loop.markers.push_back(marker_name(poly.segments[s][2]));
      v = static_cast<std::size_t>(poly.segments[s][0]) == v ? static_cast<std::size_t>(poly.segments[s][1])
                                                               : static_cast<std::size_t>(poly.segments[s][0]);
      s = vert2seg[v][0] == s ? vert2seg[v][1] : vert2seg[v][0];
    }
    for (std::size_t i = 0; i < loop.points.size(); ++i) {
      const Vec2& a = loop.points[i];
      const Vec2& b = loop.points[(i + 1) % loop.points.size()];
      loop.area += 0.5 * (a.x() * b.y() - a.y() * b.x());
    }
    loops.push_back(std::move(loop));
  }
  REBAY_CHECK(!loops.empty(), source << ": no segments: a .poly domain needs closed boundary loops");
  std::stable_sort(loops.begin(), loops.end(),
                   [](const Loop& a, const Loop& b) { return std::fabs(a.area) > std::fabs(b.area); });
  Domain domain;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const std::string name = l == 0 ? "outer" : "hole_" + std::to_string(l);
    if (l > 0) {
      // This loop must contain one of the file's hole points (exact crossing test).
      const Loop& loop = loops[l];
      bool has_hole = false;
      for (const Vec2& h : poly.holes) {
        bool inside = false;
        for (std::size_t i = 0; i < loop.points.size(); ++i) {
          const Vec2& a = loop.points[i];
          const Vec2& b = loop.points[(i + 1) % loop.points.size()];
          if ((a.y() > h.y()) == (b.y() > h.y())) continue;
          const int o = orient2d(a, b, h);
          if ((b.y() > a.y()) ? o > 0 : o < 0) inside = !inside;
        }
        has_hole = has_hole || inside;
      }
      REBAY_CHECK(has_hole, source << ": the loop through (" << loop.points[0].x() << ", " << loop.points[0].y()
                                   << ") has no hole point inside; rebay meshes the region between the "
                                      "outer loop and the holes, so list a hole point in it");
    }
    domain.loops.push_back(make_polygon(name, loops[l].points, loops[l].markers));
  }
  return domain;
}

}  // namespace rebay
