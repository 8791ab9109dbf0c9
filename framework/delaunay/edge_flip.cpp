#include "delaunay/edge_flip.hpp"

#include "geometry/predicates.hpp"

namespace rebay {

bool flip_edge(Triangulation& tri, Index t, int k) {
  const Index n = tri.tri2tri[3 * t + k];
  if (!tri.is_real(t) || !tri.is_real(n)) return false;
  const int j = tri.slot_of_neighbour(n, t);
  const Index x = tri.tri2vert[3 * t + k], p = tri.tri2vert[3 * t + next3(k)],
              q = tri.tri2vert[3 * t + prev3(k)];
  const Index d = tri.tri2vert[3 * n + j];
  if (orient2d(tri.points[x], tri.points[p], tri.points[d]) <= 0 ||
      orient2d(tri.points[d], tri.points[q], tri.points[x]) <= 0)
    return false;
  const Index a1 = tri.tri2tri[3 * t + next3(k)];  // across (q, x)
  const Index a2 = tri.tri2tri[3 * t + prev3(k)];  // across (x, p)
  const Index b1 = tri.tri2tri[3 * n + next3(j)];  // across (p, d)
  const Index b2 = tri.tri2tri[3 * n + prev3(j)];  // across (d, q)
  std::uint8_t ft = 0, fn = 0;
  if (tri.has_flags()) {
    const std::uint8_t old_t = tri.tri2flags[t], old_n = tri.tri2flags[n];
    auto bit = [](std::uint8_t flags, int slot) { return (flags >> slot) & 1u; };
    // New t = (x, p, d): edges (p,d)=b1, (d,x)=n, (x,p)=a2. New n = (d, q, x): (q,x)=a1, (x,d)=t, (d,q)=b2.
    ft = static_cast<std::uint8_t>((old_t & kExteriorFlag) | bit(old_n, next3(j)) | (bit(old_t, prev3(k)) << 2));
    fn = static_cast<std::uint8_t>((old_n & kExteriorFlag) | bit(old_t, next3(k)) | (bit(old_n, prev3(j)) << 2));
  }
  tri.set_triangle(t, x, p, d, b1, n, a2);
  tri.set_triangle(n, d, q, x, a1, t, b2);
  if (tri.has_flags()) tri.tri2flags[t] = ft, tri.tri2flags[n] = fn;
  tri.tri2tri[3 * a1 + tri.slot_of_neighbour(a1, t)] = n;
  tri.tri2tri[3 * b1 + tri.slot_of_neighbour(b1, n)] = t;
  if (!tri.vert2tri.empty()) {
    if (tri.vert2tri[p] == n) tri.vert2tri[p] = t;
    if (tri.vert2tri[q] == t) tri.vert2tri[q] = n;
  }
  return true;
}

std::int64_t restore_delaunay(Triangulation& tri, const std::vector<Index>& seeds) {
  std::int64_t flips = 0;
  const std::int64_t max_flips = 64 * static_cast<std::int64_t>(tri.num_triangles()) + 1000;
  auto flippable = [&](Index t) { return tri.is_real(t) && !tri.is_exterior(t); };
  // Flips edge k of t if it is not locally Delaunay; returns whether it flipped.
  auto fix_edge = [&](Index t, int k) {
    if (tri.is_constrained(t, k)) return false;
    const Index n = tri.tri2tri[3 * t + k];
    if (!flippable(n)) return false;
    const Index d = tri.tri2vert[3 * n + tri.slot_of_neighbour(n, t)];
    const Index* v = &tri.tri2vert[3 * t];
    if (incircle(tri.points[v[0]], tri.points[v[1]], tri.points[v[2]], tri.points[d]) <= 0) return false;
    return flip_edge(tri, t, k);
  };
  std::vector<Index> stack;
  // After a flip, the four outer edges of the two triangles may have become non-Delaunay.
  auto drain = [&] {
    while (!stack.empty() && flips < max_flips) {
      const Index t = stack.back();
      stack.pop_back();
      if (!flippable(t)) continue;
      for (int k = 0; k < 3; ++k) {
        if (fix_edge(t, k)) {
          ++flips;
          stack.push_back(t);
          stack.push_back(tri.tri2tri[3 * t + 1]);  // the new neighbour across the flipped diagonal
          break;
        }
      }
    }
  };
  if (!seeds.empty()) {
    stack = seeds;
    drain();
    return flips;
  }
  // Every edge once: from the triangle with the smaller slot.
  for (Index t = 0; t < tri.num_triangles() && flips < max_flips; ++t) {
    if (!flippable(t)) continue;
    for (int k = 0; k < 3; ++k) {
      if (tri.tri2tri[3 * t + k] < t) continue;
      if (fix_edge(t, k)) {
        ++flips;
        stack.push_back(t);
        stack.push_back(tri.tri2tri[3 * t + 1]);
        drain();
        break;  // t changed: its edges were re-examined by drain()
      }
    }
  }
  return flips;
}

}  // namespace rebay
