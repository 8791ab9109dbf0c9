// Local re-insertion (issue 6): the next mesh of the adaptive loop comes from the current
// triangulation, not from scratch, at a cost of a few cheap passes over the mesh plus work
// proportional to what changes.
//   0. the new target h is evaluated once per vertex and cached (a nodal field answers at its own
//      nodes without a search); every step below reads the cache;
//   1. coarsen: interior vertices whose edges are all shorter than h_new / coarsen_factor are removed
//      (Delaunay vertex removal, an independent set per sweep);
//      boundary vertices whose edges are that short are removed along their curve (the two edges
//      at the vertex merge into one on the same curve piece; corners and piece ends stay);
//   2. boundary: boundary edges longer than split_factor * h_new are split on their curve;
//   3. refine: every interior triangle is classified from the cached sizes (f of the mean of its
//      vertices' h); one with rho < keep_delta * f stays accepted and untouched (hysteresis: the
//      paper's delta = 1.5 for existing triangles, mesher.delta for new ones), the others return to
//      non-accepted, and method 2's front (paper section 6) resumes from the accepted ones;
//   4. smoothing (section 7.1) of the new vertices, the kept ones next to them and those whose star
//      lost a vertex, with Delaunay flips only around them; no other vertex moves.
// Vertex ids of kept vertices do not change; removed vertices are left isolated. Kept triangles
// (AdaptStats::kept_fraction): triangles of the new mesh with the same three vertices at the same
// positions as a triangle of the old mesh, over the new mesh's triangles.
#pragma once

#include <cstdint>
#include <vector>

#include "rebay/mesher.hpp"

namespace rebay {

struct AdaptOptions {
  MesherOptions mesher;         // method 2 settings for the refinement and smoothing
  double coarsen_factor = 1.6;  // remove a vertex whose edges are all shorter than h / factor
  double split_factor = 1.1;    // split a boundary edge longer than factor * h (< 2 / sqrt 3)
  int coarsen_sweeps = 4;
  // Hysteresis of the refinement: an existing triangle stays accepted while rho < keep_delta * f
  // (the paper's delta = 1.5), a new one while rho < mesher.delta (1.3).
  double keep_delta = 1.5;
  bool coarsen_boundary = true;  // also remove boundary vertices (along their curve)
  // Smoothing also moves the kept vertices next to new ones (better shapes where the refined region
  // meets the kept one, fewer triangles carried over).
  bool smooth_kept_neighbours = true;
  bool count_kept = true;        // compute AdaptStats::kept_fraction (a hash set of the old triangles)
};

struct AdaptStats {
  std::int64_t removed = 0;          // interior vertices removed
  std::int64_t boundary_removed = 0; // boundary vertices removed along their curve
  std::int64_t boundary_splits = 0;  // boundary points inserted
  std::int64_t inserted = 0;         // interior points inserted by the front
  // If count_kept: the fraction of the new mesh's triangles that are old triangles carried over
  // unchanged (the same three vertices at the same positions).
  double kept_fraction = 0;
  double seconds = 0;
  // wall seconds of the steps: coarsening, boundary splits and classification, the front, smoothing
  double seconds_coarsen = 0, seconds_boundary = 0, seconds_front = 0, seconds_smooth = 0;
};

// Adapts `mesh` in place to `size`. Per-vertex status for outputs: 0 kept, 1 added, 2 removed
// (vertex_status is indexed by vertex id of the adapted triangulation).
AdaptStats adapt_mesh(PlanarMesh& mesh, const SizeField& size, const AdaptOptions& options,
                      std::vector<std::uint8_t>* vertex_status = nullptr);

}  // namespace rebay
