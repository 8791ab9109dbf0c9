#include "mesh/triangulation.hpp"

#include <sstream>

#include "geometry/predicates.hpp"

namespace rebay {

Index Triangulation::allocate_triangle() {
  if (!free_tris.empty()) {
    const Index t = free_tris.back();
    free_tris.pop_back();
    return t;
  }
  const Index t = num_triangles();
  tri2vert.resize(tri2vert.size() + 3);
  tri2tri.resize(tri2tri.size() + 3);
  if (has_flags()) tri2flags.push_back(0);
  return t;
}

void Triangulation::free_triangle(Index t) {
  tri2vert[3 * t] = kNone;
  tri2vert[3 * t + 1] = kNone;
  tri2vert[3 * t + 2] = kNone;
  tri2tri[3 * t] = tri2tri[3 * t + 1] = tri2tri[3 * t + 2] = kNone;
  if (has_flags()) tri2flags[t] = 0;
  free_tris.push_back(t);
}

Index Triangulation::num_real_triangles() const {
  Index count = 0;
  for (Index t = 0; t < num_triangles(); ++t) count += is_real(t);
  return count;
}

void Triangulation::enable_flags() {
  if (tri2flags.size() != static_cast<std::size_t>(num_triangles())) {
    tri2flags.assign(static_cast<std::size_t>(num_triangles()), 0);
  }
}

void Triangulation::build_vert2tri() {
  vert2tri.assign(points.size(), kNone);
  for (Index t = 0; t < num_triangles(); ++t) {
    if (is_dead(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const Index v = tri2vert[3 * t + k];
      if (v < 0) continue;
      if (vert2tri[v] == kNone || (is_real(t) && is_ghost(vert2tri[v]))) vert2tri[v] = t;
    }
  }
}

std::vector<Index> Triangulation::real_triangles(bool skip_exterior) const {
  std::vector<Index> out;
  out.reserve(tri2vert.size());
  for (Index t = 0; t < num_triangles(); ++t) {
    if (!is_real(t) || (skip_exterior && is_exterior(t))) continue;
    out.insert(out.end(), tri2vert.begin() + 3 * t, tri2vert.begin() + 3 * t + 3);
  }
  return out;
}


std::string validate(const Triangulation& tri, const ValidateOptions& options) {
  std::ostringstream err;
  const Index nt = tri.num_triangles();
  const Index nv = tri.num_vertices();
  if (tri.tri2tri.size() != tri.tri2vert.size()) return "tri2tri and tri2vert differ in size";
  if (tri.has_flags() && tri.tri2flags.size() != static_cast<std::size_t>(nt))
    return "tri2flags has the wrong size";
  std::vector<char> is_free(static_cast<std::size_t>(nt), 0);
  for (Index t : tri.free_tris) {
    if (t < 0 || t >= nt) return "free list holds an out-of-range slot";
    if (!tri.is_dead(t)) {
      err << "free slot " << t << " is live";
      return err.str();
    }
    is_free[t] = 1;
  }
  for (Index t = 0; t < nt; ++t) {
    if (tri.is_dead(t)) {
      if (!is_free[t]) {
        err << "dead slot " << t << " is not on the free list";
        return err.str();
      }
      continue;
    }
    const Index* v = &tri.tri2vert[3 * t];
    for (int k = 0; k < 3; ++k) {
      const bool ok = (v[k] >= 0 && v[k] < nv) || (k == 2 && v[k] == kInfinite);
      if (!ok) {
        err << "triangle " << t << " has invalid vertex " << v[k] << " in slot " << k;
        return err.str();
      }
    }
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
      err << "triangle " << t << " repeats a vertex";
      return err.str();
    }
    if (!tri.is_ghost(t) && orient2d(tri.points[v[0]], tri.points[v[1]], tri.points[v[2]]) <= 0) {
      err << "triangle " << t << " (" << v[0] << ", " << v[1] << ", " << v[2] << ") is not strictly CCW";
      return err.str();
    }
    for (int k = 0; k < 3; ++k) {
      const Index n = tri.tri2tri[3 * t + k];
      if (n < 0 || n >= nt || tri.is_dead(n)) {
        err << "triangle " << t << " edge " << k << " has no live neighbour (" << n << ")";
        return err.str();
      }
      const Index a = v[next3(k)], b = v[prev3(k)];
      // The neighbour must hold the edge reversed (b, a), with t across it.
      const int ka = tri.slot_of_vertex(n, a), kb = tri.slot_of_vertex(n, b);
      if (ka < 0 || kb < 0 || next3(kb) != ka) {
        err << "triangles " << t << " and " << n << " do not share edge (" << a << ", " << b
            << ") with opposite orientation";
        return err.str();
      }
      const int kn = 3 - ka - kb;
      if (tri.tri2tri[3 * n + kn] != t) {
        err << "adjacency is not symmetric between " << t << " and " << n;
        return err.str();
      }
      if (tri.has_flags() &&
          ((tri.tri2flags[t] >> k) & 1u) != ((tri.tri2flags[n] >> kn) & 1u)) {
        err << "constraint flag of edge (" << a << ", " << b << ") differs between its two triangles";
        return err.str();
      }
      if (options.check_delaunay && !tri.is_ghost(t) && !tri.is_ghost(n) &&
          !(options.constrained_ok && tri.is_constrained(t, k))) {
        const Index opposite = tri.tri2vert[3 * n + kn];
        if (incircle(tri.points[v[0]], tri.points[v[1]], tri.points[v[2]], tri.points[opposite]) > 0) {
          err << "edge (" << a << ", " << b << ") is not locally Delaunay: vertex " << opposite
              << " lies inside the circumcircle of triangle " << t;
          return err.str();
        }
      }
    }
    if (options.check_delaunay && tri.is_ghost(t)) {
      // Convex hull: the hull vertex after b must not lie strictly outside hull edge a->b.
      const Index n = tri.tri2tri[3 * t + 0];  // ghost across edge (b, inf) is the next hull edge
      const Index c = tri.tri2vert[3 * n + 1];
      if (tri.is_ghost(n) && orient2d(tri.points[v[0]], tri.points[v[1]], tri.points[c]) > 0) {
        err << "hull is not convex at vertex " << v[1];
        return err.str();
      }
    }
  }
  return {};
}

}  // namespace rebay
