// Mesh quality as the paper measures it (section 7.1, Table I) plus what CFD users ask for.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "mesh/mesh2.hpp"
#include "size/size_field.hpp"

namespace rebay {

struct QualityReport {
  long cells = 0, points = 0;
  // Table I bins of sigma = 2 r_in / r_circ: [0, 0.35), then [0.35, 0.40), ..., [0.95, 1.00].
  static constexpr int kBins = 14;
  std::array<long, kBins> sigma_histogram{};
  double fraction_sigma_095 = 0;  // fraction with sigma >= 0.95
  double min_sigma = 0, mean_sigma = 0;
  double min_angle_deg = 0, max_angle_deg = 0;
  // Edge length / h at the edge midpoint, over interior edges.
  double edge_ratio_mean = 0, edge_ratio_std = 0, edge_ratio_within = 0;  // within [0.7, 1.4]

  static double bin_lower(int b) { return b == 0 ? 0.0 : 0.35 + 0.05 * (b - 1); }
  static double bin_upper(int b) { return b == 0 ? 0.35 : 0.35 + 0.05 * b; }
};

// sigma per triangle (cell data "quality").
std::vector<double> triangle_sigma(const Mesh2& mesh);

QualityReport measure_quality(const Mesh2& mesh, const SizeField* size);

// quality.json: the report as one JSON object.
std::string quality_json(const QualityReport& q);

// A table of the sigma histogram in the layout of the paper's Table I.
std::string quality_table(const QualityReport& q);

}  // namespace rebay
