// A PNG line plot of figures per adaptive cycle (CL, CD, points), drawn with cairo: stacked panels
// sharing the x axis (the cycle), each with its own y range, ticks and an optional reference line.
// Written through atomic_file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rebay {

struct PlotPanel {
  std::string label;            // y-axis label, e.g. "CL"
  std::vector<double> x, y;     // the points, in order
  std::optional<double> reference;  // a dashed horizontal line (e.g. the grid-converged value)
};

void write_convergence_png(const std::filesystem::path& path, const std::string& title, const std::string& x_label,
                           const std::vector<PlotPanel>& panels, int width = 900);

}  // namespace rebay
