#include "preview/png_canvas.hpp"

#include <memory>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace rebay {

void write_png_canvas(const std::filesystem::path& path, int width, int height,
                      const std::function<void(cairo_t*)>& draw) {
  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), &cairo_surface_destroy);
  {
    const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), &cairo_destroy);
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    draw(cr.get());
  }
  atomic_write(path, [&](const std::filesystem::path& tmp) {
    const cairo_status_t status = cairo_surface_write_to_png(surface.get(), tmp.c_str());
    REBAY_CHECK(status == CAIRO_STATUS_SUCCESS, path.string() << ": cannot write PNG: " << cairo_status_to_string(status));
  });
}

}  // namespace rebay
