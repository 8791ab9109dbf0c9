#include "adapt/mesh_change.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <unordered_map>
#include <unordered_set>

namespace rebay {

namespace {

struct PointKey {
  std::uint64_t x, y;
  bool operator==(const PointKey&) const = default;
};
struct PointHash {
  std::size_t operator()(const PointKey& k) const { return std::hash<std::uint64_t>()(k.x * 0x9E3779B97F4A7C15ull ^ k.y); }
};
PointKey key_of(const Vec2& p) { return {std::bit_cast<std::uint64_t>(p.x()), std::bit_cast<std::uint64_t>(p.y())}; }

using TriKey = std::array<Index, 3>;  // sorted old vertex ids
struct TriHash {
  std::size_t operator()(const TriKey& t) const {
    std::uint64_t h = 1469598103934665603ull;
    for (Index v : t) h = (h ^ static_cast<std::uint64_t>(static_cast<std::uint32_t>(v))) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

}  // namespace

MeshChange compare_meshes(const Mesh2& old_mesh, const Mesh2& new_mesh) {
  MeshChange c;
  std::unordered_map<PointKey, Index, PointHash> old_ids;
  old_ids.reserve(old_mesh.points.size());
  for (Index i = 0; i < old_mesh.num_points(); ++i) old_ids.emplace(key_of(old_mesh.points[i]), i);
  std::vector<Index> new2old(new_mesh.points.size(), kNone);
  c.new_status.assign(new_mesh.points.size(), 1);
  c.old_removed.assign(old_mesh.points.size(), 1);
  for (Index i = 0; i < new_mesh.num_points(); ++i) {
    const auto it = old_ids.find(key_of(new_mesh.points[i]));
    if (it == old_ids.end()) {
      ++c.added;
      continue;
    }
    new2old[i] = it->second;
    c.new_status[i] = 0;
    c.old_removed[it->second] = 0;
    ++c.kept;
  }
  c.removed = static_cast<std::int64_t>(std::count(c.old_removed.begin(), c.old_removed.end(), 1));
  std::unordered_set<TriKey, TriHash> new_tris;
  new_tris.reserve(static_cast<std::size_t>(new_mesh.num_triangles()));
  for (Index t = 0; t < new_mesh.num_triangles(); ++t) {
    TriKey k{new2old[new_mesh.tri2vert[3 * t]], new2old[new_mesh.tri2vert[3 * t + 1]],
             new2old[new_mesh.tri2vert[3 * t + 2]]};
    if (k[0] == kNone || k[1] == kNone || k[2] == kNone) continue;
    std::sort(k.begin(), k.end());
    new_tris.insert(k);
  }
  Index same = 0;
  for (Index t = 0; t < old_mesh.num_triangles(); ++t) {
    TriKey k{old_mesh.tri2vert[3 * t], old_mesh.tri2vert[3 * t + 1], old_mesh.tri2vert[3 * t + 2]};
    std::sort(k.begin(), k.end());
    same += new_tris.count(k) ? 1 : 0;
  }
  c.kept_triangle_fraction =
      new_mesh.num_triangles() > 0 ? static_cast<double>(same) / new_mesh.num_triangles() : 0.0;
  return c;
}

}  // namespace rebay
