#include "pipeline/convergence_plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "preview/png_canvas.hpp"
#include "core/error.hpp"

namespace rebay {

namespace {

// About five round tick values covering [lo, hi].
std::vector<double> ticks(double lo, double hi) {
  const double span = hi - lo;
  const double raw = span / 5.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  std::vector<double> out;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * span; t += step) out.push_back(t);
  return out;
}

std::string format_tick(double v) {
  char text[32];
  const double a = std::fabs(v);
  if (a != 0.0 && (a >= 1e5 || a < 1e-3))
    std::snprintf(text, sizeof text, "%.2g", v);
  else
    std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

}  // namespace

void write_convergence_png(const std::filesystem::path& path, const std::string& title, const std::string& x_label,
                           const std::vector<PlotPanel>& panels, int width) {
  REBAY_CHECK(!panels.empty(), path.string() << ": nothing to plot");
  const int panel_height = 260, top = 40, bottom = 50, left = 90, right = 30;
  const int height = top + bottom + panel_height * static_cast<int>(panels.size());
  write_png_canvas(path, width, height, [&](cairo_t* cr) {
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

    double xmin = INFINITY, xmax = -INFINITY;
    for (const PlotPanel& p : panels)
      for (double x : p.x) xmin = std::min(xmin, x), xmax = std::max(xmax, x);
    if (!(xmin < xmax)) xmin -= 0.5, xmax += 0.5;
    const double plot_w = width - left - right;
    auto X = [&](double x) { return left + plot_w * (x - xmin) / (xmax - xmin); };

    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_font_size(cr, 16);
    cairo_move_to(cr, left, 26);
    cairo_show_text(cr, title.c_str());

    for (std::size_t k = 0; k < panels.size(); ++k) {
      const PlotPanel& p = panels[k];
      const double y0 = top + panel_height * static_cast<double>(k) + 10, y1 = y0 + panel_height - 30;
      double ymin = INFINITY, ymax = -INFINITY;
      for (double y : p.y)
        if (std::isfinite(y)) ymin = std::min(ymin, y), ymax = std::max(ymax, y);
      if (p.reference) ymin = std::min(ymin, *p.reference), ymax = std::max(ymax, *p.reference);
      if (!(ymin <= ymax)) ymin = 0, ymax = 1;
      const double pad = ymax > ymin ? 0.08 * (ymax - ymin) : std::max(1e-3, 0.05 * std::fabs(ymax));
      ymin -= pad, ymax += pad;
      auto Y = [&](double y) { return y1 - (y1 - y0) * (y - ymin) / (ymax - ymin); };
      // Frame, ticks, grid.
      cairo_set_line_width(cr, 1.0);
      cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
      cairo_rectangle(cr, left, y0, plot_w, y1 - y0);
      cairo_stroke(cr);
      cairo_set_font_size(cr, 12);
      for (double t : ticks(ymin, ymax)) {
        cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
        cairo_move_to(cr, left, Y(t));
        cairo_line_to(cr, left + plot_w, Y(t));
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        const std::string s = format_tick(t);
        cairo_text_extents_t e;
        cairo_text_extents(cr, s.c_str(), &e);
        cairo_move_to(cr, left - 6 - e.width, Y(t) + 4);
        cairo_show_text(cr, s.c_str());
      }
      for (double t : ticks(xmin, xmax)) {
        if (std::fabs(t - std::round(t)) > 1e-9 && xmax - xmin >= 2) continue;  // whole cycles
        cairo_set_source_rgb(cr, 0, 0, 0);
        const std::string s = format_tick(t);
        cairo_text_extents_t e;
        cairo_text_extents(cr, s.c_str(), &e);
        cairo_move_to(cr, X(t) - 0.5 * e.width, y1 + 15);
        cairo_show_text(cr, s.c_str());
      }
      cairo_set_font_size(cr, 14);
      cairo_move_to(cr, 8, 0.5 * (y0 + y1));
      cairo_show_text(cr, p.label.c_str());
      if (p.reference) {
        const double dash[] = {6.0, 4.0};
        cairo_set_dash(cr, dash, 2, 0);
        cairo_set_source_rgb(cr, 0.8, 0.2, 0.2);
        cairo_move_to(cr, left, Y(*p.reference));
        cairo_line_to(cr, left + plot_w, Y(*p.reference));
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
      }
      cairo_set_source_rgb(cr, 0.1, 0.3, 0.75);
      cairo_set_line_width(cr, 2.0);
      bool started = false;
      for (std::size_t i = 0; i < p.x.size() && i < p.y.size(); ++i) {
        if (!std::isfinite(p.y[i])) continue;
        if (started) cairo_line_to(cr, X(p.x[i]), Y(p.y[i]));
        else cairo_move_to(cr, X(p.x[i]), Y(p.y[i]));
        started = true;
      }
      cairo_stroke(cr);
      for (std::size_t i = 0; i < p.x.size() && i < p.y.size(); ++i) {
        if (!std::isfinite(p.y[i])) continue;
        cairo_arc(cr, X(p.x[i]), Y(p.y[i]), 3.5, 0, 2 * M_PI);
        cairo_fill(cr);
      }
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_font_size(cr, 14);
    cairo_move_to(cr, left + 0.5 * plot_w - 20, height - 12);
    cairo_show_text(cr, x_label.c_str());
  });
}

}  // namespace rebay
