#include "preview/mesh_png.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "preview/png_canvas.hpp"

namespace rebay {

namespace {

// A perceptually ordered colour map (viridis anchor points, linear between them).
void colour_map(double t, double& r, double& g, double& b) {
  static const double anchors[5][3] = {
      {0.267, 0.005, 0.329}, {0.230, 0.322, 0.546}, {0.128, 0.567, 0.551}, {0.369, 0.789, 0.383}, {0.993, 0.906, 0.144}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double w = t - i;
  r = anchors[i][0] + w * (anchors[i + 1][0] - anchors[i][0]);
  g = anchors[i][1] + w * (anchors[i + 1][1] - anchors[i][1]);
  b = anchors[i][2] + w * (anchors[i + 1][2] - anchors[i][2]);
}

}  // namespace

void write_mesh_png(const std::filesystem::path& path, const Mesh2& mesh, const PreviewOptions& options) {
  REBAY_CHECK(mesh.num_points() > 0, path.string() << ": nothing to draw");
  Vec2 lo = options.view_lower.value_or(Vec2(INFINITY, INFINITY));
  Vec2 hi = options.view_upper.value_or(Vec2(-INFINITY, -INFINITY));
  if (!options.view_lower || !options.view_upper) {
    for (const Vec2& p : mesh.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  const double span_x = std::max(hi.x() - lo.x(), 1e-300), span_y = std::max(hi.y() - lo.y(), 1e-300);
  const int width = options.width;
  const int height = std::clamp(static_cast<int>(width * span_y / span_x), 64, 4 * width);
  const double scale = std::min(width / span_x, height / span_y) * 0.96;
  const double ox = 0.5 * (width - scale * span_x), oy = 0.5 * (height - scale * span_y);
  auto X = [&](const Vec2& p) { return ox + scale * (p.x() - lo.x()); };
  auto Y = [&](const Vec2& p) { return height - (oy + scale * (p.y() - lo.y())); };

  write_png_canvas(path, width, height, [&](cairo_t* cr) {
    double fmin = 0, fmax = 1;
    if (options.point_field) {
      const auto [mn, mx] = std::minmax_element(options.point_field->begin(), options.point_field->end());
      fmin = *mn, fmax = *mx > *mn ? *mx : *mn + 1;
    }
    const double line = std::clamp(0.6 * std::sqrt(static_cast<double>(width) * height / std::max<Index>(mesh.num_triangles(), 1)) / 12.0, 0.15, 1.0);
    for (Index t = 0; t < mesh.num_triangles(); ++t) {
      const Index* v = &mesh.tri2vert[3 * t];
      cairo_move_to(cr, X(mesh.points[v[0]]), Y(mesh.points[v[0]]));
      cairo_line_to(cr, X(mesh.points[v[1]]), Y(mesh.points[v[1]]));
      cairo_line_to(cr, X(mesh.points[v[2]]), Y(mesh.points[v[2]]));
      cairo_close_path(cr);
      if (options.point_field) {
        const auto& f = *options.point_field;
        const double mean = (f[v[0]] + f[v[1]] + f[v[2]]) / 3.0;
        double r, g, b;
        colour_map((mean - fmin) / (fmax - fmin), r, g, b);
        cairo_set_source_rgb(cr, r, g, b);
        cairo_fill_preserve(cr);
      }
      if (options.edges) {
        cairo_set_source_rgba(cr, 0.1, 0.1, 0.1, options.point_field ? 0.5 : 0.9);
        cairo_set_line_width(cr, line);
        cairo_stroke(cr);
      } else {
        cairo_new_path(cr);
      }
    }
    if (!options.title.empty()) {
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
      cairo_set_font_size(cr, std::max(12.0, width / 60.0));
      cairo_move_to(cr, 10, std::max(16.0, width / 50.0));
      cairo_show_text(cr, options.title.c_str());
    }
  });
}

}  // namespace rebay
