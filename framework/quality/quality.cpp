#include "quality/quality.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <unordered_set>

#include "core/error.hpp"
#include "geometry/triangle_geometry.hpp"

namespace rebay {

std::vector<double> triangle_sigma(const Mesh2& mesh) {
  std::vector<double> sigma(static_cast<std::size_t>(mesh.num_triangles()));
  for (Index t = 0; t < mesh.num_triangles(); ++t) {
    const Index* v = &mesh.tri2vert[3 * t];
    sigma[t] = sigma_quality(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]]);
  }
  return sigma;
}

QualityReport measure_quality(const Mesh2& mesh, const SizeField* size) {
  QualityReport q;
  q.cells = mesh.num_triangles();
  q.points = mesh.num_points();
  if (q.cells == 0) return q;
  q.min_sigma = 1.0;
  q.min_angle_deg = 180.0;
  double sum = 0;
  long good = 0;
  for (Index t = 0; t < mesh.num_triangles(); ++t) {
    const Index* v = &mesh.tri2vert[3 * t];
    const Vec2 &a = mesh.points[v[0]], &b = mesh.points[v[1]], &c = mesh.points[v[2]];
    const double s = sigma_quality(a, b, c);
    REBAY_CHECK(std::isfinite(s), "triangle " << t << " has sigma " << s
                                     << "; its corner coordinates or their squares are not finite");
    sum += s;
    q.min_sigma = std::min(q.min_sigma, s);
    good += s >= 0.95;
    const int bin = s < 0.35 ? 0 : std::min(QualityReport::kBins - 1, 1 + static_cast<int>((s - 0.35) / 0.05));
    ++q.sigma_histogram[bin];
    double angles[3];
    angles_degrees(a, b, c, angles);
    for (double ang : angles) {
      q.min_angle_deg = std::min(q.min_angle_deg, ang);
      q.max_angle_deg = std::max(q.max_angle_deg, ang);
    }
  }
  q.mean_sigma = sum / static_cast<double>(q.cells);
  q.fraction_sigma_095 = static_cast<double>(good) / static_cast<double>(q.cells);
  if (size) {
    // Interior edges: each undirected edge once; boundary edges excluded.
    std::unordered_set<std::uint64_t> boundary;
    auto key = [](Index a, Index b) {
      return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
    };
    for (Index e = 0; e < mesh.num_boundary_edges(); ++e) boundary.insert(key(mesh.bedge2vert[2 * e], mesh.bedge2vert[2 * e + 1]));
    double s1 = 0, s2 = 0;
    long count = 0, within = 0;
    for (Index t = 0; t < mesh.num_triangles(); ++t) {
      for (int k = 0; k < 3; ++k) {
        const Index a = mesh.tri2vert[3 * t + k], b = mesh.tri2vert[3 * t + (k + 1) % 3];
        if (a > b) {
          // Count an interior edge from the triangle where it runs a > b; its twin runs b > a.
          if (boundary.count(key(a, b))) continue;
          const Vec2 m = 0.5 * (mesh.points[a] + mesh.points[b]);
          const double r = (mesh.points[a] - mesh.points[b]).norm() / size->size(m);
          s1 += r, s2 += r * r, ++count;
          within += (r >= 0.7 && r <= 1.4);
        }
      }
    }
    if (count > 0) {
      q.edge_ratio_mean = s1 / static_cast<double>(count);
      q.edge_ratio_std = std::sqrt(std::max(0.0, s2 / static_cast<double>(count) - q.edge_ratio_mean * q.edge_ratio_mean));
      q.edge_ratio_within = static_cast<double>(within) / static_cast<double>(count);
    }
  }
  return q;
}

std::string quality_json(const QualityReport& q) {
  std::ostringstream o;
  o.precision(6);
  o << "{\n  \"cells\": " << q.cells << ",\n  \"points\": " << q.points << ",\n  \"sigma_histogram\": [";
  for (int b = 0; b < QualityReport::kBins; ++b) {
    o << (b ? ", " : "") << "{\"from\": " << QualityReport::bin_lower(b) << ", \"to\": " << QualityReport::bin_upper(b)
      << ", \"count\": " << q.sigma_histogram[b] << ", \"fraction\": "
      << (q.cells ? static_cast<double>(q.sigma_histogram[b]) / static_cast<double>(q.cells) : 0.0) << "}";
  }
  o << "],\n  \"fraction_sigma_ge_0.95\": " << q.fraction_sigma_095 << ",\n  \"min_sigma\": " << q.min_sigma
    << ",\n  \"mean_sigma\": " << q.mean_sigma << ",\n  \"min_angle_deg\": " << q.min_angle_deg
    << ",\n  \"max_angle_deg\": " << q.max_angle_deg << ",\n  \"edge_length_ratio\": {\"mean\": " << q.edge_ratio_mean
    << ", \"std\": " << q.edge_ratio_std << ", \"fraction_within_0.7_1.4\": " << q.edge_ratio_within << "}\n}\n";
  return o.str();
}

std::string quality_table(const QualityReport& q) {
  std::ostringstream o;
  char line[128];
  std::snprintf(line, sizeof line, "  sigma1 sigma2  fraction\n");
  o << line;
  for (int b = 0; b < QualityReport::kBins; ++b) {
    std::snprintf(line, sizeof line, "  %5.2f  %5.2f   %.5f\n", QualityReport::bin_lower(b), QualityReport::bin_upper(b),
                  q.cells ? static_cast<double>(q.sigma_histogram[b]) / static_cast<double>(q.cells) : 0.0);
    o << line;
  }
  return o.str();
}

}  // namespace rebay
