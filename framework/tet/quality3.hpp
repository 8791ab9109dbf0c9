// Tetrahedral mesh quality: the 3D sigma = 3 r_in / r_circ (1 for the regular tetrahedron) in the
// bins of the paper's Table I (quality/quality.hpp), dihedral angles, slivers, and edge length / h.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "mesh/mesh3.hpp"
#include "quality/quality.hpp"
#include "size/size_field.hpp"

namespace rebay {

struct TetQualityReport {
  long cells = 0, points = 0;
  static constexpr int kBins = QualityReport::kBins;  // [0, 0.35), [0.35, 0.40), ..., [0.95, 1.00]
  std::array<long, kBins> sigma_histogram{};
  double fraction_sigma_095 = 0, fraction_sigma_090 = 0;
  double min_sigma = 0, mean_sigma = 0;
  double min_dihedral_deg = 0, max_dihedral_deg = 0;
  long slivers = 0;  // tetrahedra with a dihedral angle below 10 degrees (or above 170)
  // Edge length / h at the edge midpoint, over all edges.
  double edge_ratio_mean = 0, edge_ratio_std = 0, edge_ratio_within = 0;  // within [0.7, 1.4]
  double edge_ratio_min = 0, edge_ratio_max = 0;
};

std::vector<double> tet_sigma_field(const Mesh3& mesh);         // per tetrahedron
std::vector<double> tet_min_dihedral_field(const Mesh3& mesh);  // per tetrahedron, degrees

// Quality of any tetrahedral mesh (points, tet2vert): rebay's or a peer's. `size` may be null (no
// edge ratios).
TetQualityReport measure_tet_quality(const std::vector<Vec3>& points, const std::vector<Index>& tet2vert,
                                     const SizeField* size);
inline TetQualityReport measure_tet_quality(const Mesh3& mesh, const SizeField* size) {
  return measure_tet_quality(mesh.points, mesh.tet2vert, size);
}

// quality.json for a 3D mesh; `extra` (already formatted "key": value pairs) is appended.
std::string tet_quality_json(const TetQualityReport& q, const std::string& extra = "");
// The sigma histogram as fractions per bin, one line: "0.00 0.01 ...".
std::string sigma_histogram_line(const TetQualityReport& q);

}  // namespace rebay
