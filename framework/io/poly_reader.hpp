// Triangle's .poly format (Shewchuk's Triangle), so Triangle users can bring their inputs:
// vertices, segments with boundary markers, and hole points. rebay needs the segments to form
// closed loops: the largest is the outer boundary, the others are holes (each must contain one of
// the file's hole points). Every vertex is kept; segments are straight pieces that the mesher
// subdivides following the size field. A segment's marker m becomes the boundary marker named
// `marker_names[m]` if given, else "marker_<m>".
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include "mesh/domain.hpp"

namespace rebay {

struct PolyFile {
  std::vector<Vec2> vertices;
  std::vector<std::array<long long, 3>> segments;  // endpoints (0-based) and marker
  std::vector<Vec2> holes;
};

PolyFile parse_poly(std::string_view text, const std::string& source);
PolyFile read_poly_file(const std::filesystem::path& path);

// Loops from the segments; errors name the file and the vertex or segment.
Domain poly_to_domain(const PolyFile& poly, const std::string& source,
                      const std::map<long long, std::string>& marker_names = {});

}  // namespace rebay
