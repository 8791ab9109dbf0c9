#pragma once
// A white cairo canvas written to a PNG file: the set-up and the atomic write that the mesh preview and
// the convergence plot share.

#include <cairo.h>

#include <filesystem>
#include <functional>

namespace rebay {

// Creates a width x height RGB canvas painted white, calls draw(cr), and writes it to `path` through a
// temporary file (rebay::Error naming the path if cairo cannot write it).
void write_png_canvas(const std::filesystem::path& path, int width, int height,
                      const std::function<void(cairo_t*)>& draw);

}  // namespace rebay
