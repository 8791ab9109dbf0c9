// The points file of `rebay triangulate`: one point "x y" per line; blank lines and '#' comments
// are allowed. Anything else is an error naming the file and the line.
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

#include "core/types.hpp"

namespace rebay {

std::vector<Vec2> read_points_file(const std::filesystem::path& path);
// The same from text already in memory; `source` names it in error messages.
std::vector<Vec2> parse_points(std::string_view text, std::string_view source);

}  // namespace rebay
