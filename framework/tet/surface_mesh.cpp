#include "tet/surface_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <unordered_map>

#include <Eigen/Geometry>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/text_lines.hpp"

namespace rebay {

Index SurfaceMesh::marker_id(const std::string& name) {
  for (std::size_t i = 0; i < marker_names.size(); ++i)
    if (marker_names[i] == name) return static_cast<Index>(i);
  marker_names.push_back(name);
  return static_cast<Index>(marker_names.size()) - 1;
}

SurfaceMesh read_off(const std::filesystem::path& path, const std::string& marker) {
  const std::string text = read_text_file(path);
  const std::string file = path.string();
  // Tokens with their line numbers ('#' starts a comment).
  std::vector<std::pair<std::string_view, std::size_t>> tokens;
  std::size_t start = 0, line = 0;
  const std::string_view all(text);
  while (start <= all.size()) {
    std::size_t end = all.find('\n', start);
    if (end == std::string_view::npos) end = all.size();
    ++line;
    for (std::string_view f : split_fields(all.substr(start, end - start))) tokens.emplace_back(f, line);
    if (end == all.size()) break;
    start = end + 1;
  }
  std::size_t next = 0;
  auto take = [&](const char* what) -> std::pair<std::string_view, std::size_t> {
    REBAY_CHECK(next < tokens.size(), file << ": the file ends where " << what << " was expected");
    return tokens[next++];
  };
  auto integer = [&](const char* what) {
    const auto [tok, at] = take(what);
    long long v = 0;
    REBAY_CHECK(parse_int(tok, v) && v >= 0,
                file << ":" << at << ": " << what << ": '" << std::string(tok) << "' is not a count >= 0");
    return v;
  };
  auto number = [&](const char* what) {
    const auto [tok, at] = take(what);
    double v = 0;
    REBAY_CHECK(parse_double(tok, v),
                file << ":" << at << ": " << what << ": '" << std::string(tok) << "' is not a finite number");
    return v;
  };
  const auto [header, header_line] = take("the OFF header");
  REBAY_CHECK(header == "OFF", file << ":" << header_line << ": expected the header 'OFF', got '"
                                    << std::string(header) << "' (only plain OFF is read)");
  const long long nv = integer("the number of vertices");
  const long long nf = integer("the number of faces");
  integer("the number of edges");
  REBAY_CHECK(nv >= 4 && nf >= 4, file << ": a closed surface needs at least 4 vertices and 4 faces, got "
                                       << nv << " and " << nf);
  SurfaceMesh s;
  const Index m = s.marker_id(marker);
  s.points.resize(static_cast<std::size_t>(nv));
  for (Vec3& p : s.points) {
    const double x = number("a vertex x"), y = number("a vertex y"), z = number("a vertex z");
    p = Vec3(x, y, z);
  }
  for (long long f = 0; f < nf; ++f) {
    const long long k = integer("a face's vertex count");
    const std::size_t at = tokens[next - 1].second;
    REBAY_CHECK(k >= 3, file << ":" << at << ": face " << f << " has " << k << " vertices; at least 3 are needed");
    std::vector<Index> ids;
    for (long long j = 0; j < k; ++j) {
      const long long v = integer("a face's vertex index");
      REBAY_CHECK(v < nv, file << ":" << at << ": face " << f << " uses vertex " << v << " but there are only "
                               << nv << " (indices start at 0)");
      ids.push_back(static_cast<Index>(v));
    }
    // Colour values may follow the indices on the same line: skip them.
    while (next < tokens.size() && tokens[next].second == at) ++next;
    for (long long j = 1; j + 1 < k; ++j) {
      s.tri2vert.insert(s.tri2vert.end(), {ids[0], ids[static_cast<std::size_t>(j)], ids[static_cast<std::size_t>(j) + 1]});
      s.tri2marker.push_back(m);
    }
  }
  return s;
}

void write_off(const std::filesystem::path& path, const SurfaceMesh& surface) {
  atomic_write_stream(path, [&](std::ostream& out) {
    out << "OFF\n" << surface.num_points() << " " << surface.num_triangles() << " 0\n";
    char buf[128];
    for (const Vec3& p : surface.points) {
      std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
      out << buf;
    }
    for (Index t = 0; t < surface.num_triangles(); ++t)
      out << "3 " << surface.tri2vert[3 * t] << " " << surface.tri2vert[3 * t + 1] << " "
          << surface.tri2vert[3 * t + 2] << "\n";
  });
}

void append_surface(SurfaceMesh& into, const SurfaceMesh& part, bool flip) {
  const Index offset = into.num_points();
  into.points.insert(into.points.end(), part.points.begin(), part.points.end());
  for (Index t = 0; t < part.num_triangles(); ++t) {
    const Index* v = &part.tri2vert[3 * t];
    if (flip) {
      into.tri2vert.insert(into.tri2vert.end(), {v[0] + offset, v[2] + offset, v[1] + offset});
    } else {
      into.tri2vert.insert(into.tri2vert.end(), {v[0] + offset, v[1] + offset, v[2] + offset});
    }
    into.tri2marker.push_back(into.marker_id(part.marker_names[part.tri2marker[t]]));
  }
}

double enclosed_volume6(const SurfaceMesh& surface) {
  double v = 0;
  for (Index t = 0; t < surface.num_triangles(); ++t) {
    const Vec3& a = surface.points[surface.tri2vert[3 * t]];
    const Vec3& b = surface.points[surface.tri2vert[3 * t + 1]];
    const Vec3& c = surface.points[surface.tri2vert[3 * t + 2]];
    v += a.dot(b.cross(c));
  }
  return v;
}

void check_closed_surface(const SurfaceMesh& surface, const std::string& what) {
  std::unordered_map<std::uint64_t, int> directed;
  auto key = [](Index a, Index b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
  };
  auto where = [&](Index a) {
    const Vec3& p = surface.points[a];
    std::ostringstream o;
    o << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
    return o.str();
  };
  for (Index t = 0; t < surface.num_triangles(); ++t) {
    const Index* v = &surface.tri2vert[3 * t];
    REBAY_CHECK(v[0] != v[1] && v[1] != v[2] && v[2] != v[0], what << ": triangle " << t << " repeats a vertex");
    for (int j = 0; j < 3; ++j) {
      const Index a = v[j], b = v[(j + 1) % 3];
      REBAY_CHECK(++directed[key(a, b)] == 1, what << ": the edge " << where(a) << " - " << where(b)
                                                   << " is used twice in the same direction (inconsistent"
                                                      " orientation or a non-manifold edge)");
    }
  }
  for (const auto& [k, count] : directed) {
    const Index a = static_cast<Index>(k >> 32), b = static_cast<Index>(k & 0xFFFFFFFFu);
    REBAY_CHECK(directed.count(key(b, a)), what << ": the surface is not closed: the edge " << where(a) << " - "
                                                << where(b) << " has a triangle on one side only");
  }
  std::map<std::array<double, 3>, Index> seen;
  std::vector<char> used(surface.points.size(), 0);
  for (Index v : surface.tri2vert) used[v] = 1;
  for (Index i = 0; i < surface.num_points(); ++i) {
    if (!used[i]) continue;
    const Vec3& p = surface.points[i];
    const auto [it, fresh] = seen.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, i);
    REBAY_CHECK(fresh, what << ": vertices " << it->second << " and " << i << " are the same point " << where(i));
  }
}

SurfaceMesh make_icosphere(const Vec3& centre, double radius, int n, const std::string& marker) {
  REBAY_CHECK(n >= 1 && radius > 0, "icosphere: needs n >= 1 and radius > 0");
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  std::vector<Vec3> ico;
  for (double s : {-1.0, 1.0})
    for (double t : {-1.0, 1.0}) {
      ico.emplace_back(0, s, t * phi);
      ico.emplace_back(s, t * phi, 0);
      ico.emplace_back(t * phi, 0, s);
    }
  // The 20 faces: triples of mutually adjacent vertices (edge length 2), oriented outwards.
  std::vector<std::array<int, 3>> faces;
  auto adjacent = [&](int i, int j) { return std::fabs((ico[i] - ico[j]).norm() - 2.0) < 1e-9; };
  for (int i = 0; i < 12; ++i)
    for (int j = i + 1; j < 12; ++j)
      for (int k = j + 1; k < 12; ++k) {
        if (!adjacent(i, j) || !adjacent(j, k) || !adjacent(i, k)) continue;
        const bool outward = (ico[j] - ico[i]).cross(ico[k] - ico[i]).dot(ico[i] + ico[j] + ico[k]) > 0;
        faces.push_back(outward ? std::array<int, 3>{i, j, k} : std::array<int, 3>{i, k, j});
      }
  SurfaceMesh s;
  const Index m = s.marker_id(marker);
  // A grid point is sum_v w_v ico[v] / n with integer weights; keyed by its weights so that points on
  // shared edges are computed once (identically for both faces).
  std::map<std::vector<std::pair<int, int>>, Index> ids;
  auto point = [&](const std::array<int, 3>& f, int i, int j) {
    std::vector<std::pair<int, int>> w;
    const int weights[3] = {n - i - j, i, j};
    for (int c = 0; c < 3; ++c)
      if (weights[c] > 0) w.emplace_back(f[c], weights[c]);
    std::sort(w.begin(), w.end());
    const auto [it, fresh] = ids.emplace(w, s.num_points());
    if (fresh) {
      Vec3 x = Vec3::Zero();
      for (auto [v, wt] : w) x += static_cast<double>(wt) * ico[v];
      s.points.push_back(centre + radius * x.normalized());
    }
    return it->second;
  };
  for (const auto& f : faces)
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        s.tri2vert.insert(s.tri2vert.end(), {point(f, i, j), point(f, i + 1, j), point(f, i, j + 1)});
        s.tri2marker.push_back(m);
        if (i + j + 2 <= n) {
          s.tri2vert.insert(s.tri2vert.end(), {point(f, i + 1, j), point(f, i + 1, j + 1), point(f, i, j + 1)});
          s.tri2marker.push_back(m);
        }
      }
  return s;
}

}  // namespace rebay
