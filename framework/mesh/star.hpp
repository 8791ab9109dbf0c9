// Walking the star of a vertex (the triangles around it) and finding edges, under the convention of
// triangulation.hpp. Needs tri.vert2tri.
#pragma once

#include "mesh/triangulation.hpp"

namespace rebay {

// Calls fn(t, k) for every live triangle t around vertex v (ghosts included), k = slot of v in t,
// rotating clockwise. Stops early if fn returns true; returns whether it stopped early.
template <class Fn>
bool for_each_in_star(const Triangulation& tri, Index v, Fn&& fn) {
  const Index start = tri.vert2tri[v];
  Index t = start;
  do {
    const int k = tri.slot_of_vertex(t, v);
    if (fn(t, k)) return true;
    t = tri.tri2tri[3 * t + prev3(k)];  // across edge (v, v[k+1])
  } while (t != start);
  return false;
}

// The live triangle that has the directed edge a -> b (a then b in CCW order), and in `slot` the edge
// index of (a, b) in it; kNone if a and b are not joined.
inline Index find_directed_edge(const Triangulation& tri, Index a, Index b, int& slot) {
  Index found = kNone;
  for_each_in_star(tri, a, [&](Index t, int k) {
    if (tri.tri2vert[3 * t + next3(k)] == b) {
      found = t;
      slot = prev3(k);
      return true;
    }
    return false;
  });
  return found;
}

}  // namespace rebay
