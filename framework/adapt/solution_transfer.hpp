// Solution transfer between meshes of the adaptive loop (issue 6): nodal arrays of the old mesh onto
// the points of the new one, so the next solve restarts near convergence.
//
//   interpolate   each new point takes the P1 (barycentric) interpolant of the old mesh at its
//                 position (point location: adapt/point_locator.hpp); points outside the old mesh
//                 take the value at the nearest point of the old mesh. Reproduces a linear field
//                 exactly; a kept point (same position) keeps its value exactly.
//   conservative  lumped L2 projection: u_i = sum_T int_T phi_i u_old / sum_T int_T phi_i over the new
//                 triangles T at i, the integral by a 4^levels-point subdivision rule evaluating the
//                 old interpolant; then every component is scaled so that its integral over the new
//                 mesh equals its integral over the old one exactly (for conserved variables: mass,
//                 momentum and energy are conserved). Positive fields stay positive.
// Arrays are tuple-major with `components` values per point (e.g. 4 conservative variables).
#pragma once

#include <span>
#include <vector>

#include "mesh/mesh2.hpp"

namespace rebay {

enum class TransferMethod { interpolate, conservative };

struct TransferOptions {
  TransferMethod method = TransferMethod::interpolate;
  int levels = 2;  // conservative: each new triangle is split into 4^levels for the integral
};

std::vector<double> transfer_nodal(const Mesh2& from, std::span<const double> values, int components,
                                   const Mesh2& to, const TransferOptions& options = {});

// The integral of each component of a nodal P1 array over the mesh (exact for P1).
std::vector<double> integrate_nodal(const Mesh2& mesh, std::span<const double> values, int components);

}  // namespace rebay
