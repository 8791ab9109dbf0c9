// Airfoil coordinates in the Selig format of the public airfoil databases: a name line, then "x y"
// per line from the trailing edge over the upper surface to the leading edge and back along the
// lower surface.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"

namespace rebay {

struct SeligAirfoil {
  std::string name;
  std::vector<Vec2> points;
};

SeligAirfoil parse_selig(std::string_view text, const std::string& source);
SeligAirfoil read_selig_file(const std::filesystem::path& path);

}  // namespace rebay
