#include "io/mesh_import.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_map>

#include "core/error.hpp"
#include "geometry/predicates.hpp"

namespace rebay::io {

namespace {

void check_indices(const std::vector<Index>& elem2vert, int per, Index num_points,
                   const std::filesystem::path& file, const char* what) {
  for (std::size_t i = 0; i < elem2vert.size(); ++i) {
    const Index v = elem2vert[i];
    REBAY_CHECK(v >= 0 && v < num_points,
                file.string() << ": " << what << " " << i / static_cast<std::size_t>(per)
                              << " refers to point " << v << ", but the mesh has " << num_points
                              << " points (0.." << num_points - 1 << ")");
  }
}

std::uint64_t edge_key(Index a, Index b) {
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (static_cast<std::uint64_t>(hi) << 32) | lo;
}

// Key of a triangle as its sorted vertex triple (21 bits each would limit meshes; use a struct).
struct FaceKey {
  std::array<Index, 3> v;
  bool operator==(const FaceKey& o) const { return v == o.v; }
};
struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (Index x : k.v) h = (h ^ static_cast<std::uint32_t>(x)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};
FaceKey face_key(Index a, Index b, Index c) {
  FaceKey k{{a, b, c}};
  std::sort(k.v.begin(), k.v.end());
  return k;
}

// The faces of a positive tetrahedron (v0, v1, v2, v3), each counter-clockwise seen from outside.
constexpr int kTetFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

// True if (a, b, c) is an even permutation (rotation) of (x, y, z).
bool same_rotation(Index a, Index b, Index c, Index x, Index y, Index z) {
  return (a == x && b == y && c == z) || (a == y && b == z && c == x) || (a == z && b == x && c == y);
}

}  // namespace

void check_and_orient(Mesh2& mesh, const std::filesystem::path& file) {
  REBAY_CHECK(mesh.tri2vert.size() % 3 == 0 && mesh.bedge2vert.size() % 2 == 0 &&
                  mesh.bedge2marker.size() * 2 == mesh.bedge2vert.size(),
              file.string() << ": inconsistent mesh arrays");
  const Index np = mesh.num_points();
  check_indices(mesh.tri2vert, 3, np, file, "triangle");
  check_indices(mesh.bedge2vert, 2, np, file, "boundary edge");
  for (Index m : mesh.bedge2marker)
    REBAY_CHECK(m >= 0 && m < static_cast<Index>(mesh.marker_names.size()),
                file.string() << ": boundary marker index " << m << " has no name ("
                              << mesh.marker_names.size() << " markers)");

  for (Index t = 0; t < mesh.num_triangles(); ++t) {
    Index* v = &mesh.tri2vert[3 * t];
    const int s = orient2d(mesh.points[v[0]].data(), mesh.points[v[1]].data(),
                           mesh.points[v[2]].data());
    REBAY_CHECK(s != 0, file.string() << ": triangle " << t << " (points " << v[0] << ", " << v[1]
                                      << ", " << v[2] << ") is degenerate (zero area)");
    if (s < 0) std::swap(v[1], v[2]);
  }

  // Directed triangle edges between boundary points: key -> bit 1 if some triangle runs a->b with
  // a < b, bit 2 if one runs b->a. (Only edges with both ends on the boundary can be boundary edges.)
  std::vector<char> on_boundary(mesh.points.size(), 0);
  for (Index v : mesh.bedge2vert) on_boundary[static_cast<std::size_t>(v)] = 1;
  std::unordered_map<std::uint64_t, int> edge_dir;
  edge_dir.reserve(2 * mesh.bedge2vert.size());
  for (Index t = 0; t < mesh.num_triangles() && !mesh.bedge2vert.empty(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const Index a = mesh.tri2vert[3 * t + k];
      const Index b = mesh.tri2vert[3 * t + (k + 1) % 3];
      if (!on_boundary[static_cast<std::size_t>(a)] || !on_boundary[static_cast<std::size_t>(b)]) continue;
      edge_dir[edge_key(a, b)] |= (a < b) ? 1 : 2;
    }
  }
  for (Index e = 0; e < mesh.num_boundary_edges(); ++e) {
    Index& a = mesh.bedge2vert[2 * e];
    Index& b = mesh.bedge2vert[2 * e + 1];
    const auto it = edge_dir.find(edge_key(a, b));
    REBAY_CHECK(it != edge_dir.end(),
                file.string() << ": boundary edge " << e << " (points " << a << ", " << b
                              << ", marker '" << mesh.marker_names[mesh.bedge2marker[e]]
                              << "') is not an edge of any triangle");
    const int want = (a < b) ? 1 : 2;  // a triangle running a->b has the edge's domain on the left
    if (it->second != 3 && it->second != want) std::swap(a, b);
  }
}

void check_and_orient(Mesh3& mesh, const std::filesystem::path& file) {
  REBAY_CHECK(mesh.tet2vert.size() % 4 == 0 && mesh.bface2vert.size() % 3 == 0 &&
                  mesh.bface2marker.size() * 3 == mesh.bface2vert.size(),
              file.string() << ": inconsistent mesh arrays");
  const Index np = mesh.num_points();
  check_indices(mesh.tet2vert, 4, np, file, "tetrahedron");
  check_indices(mesh.bface2vert, 3, np, file, "boundary face");
  for (Index m : mesh.bface2marker)
    REBAY_CHECK(m >= 0 && m < static_cast<Index>(mesh.marker_names.size()),
                file.string() << ": boundary marker index " << m << " has no name");

  for (Index t = 0; t < mesh.num_tets(); ++t) {
    Index* v = &mesh.tet2vert[4 * t];
    const int s = orient3d(mesh.points[v[0]].data(), mesh.points[v[1]].data(),
                           mesh.points[v[2]].data(), mesh.points[v[3]].data());
    REBAY_CHECK(s != 0, file.string() << ": tetrahedron " << t << " is degenerate (zero volume)");
    if (s < 0) std::swap(v[2], v[3]);
  }

  // Outward faces of the tets: sorted key -> (outward rotation, count).
  struct Outward {
    std::array<Index, 3> v;
    int count;
  };
  std::vector<char> on_boundary(mesh.points.size(), 0);
  for (Index v : mesh.bface2vert) on_boundary[static_cast<std::size_t>(v)] = 1;
  std::unordered_map<FaceKey, Outward, FaceKeyHash> faces;
  faces.reserve(2 * mesh.bface2vert.size());
  for (Index t = 0; t < mesh.num_tets() && !mesh.bface2vert.empty(); ++t) {
    const Index* v = &mesh.tet2vert[4 * t];
    for (const auto& f : kTetFaces) {
      if (!on_boundary[static_cast<std::size_t>(v[f[0]])] || !on_boundary[static_cast<std::size_t>(v[f[1]])] ||
          !on_boundary[static_cast<std::size_t>(v[f[2]])])
        continue;
      auto [it, fresh] = faces.try_emplace(face_key(v[f[0]], v[f[1]], v[f[2]]),
                                           Outward{{v[f[0]], v[f[1]], v[f[2]]}, 0});
      ++it->second.count;
      (void)fresh;
    }
  }
  for (Index f = 0; f < mesh.num_boundary_faces(); ++f) {
    Index* v = &mesh.bface2vert[3 * f];
    const auto it = faces.find(face_key(v[0], v[1], v[2]));
    REBAY_CHECK(it != faces.end(), file.string() << ": boundary face " << f << " (points " << v[0]
                                                 << ", " << v[1] << ", " << v[2]
                                                 << ") is not a face of any tetrahedron");
    const auto& o = it->second.v;
    if (it->second.count == 1 && !same_rotation(v[0], v[1], v[2], o[0], o[1], o[2]))
      std::swap(v[1], v[2]);
  }
}

void derive_boundary(Mesh2& mesh, const std::vector<Index>& point_markers) {
  mesh.bedge2vert.clear();
  mesh.bedge2marker.clear();
  if (mesh.marker_names.empty()) mesh.marker_names = {"boundary"};
  const auto nm = static_cast<Index>(mesh.marker_names.size());
  std::unordered_map<std::uint64_t, int> count;
  count.reserve(mesh.tri2vert.size());
  for (Index t = 0; t < mesh.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k)
      ++count[edge_key(mesh.tri2vert[3 * t + k], mesh.tri2vert[3 * t + (k + 1) % 3])];
  auto marker_of = [&](Index v) -> Index {
    if (point_markers.empty()) return kNone;
    const Index m = point_markers[v];
    return (m >= 0 && m < nm) ? m : kNone;
  };
  for (Index t = 0; t < mesh.num_triangles(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const Index a = mesh.tri2vert[3 * t + k];
      const Index b = mesh.tri2vert[3 * t + (k + 1) % 3];
      if (count[edge_key(a, b)] != 1) continue;
      // Approximate at corners, where the two end points may carry different markers: the start
      // point's marker, else the end point's (exact markers come only from the file's edges).
      Index m = marker_of(a);
      if (m == kNone) m = marker_of(b);
      mesh.bedge2vert.insert(mesh.bedge2vert.end(), {a, b});
      mesh.bedge2marker.push_back(m == kNone ? 0 : m);
    }
  }
}

void derive_boundary(Mesh3& mesh, const std::vector<Index>& point_markers) {
  mesh.bface2vert.clear();
  mesh.bface2marker.clear();
  if (mesh.marker_names.empty()) mesh.marker_names = {"boundary"};
  const auto nm = static_cast<Index>(mesh.marker_names.size());
  std::unordered_map<FaceKey, int, FaceKeyHash> count;
  count.reserve(mesh.tet2vert.size());
  for (Index t = 0; t < mesh.num_tets(); ++t) {
    const Index* v = &mesh.tet2vert[4 * t];
    for (const auto& f : kTetFaces) ++count[face_key(v[f[0]], v[f[1]], v[f[2]])];
  }
  for (Index t = 0; t < mesh.num_tets(); ++t) {
    const Index* v = &mesh.tet2vert[4 * t];
    for (const auto& f : kTetFaces) {
      if (count[face_key(v[f[0]], v[f[1]], v[f[2]])] != 1) continue;
      Index m = kNone;
      for (int j = 0; j < 3 && m == kNone; ++j) {
        if (point_markers.empty()) break;
        const Index pm = point_markers[v[f[j]]];
        if (pm >= 0 && pm < nm) m = pm;
      }
      mesh.bface2vert.insert(mesh.bface2vert.end(), {v[f[0]], v[f[1]], v[f[2]]});
      mesh.bface2marker.push_back(m == kNone ? 0 : m);
    }
  }
}

}  // namespace rebay::io
