// Bowyer-Watson point insertion (paper section 3) as named steps:
//   locate        walk from a hint to a triangle containing the point (or a ghost beyond the hull),
//   find_cavity   depth-first search over neighbours for every triangle whose circumcircle holds it,
//   retriangulate join the cavity's boundary edges to the point, reusing the cavity's slots.
// All scratch memory is owned by the inserter and reused: no allocation per insertion once warm.
//
// Cavity rules (paper section 4 and the project's default; docs/mesher.md compares them):
//   kDelaunay           plain Delaunay insertion;
//   kStopAtConstraints  the cavity never crosses a constrained edge (constrained Delaunay insertion);
//                       a point outside the domain, or whose cavity is not star-shaped, is rejected;
//   kRejectExterior     the paper's rule: a point whose cavity would delete an exterior triangle is
//                       rejected (discarded).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mesh/triangulation.hpp"

namespace rebay {

enum class CavityRule : std::uint8_t { kDelaunay, kStopAtConstraints, kRejectExterior };

enum class InsertStatus : std::uint8_t {
  kInserted,
  kDuplicate,  // the point equals an existing vertex (InsertResult::other)
  kRejected,   // refused by the cavity rule; the triangulation is unchanged
};

struct InsertResult {
  InsertStatus status;
  Index other = kNone;  // for kDuplicate: the vertex it repeats
};

class BowyerWatson {
 public:
  explicit BowyerWatson(Triangulation& tri) : tri_(tri) {}

  // A live triangle containing p (closed), or the ghost whose hull edge p lies strictly beyond.
  // Starts at `hint` (any live slot; kNone picks one). Remembering stochastic walk.
  Index locate(const Vec2& p, Index hint);

  // Inserts vertex v (tri.points[v] must already exist) with the search starting at `hint`.
  InsertResult insert(Index v, Index hint, CavityRule rule = CavityRule::kDelaunay);

  // After an insertion: the triangles that were deleted (their slots are reused by the new ones
  // first), and the new triangles, all incident to the new vertex.
  std::span<const Index> deleted_triangles() const { return cavity_; }
  std::span<const Index> new_triangles() const { return new_tris_; }
  // A live triangle near the last insertion, a good hint for the next one.
  Index last_triangle() const { return new_tris_.empty() ? kNone : new_tris_.front(); }

  // Is p strictly inside the circumcircle of live triangle t (the ghost rule for ghosts)?
  bool in_conflict(Index t, const Vec2& p) const;

  // Cavity only (no change to the triangulation): returns false if the rule rejects p.
  // Fills deleted_triangles(). Used by the mesher to inspect a cavity before committing.
  bool find_cavity(const Vec2& p, Index seed, CavityRule rule);
  // With kStopAtConstraints, lets the cavity cross the one constrained edge (a, b) (kNone clears):
  // used to split a boundary edge at a point of its curve.
  void set_crossable_edge(Index a, Index b) { crossable_a_ = a, crossable_b_ = b; }

  // Replaces the cavity found by the last successful find_cavity() with the star of vertex v
  // (tri.points[v] must be the point the cavity was found for).
  void retriangulate_cavity(Index v);

 private:
  struct CavityEdge {
    Index a, b;      // the edge, in the cavity's CCW order (the cavity is on its left)
    Index outside;   // the triangle across it (kept)
    int outside_slot;
    bool constrained;
  };
  bool cavity_is_star_shaped(const Vec2& p) const;
  void ensure_marks();

  Triangulation& tri_;
  std::vector<Index> cavity_;
  std::vector<Index> new_tris_;
  std::vector<Index> stack_;
  std::vector<CavityEdge> boundary_;
  std::vector<Index> order_;      // boundary edges sorted by start vertex (large cavities)
  std::vector<std::uint8_t> in_cavity_;
  std::uint32_t rng_ = 0x9E3779B9u;
  Index crossable_a_ = kNone, crossable_b_ = kNone;
};

}  // namespace rebay
