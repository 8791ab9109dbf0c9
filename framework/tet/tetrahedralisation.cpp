#include "tet/tetrahedralisation.hpp"

#include <algorithm>
#include <array>
#include <sstream>

#include "geometry/predicates.hpp"
#include "tet/conflict.hpp"

namespace rebay {

Index Tetrahedralisation::allocate_tet() {
  if (!free_tets.empty()) {
    const Index t = free_tets.back();
    free_tets.pop_back();
    return t;
  }
  const Index t = num_tets();
  tet2vert.resize(tet2vert.size() + 4, kNone);
  tet2tet.resize(tet2tet.size() + 4, kNone);
  if (has_flags()) tet2flags.push_back(0);
  return t;
}

void Tetrahedralisation::free_tet(Index t) {
  for (int i = 0; i < 4; ++i) tet2vert[4 * t + i] = kNone, tet2tet[4 * t + i] = kNone;
  if (has_flags()) tet2flags[t] = 0;
  free_tets.push_back(t);
}

Index Tetrahedralisation::num_real_tets() const {
  Index n = 0;
  for (Index t = 0; t < num_tets(); ++t) n += is_real(t);
  return n;
}

void Tetrahedralisation::enable_flags() {
  if (tet2flags.size() != static_cast<std::size_t>(num_tets()))
    tet2flags.assign(static_cast<std::size_t>(num_tets()), 0);
}

void Tetrahedralisation::build_vert2tet() {
  vert2tet.assign(points.size(), kNone);
  for (Index t = 0; t < num_tets(); ++t) {
    if (is_dead(t)) continue;
    const bool real = !is_ghost(t);
    for (int k = 0; k < 4; ++k) {
      const Index v = tet2vert[4 * t + k];
      if (v < 0) continue;
      if (vert2tet[v] == kNone || (real && is_ghost(vert2tet[v]))) vert2tet[v] = t;
    }
  }
}

std::vector<Index> Tetrahedralisation::real_tets(bool skip_exterior) const {
  std::vector<Index> out;
  for (Index t = 0; t < num_tets(); ++t) {
    if (!is_real(t) || (skip_exterior && is_exterior(t))) continue;
    out.insert(out.end(), tet2vert.begin() + 4 * t, tet2vert.begin() + 4 * t + 4);
  }
  return out;
}

int find_face_slot(const Tetrahedralisation& tet, Index t, Index a, Index b, Index c) {
  for (int k = 0; k < 4; ++k) {
    Index f[3];
    tet.face_vertices(t, k, f);
    const bool has_a = f[0] == a || f[1] == a || f[2] == a;
    const bool has_b = f[0] == b || f[1] == b || f[2] == b;
    const bool has_c = f[0] == c || f[1] == c || f[2] == c;
    if (has_a && has_b && has_c) return k;
  }
  return -1;
}

void link_tets_by_faces(Tetrahedralisation& tet) {
  struct FaceKey {
    std::array<Index, 3> v;
    Index t;
    int k;
  };
  std::vector<FaceKey> faces;
  for (Index t = 0; t < tet.num_tets(); ++t) {
    if (tet.is_dead(t)) continue;
    for (int k = 0; k < 4; ++k) {
      FaceKey f{{}, t, k};
      tet.face_vertices(t, k, f.v.data());
      std::sort(f.v.begin(), f.v.end());
      faces.push_back(f);
      tet.tet2tet[4 * t + k] = kNone;
    }
  }
  std::sort(faces.begin(), faces.end(), [](const FaceKey& x, const FaceKey& y) { return x.v < y.v; });
  for (std::size_t i = 0; i + 1 < faces.size(); ++i) {
    if (faces[i].v != faces[i + 1].v) continue;
    tet.tet2tet[4 * faces[i].t + faces[i].k] = faces[i + 1].t;
    tet.tet2tet[4 * faces[i + 1].t + faces[i + 1].k] = faces[i].t;
    ++i;
  }
}

namespace {

// Is (x0, x1, x2) a cyclic rotation of (y0, y2, y1), i.e. the same face with opposite orientation?
bool opposite_orientation(const Index x[3], const Index y[3]) {
  for (int r = 0; r < 3; ++r)
    if (x[0] == y[r] && x[1] == y[(r + 2) % 3] && x[2] == y[(r + 1) % 3]) return true;
  return false;
}

}  // namespace

std::string validate(const Tetrahedralisation& tet, const TetValidateOptions& options) {
  std::ostringstream err;
  const Index nt = tet.num_tets(), nv = tet.num_vertices();
  if (tet.tet2tet.size() != tet.tet2vert.size()) return "tet2tet and tet2vert differ in size";
  if (tet.has_flags() && tet.tet2flags.size() != static_cast<std::size_t>(nt))
    return "tet2flags has the wrong size";
  Index dead = 0;
  for (Index t = 0; t < nt; ++t) {
    const Index* v = &tet.tet2vert[4 * t];
    if (tet.is_dead(t)) {
      ++dead;
      continue;
    }
    for (int k = 0; k < 4; ++k) {
      const bool ok = (v[k] >= 0 && v[k] < nv) || (k == 3 && v[k] == kInfinite);
      if (!ok) {
        err << "tet " << t << " has invalid vertex " << v[k] << " in slot " << k;
        return err.str();
      }
      for (int j = 0; j < k; ++j)
        if (v[j] == v[k]) {
          err << "tet " << t << " repeats vertex " << v[k];
          return err.str();
        }
    }
    if (!tet.is_ghost(t) &&
        orient3d(tet.points[v[0]], tet.points[v[1]], tet.points[v[2]], tet.points[v[3]]) <= 0) {
      err << "tet " << t << " (" << v[0] << ", " << v[1] << ", " << v[2] << ", " << v[3]
          << ") is not positively oriented";
      return err.str();
    }
    for (int k = 0; k < 4; ++k) {
      const Index n = tet.tet2tet[4 * t + k];
      if (n < 0 || n >= nt || tet.is_dead(n)) {
        err << "tet " << t << " face " << k << " has invalid neighbour " << n;
        return err.str();
      }
      const int j = tet.slot_of_neighbour(n, t);
      if (j < 0) {
        err << "adjacency is not symmetric: " << t << " -> " << n << " but not back";
        return err.str();
      }
      Index f[3], g[3];
      tet.face_vertices(t, k, f);
      tet.face_vertices(n, j, g);
      if (!opposite_orientation(f, g)) {
        err << "tets " << t << " (face " << k << ") and " << n << " (face " << j
            << ") do not share the face with opposite orientation";
        return err.str();
      }
      if (tet.is_constrained(t, k) != tet.is_constrained(n, j)) {
        err << "face " << k << " of tet " << t << " is constrained on one side only";
        return err.str();
      }
      if (options.check_delaunay && !(options.constrained_ok && tet.is_constrained(t, k))) {
        const Index w = tet.tet2vert[4 * n + j];
        if (w != kInfinite && tet_in_conflict(tet, t, tet.points[w])) {
          err << "face " << k << " of tet " << t << " is not locally Delaunay: vertex " << w
              << " of tet " << n << " is inside its circumsphere";
          return err.str();
        }
      }
    }
  }
  if (dead != static_cast<Index>(tet.free_tets.size())) {
    err << dead << " dead slots but " << tet.free_tets.size() << " on the free list";
    return err.str();
  }
  for (Index t : tet.free_tets)
    if (t < 0 || t >= nt || !tet.is_dead(t)) {
      err << "free-list entry " << t << " is not a dead slot";
      return err.str();
    }
  return {};
}

}  // namespace rebay
