#include "tet/quality3.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "tet/tet_geometry.hpp"

namespace rebay {

std::vector<double> tet_sigma_field(const Mesh3& mesh) {
  std::vector<double> out(static_cast<std::size_t>(mesh.num_tets()));
  for (Index t = 0; t < mesh.num_tets(); ++t) {
    const Index* v = &mesh.tet2vert[4 * t];
    out[t] = tet_sigma(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]], mesh.points[v[3]]);
  }
  return out;
}

std::vector<double> tet_min_dihedral_field(const Mesh3& mesh) {
  std::vector<double> out(static_cast<std::size_t>(mesh.num_tets()));
  for (Index t = 0; t < mesh.num_tets(); ++t) {
    const Index* v = &mesh.tet2vert[4 * t];
    out[t] = tet_min_dihedral(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]], mesh.points[v[3]]);
  }
  return out;
}

TetQualityReport measure_tet_quality(const std::vector<Vec3>& points, const std::vector<Index>& tet2vert,
                                     const SizeField* size) {
  TetQualityReport q;
  q.cells = static_cast<long>(tet2vert.size() / 4);
  q.points = static_cast<long>(points.size());
  if (q.cells == 0) return q;
  q.min_sigma = 1.0;
  q.min_dihedral_deg = 180.0;
  double sum = 0;
  long good95 = 0, good90 = 0;
  for (std::size_t t = 0; t < tet2vert.size() / 4; ++t) {
    const Vec3 p[4] = {points[tet2vert[4 * t]], points[tet2vert[4 * t + 1]], points[tet2vert[4 * t + 2]],
                       points[tet2vert[4 * t + 3]]};
    const double s = tet_sigma(p[0], p[1], p[2], p[3]);
    sum += s;
    q.min_sigma = std::min(q.min_sigma, s);
    good95 += s >= 0.95;
    good90 += s >= 0.90;
    const int bin = s < 0.35 ? 0 : std::min(TetQualityReport::kBins - 1, 1 + static_cast<int>((s - 0.35) / 0.05));
    ++q.sigma_histogram[bin];
    double angles[6];
    tet_dihedral_angles(p, angles);
    bool sliver = false;
    for (double a : angles) {
      q.min_dihedral_deg = std::min(q.min_dihedral_deg, a);
      q.max_dihedral_deg = std::max(q.max_dihedral_deg, a);
      sliver = sliver || a < 10.0 || a > 170.0;
    }
    q.slivers += sliver;
  }
  q.mean_sigma = sum / static_cast<double>(q.cells);
  q.fraction_sigma_095 = static_cast<double>(good95) / static_cast<double>(q.cells);
  q.fraction_sigma_090 = static_cast<double>(good90) / static_cast<double>(q.cells);
  if (size) {
    // Each edge once: sorted (min, max) pairs.
    std::vector<std::uint64_t> edges;
    edges.reserve(tet2vert.size() * 3 / 2);
    for (std::size_t t = 0; t < tet2vert.size() / 4; ++t)
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
          Index a = tet2vert[4 * t + i], b = tet2vert[4 * t + j];
          if (a > b) std::swap(a, b);
          edges.push_back((static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b));
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    double s1 = 0, s2 = 0;
    long within = 0;
    q.edge_ratio_min = INFINITY;
    q.edge_ratio_max = 0;
    for (std::uint64_t e : edges) {
      const Vec3& a = points[static_cast<std::size_t>(e >> 32)];
      const Vec3& b = points[static_cast<std::size_t>(e & 0xFFFFFFFFu)];
      const double r = (a - b).norm() / size->size3(0.5 * (a + b));
      s1 += r, s2 += r * r;
      within += r >= 0.7 && r <= 1.4;
      q.edge_ratio_min = std::min(q.edge_ratio_min, r);
      q.edge_ratio_max = std::max(q.edge_ratio_max, r);
    }
    const double n = static_cast<double>(edges.size());
    q.edge_ratio_mean = s1 / n;
    q.edge_ratio_std = std::sqrt(std::max(0.0, s2 / n - q.edge_ratio_mean * q.edge_ratio_mean));
    q.edge_ratio_within = static_cast<double>(within) / n;
  }
  return q;
}

std::string tet_quality_json(const TetQualityReport& q, const std::string& extra) {
  std::ostringstream o;
  o.precision(6);
  o << "{\n  \"dimension\": 3,\n  \"cells\": " << q.cells << ",\n  \"points\": " << q.points
    << ",\n  \"sigma\": \"3 r_in / r_circ\",\n  \"sigma_histogram\": [";
  for (int b = 0; b < TetQualityReport::kBins; ++b) {
    o << (b ? ", " : "") << "{\"from\": " << QualityReport::bin_lower(b) << ", \"to\": " << QualityReport::bin_upper(b)
      << ", \"count\": " << q.sigma_histogram[b] << ", \"fraction\": "
      << (q.cells ? static_cast<double>(q.sigma_histogram[b]) / static_cast<double>(q.cells) : 0.0) << "}";
  }
  o << "],\n  \"fraction_sigma_ge_0.95\": " << q.fraction_sigma_095 << ",\n  \"fraction_sigma_ge_0.90\": "
    << q.fraction_sigma_090 << ",\n  \"min_sigma\": " << q.min_sigma << ",\n  \"mean_sigma\": " << q.mean_sigma
    << ",\n  \"min_dihedral_deg\": " << q.min_dihedral_deg << ",\n  \"max_dihedral_deg\": " << q.max_dihedral_deg
    << ",\n  \"slivers\": " << q.slivers << ",\n  \"edge_length_ratio\": {\"mean\": " << q.edge_ratio_mean
    << ", \"std\": " << q.edge_ratio_std << ", \"min\": " << q.edge_ratio_min << ", \"max\": " << q.edge_ratio_max
    << ", \"fraction_within_0.7_1.4\": " << q.edge_ratio_within << "}";
  if (!extra.empty()) o << ",\n  " << extra;
  o << "\n}\n";
  return o.str();
}

std::string sigma_histogram_line(const TetQualityReport& q) {
  std::string out;
  char buf[16];
  for (int b = 0; b < TetQualityReport::kBins; ++b) {
    std::snprintf(buf, sizeof buf, "%s%.3f", b ? " " : "",
                  q.cells ? static_cast<double>(q.sigma_histogram[b]) / static_cast<double>(q.cells) : 0.0);
    out += buf;
  }
  return out;
}

}  // namespace rebay
