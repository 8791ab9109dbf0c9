#include "euler2d/renumbering.hpp"

#include <algorithm>
#include <cstdlib>

#include "core/error.hpp"

namespace rebay::euler2d {

namespace {

// The vertex graph in CSR, neighbours sorted and unique.
struct Graph {
  std::vector<Index> offset, adj;
  Index degree(Index v) const { return offset[v + 1] - offset[v]; }
};

Graph vertex_graph(const Mesh2& mesh) {
  const Index n = mesh.num_points();
  std::vector<std::pair<Index, Index>> pairs;
  pairs.reserve(mesh.tri2vert.size() * 2);
  for (Index t = 0; t < mesh.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Index a = mesh.tri2vert[3 * t + k], b = mesh.tri2vert[3 * t + (k + 1) % 3];
      pairs.emplace_back(a, b);
      pairs.emplace_back(b, a);
    }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  Graph g;
  g.offset.assign(static_cast<std::size_t>(n) + 1, 0);
  for (const auto& [a, b] : pairs) ++g.offset[a + 1];
  for (Index v = 0; v < n; ++v) g.offset[v + 1] += g.offset[v];
  g.adj.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) g.adj[k] = pairs[k].second;
  return g;
}

// Breadth-first search from `root` over its connected component (Cuthill-McKee order: the new
// neighbours of each vertex by increasing degree); `far` = the smallest-degree vertex of the last
// level, `depth` = the number of levels - 1.
void bfs(const Graph& g, Index root, std::vector<int>& mark, int stamp, std::vector<Index>& order, Index& far,
         int& depth) {
  order.clear();
  order.push_back(root);
  mark[root] = stamp;
  std::size_t level_begin = 0;
  depth = 0;
  std::vector<Index> nb;
  while (true) {
    const std::size_t level_end = order.size();
    for (std::size_t q = level_begin; q < level_end; ++q) {
      const Index v = order[q];
      nb.clear();
      for (Index k = g.offset[v]; k < g.offset[v + 1]; ++k)
        if (mark[g.adj[k]] != stamp) {
          mark[g.adj[k]] = stamp;
          nb.push_back(g.adj[k]);
        }
      std::sort(nb.begin(), nb.end(), [&](Index a, Index b) {
        return g.degree(a) != g.degree(b) ? g.degree(a) < g.degree(b) : a < b;
      });
      order.insert(order.end(), nb.begin(), nb.end());
    }
    if (order.size() == level_end) {
      far = order[level_begin];
      for (std::size_t q = level_begin; q < level_end; ++q)
        if (g.degree(order[q]) < g.degree(far)) far = order[q];
      return;
    }
    level_begin = level_end;
    ++depth;
  }
}

// RCM over every component of g; root = the pseudo-peripheral root of the component of vertex 0.
std::vector<Index> rcm_of_graph(const Graph& g, Index* first_root) {
  const auto n = static_cast<Index>(g.offset.size()) - 1;
  std::vector<Index> result;
  result.reserve(static_cast<std::size_t>(n));
  std::vector<int> mark(static_cast<std::size_t>(n), 0), done(static_cast<std::size_t>(n), 0);
  std::vector<Index> order;
  int stamp = 0;
  for (Index start = 0; start < n; ++start) {
    if (done[start]) continue;
    // Pseudo-peripheral root (George and Liu): repeat BFS from the far end while the depth grows.
    Index root = start, far = start;
    int depth = -1, d = 0;
    for (int round = 0; round < 8; ++round) {
      bfs(g, root, mark, ++stamp, order, far, d);
      if (d <= depth) break;
      depth = d;
      root = far;
    }
    if (start == 0 && first_root != nullptr) *first_root = root;
    bfs(g, root, mark, ++stamp, order, far, d);
    for (Index v : order) done[v] = 1;
    result.insert(result.end(), order.begin(), order.end());
  }
  std::reverse(result.begin(), result.end());
  return result;
}

}  // namespace

std::vector<Index> reverse_cuthill_mckee(const Mesh2& mesh) { return rcm_of_graph(vertex_graph(mesh), nullptr); }

DomainOrdering two_domain_ordering(const std::vector<Index>& offset, const std::vector<Index>& adj) {
  Graph g{offset, adj};
  const auto n = static_cast<Index>(offset.size()) - 1;
  DomainOrdering out;
  if (n <= 0) return out;
  Index root = 0;
  const std::vector<Index> rcm = rcm_of_graph(g, &root);
  // BFS levels of the root's component (other components: level -1, put into domain B).
  std::vector<int> level(static_cast<std::size_t>(n), -1);
  std::vector<Index> queue{root};
  level[root] = 0;
  for (std::size_t q = 0; q < queue.size(); ++q)
    for (Index k = offset[queue[q]]; k < offset[queue[q] + 1]; ++k)
      if (level[adj[k]] < 0) {
        level[adj[k]] = level[queue[q]] + 1;
        queue.push_back(adj[k]);
      }
  const int depth = level[queue.back()];
  std::vector<Index> count(static_cast<std::size_t>(depth) + 1, 0);
  for (Index v : queue) ++count[level[v]];
  // Separator level m in [1, depth - 1] balancing |levels < m| against |levels > m| (+ others).
  int m = -1;
  Index best = n + 1, below = count[0];
  for (int l = 1; l < depth; ++l) {
    const Index above = n - below - count[l];
    const Index diff = below > above ? below - above : above - below;
    if (diff < best) {
      best = diff;
      m = l;
    }
    below += count[l];
  }
  std::vector<Index> a, b, s;
  for (Index v : rcm) {
    if (m < 0 || (level[v] >= 0 && level[v] < m)) a.push_back(v);
    else if (level[v] == m) s.push_back(v);
    else b.push_back(v);
  }
  out.a_end = static_cast<Index>(a.size());
  out.b_end = out.a_end + static_cast<Index>(b.size());
  out.new2old = std::move(a);
  out.new2old.insert(out.new2old.end(), b.begin(), b.end());
  out.new2old.insert(out.new2old.end(), s.begin(), s.end());
  return out;
}

Mesh2 renumber_vertices(const Mesh2& mesh, const std::vector<Index>& new2old) {
  const Index n = mesh.num_points();
  REBAY_CHECK(static_cast<Index>(new2old.size()) == n,
              "renumber_vertices: the permutation has " << new2old.size() << " entries for " << n << " points");
  std::vector<Index> old2new(static_cast<std::size_t>(n), kNone);
  for (Index k = 0; k < n; ++k) {
    REBAY_CHECK(new2old[k] >= 0 && new2old[k] < n && old2new[new2old[k]] == kNone,
                "renumber_vertices: not a permutation at entry " << k);
    old2new[new2old[k]] = k;
  }
  Mesh2 out = mesh;
  for (Index k = 0; k < n; ++k) out.points[k] = mesh.points[new2old[k]];
  for (auto& v : out.tri2vert) v = old2new[v];
  for (auto& v : out.bedge2vert) v = old2new[v];
  return out;
}

Index vertex_bandwidth(const Mesh2& mesh) {
  Index band = 0;
  for (Index t = 0; t < mesh.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k)
      band = std::max(band, static_cast<Index>(std::abs(mesh.tri2vert[3 * t + k] - mesh.tri2vert[3 * t + (k + 1) % 3])));
  return band;
}

}  // namespace rebay::euler2d
