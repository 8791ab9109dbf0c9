// Rebay's mesh generators (paper sections 5 and 6) on a boundary triangulation (section 4).
//
//   method 1  Voronoi vertex: insert the circumcentre of the internal triangle with the largest
//             alpha = rho / f(circumcentre); stop when every alpha < 1 (section 5).
//   method 2  Voronoi segment (the default): a front of accepted triangles advances from the
//             boundary; the active triangle with the largest circumradius gets a point on the
//             Voronoi segment of its shortest edge shared with an accepted or external neighbour,
//             placed so that the new triangle on that edge has the prescribed size (section 6).
// f is the prescribed circumradius, f = h / sqrt(3) for the size field's edge length h.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "delaunay/bowyer_watson.hpp"
#include "mesh/domain.hpp"
#include "mesh/mesh2.hpp"
#include "rebay/boundary_triangulation.hpp"
#include "size/size_field.hpp"

namespace rebay {

enum class MeshMethod : std::uint8_t { kVoronoiVertex = 1, kVoronoiSegment = 2 };

// Which boundary protection (paper section 4): the cavity never crosses a boundary edge
// (constrained insertion, the default), or the paper's rule (discard a point whose cavity would
// delete an external triangle).
enum class BoundaryProtection : std::uint8_t { kConstrainedCavity, kDiscardPoint };

// The order of the active triangles: the paper's largest circumradius first, or the largest
// circumradius relative to the local size first (better on strongly graded fields).
enum class FrontOrder : std::uint8_t { kCircumradius, kRelativeCircumradius };

struct MesherOptions {
  MeshMethod method = MeshMethod::kVoronoiSegment;
  BoundaryProtection protection = BoundaryProtection::kConstrainedCavity;
  FrontOrder front_order = FrontOrder::kRelativeCircumradius;
  // With kRelativeCircumradius and front_key_levels > 0: the key rho / f is rounded down to a
  // multiple of 1 / front_key_levels and equal keys are taken newest-first. On a uniform field the
  // exact key jumps along the whole front (consecutive points 20-40 h apart); the quantised one
  // keeps them a median 1 h apart, so the arrays the insertion touches stay in cache: measured
  // 20% less CPU at 1e6 triangles, same quality (docs/benchmarks.md). It used to leave an
  // occasional 25-27 degree triangle on ellipse_uniform; that came from the smoothing, which is
  // now guarded (rebay/smoothing.hpp). 0: exact keys (the paper's order).
  int front_key_levels = 256;
  // Method 2 with quantised keys: the front works through the domain region by region, each a cell
  // of the bounding box cut into 4^k cells along a Hilbert curve, k the smallest (at most 4) with
  // at most this many expected triangles per cell; within a cell the order is as above. Sweeping
  // every key level over the whole domain read the mesh arrays far apart once they outgrew the
  // cache: at 1e6 triangles this order measured 18% less CPU (docs/benchmarks.md). Meshes of up to
  // this many triangles are one region (the order above, unchanged). 0: one region always.
  int front_region_triangles = 32768;
  // Section 6.3: a new triangle is accepted when rho_i / f(M_i) < delta (NOTES.md's reading).
  double delta = 1.3;  // the paper uses 1.5; 1.3 measured better on Table I (docs/mesher.md)
  // Laplacian smoothing passes (section 7.1); 0 turns smoothing off.
  int smoothing_passes = 4;
  // Restore the Delaunay property by edge flips after each smoothing pass.
  bool flip_after_smoothing = true;
  // Refuse more points than this (a runaway size field); 0 = no limit.
  std::int64_t max_points = 0;
  // Tests of the runaway guard only: replaces the circumradius of method 2's acceptance test and
  // front key (nullptr: geometry's circumradius()). The guard stops a run whose point count exceeds
  // 8 times the size field's estimate (rebay/mesher.cpp), which a correct circumradius never does.
  double (*testing_circumradius)(const Vec2& a, const Vec2& b, const Vec2& c) = nullptr;
  // Called now and then with the number of points inserted so far (progress display).
  std::function<void(std::int64_t points)> progress;
};

struct MesherStats {
  std::int64_t inserted = 0;         // interior points inserted
  std::int64_t rejected = 0;         // candidate points refused by the boundary protection
  std::int64_t fallback_vertex = 0;  // method 2 points placed at the Voronoi vertex instead
  std::int64_t recovery_points = 0;  // boundary points added to recover boundary edges
  std::int64_t smoothing_moves = 0;
  std::int64_t flips = 0;
  std::int64_t guard_recounts = 0;   // runaway guard: estimates recomputed on the current mesh
  double seconds_boundary = 0, seconds_insert = 0, seconds_smooth = 0;
};

// For the adaptive loop (adapt/local_adapt.hpp): method 2's classification of the existing
// interior triangles (section 6, step 3) given per triangle slot instead of computed from f at the
// centroid: accepted[t] != 0 accepts t; otherwise f[t] (the prescribed circumradius) sets its key.
struct InitialClassification {
  const std::vector<std::uint8_t>* accepted = nullptr;
  const std::vector<double>* f = nullptr;
};

// Runs the chosen generator on the boundary triangulation `mesh` in place.
MesherStats generate_interior(PlanarMesh& mesh, const SizeField& size, const MesherOptions& options,
                              const InitialClassification& initial = {});

// Domain -> boundary discretisation -> boundary triangulation -> interior points -> smoothing.
PlanarMesh generate_mesh(const Domain& domain, const SizeField& size, const MesherOptions& options,
                         MesherStats* stats = nullptr);

// The interior triangles as a compact Mesh2 (vertex ids renumbered; boundary edges with markers).
Mesh2 to_mesh2(const PlanarMesh& mesh);

}  // namespace rebay
