// PNG previews drawn with cairo: mesh edges, optionally over a colour map of a nodal field, so a
// user sees a result without opening ParaView. Written through atomic_file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh2.hpp"

namespace rebay {

struct PreviewOptions {
  int width = 1200;                 // pixels; the height follows the view's aspect ratio
  std::optional<Vec2> view_lower;   // the region shown (default: the mesh's bounding box)
  std::optional<Vec2> view_upper;
  const std::vector<double>* point_field = nullptr;  // colour map (viridis-like) if given
  std::string title;
  bool edges = true;
};

void write_mesh_png(const std::filesystem::path& path, const Mesh2& mesh, const PreviewOptions& options = {});

}  // namespace rebay
