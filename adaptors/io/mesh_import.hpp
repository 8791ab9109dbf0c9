// Fix-ups for meshes read from files, so that what leaves a reader follows the Mesh2 / Mesh3
// conventions whatever tool wrote the file:
//   * every index is in range (else an Error naming the file and the element);
//   * triangles are counter-clockwise and tetrahedra positive (flipped if not, using the exact
//     predicates; a degenerate element is an Error);
//   * each boundary edge has the domain on its left, each boundary face its normal pointing out
//     (reversed if not); a boundary edge or face that is no side of any element is an Error.
#pragma once

#include <filesystem>
#include <vector>

#include "mesh/mesh2.hpp"
#include "mesh/mesh3.hpp"

namespace rebay::io {

void check_and_orient(Mesh2& mesh, const std::filesystem::path& file);
void check_and_orient(Mesh3& mesh, const std::filesystem::path& file);

// When a file carries no boundary edges: the edges used by exactly one triangle (domain on the left),
// with the marker taken from per-point markers (kNone inside) where given, else marker 0. If
// marker_names is empty it becomes {"boundary"}.
void derive_boundary(Mesh2& mesh, const std::vector<Index>& point_markers);
void derive_boundary(Mesh3& mesh, const std::vector<Index>& point_markers);

}  // namespace rebay::io
