// SU2 native mesh files (.su2), as SU2 reads them (https://su2code.github.io/docs_v7/Mesh-File/):
//
//   NDIME= 2
//   NELEM= <n>        then n lines "5 v0 v1 v2 index"          (3D: "10 v0 v1 v2 v3 index")
//   NPOIN= <n>        then n lines "x y index"                 (3D: "x y z index")
//   NMARK= <m>        then per marker:
//   MARKER_TAG= <name>
//   MARKER_ELEMS= <k> then k lines "3 a b"                     (3D: "5 a b c")
//
// Element types are VTK's: 3 line, 5 triangle, 10 tetrahedron. Indices are 0-based; '%' starts a
// comment line. SU2 tags are single words: whitespace in a marker name is written as '_'; markers
// without elements are left out. Written through atomic_file with exact (shortest round-trip)
// coordinates.
#pragma once

#include <filesystem>

#include "mesh/mesh2.hpp"
#include "mesh/mesh3.hpp"

namespace rebay {

void write_su2(const std::filesystem::path& path, const Mesh2& mesh);
void write_su2(const std::filesystem::path& path, const Mesh3& mesh);

}  // namespace rebay
