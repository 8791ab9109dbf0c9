// The paper's Table I on cases/ellipse_clustered: the sigma distribution of method 1 and method 2,
// each without and with Laplacian smoothing, next to the paper's figures; then the variants the
// project measured to choose its defaults (delta, boundary protection, front order).
//
//   build/bench/bench_table1 [CASE_DIR]     (default: cases/ellipse_clustered)
#include <cstdio>
#include <string>

#include "config/case_config.hpp"
#include "pipeline/mesh_case.hpp"

namespace {

// Table I of the paper, columns: method 1, method 1 smoothed, method 2, method 2 smoothed.
constexpr double kPaper[13][4] = {
    {0.00059, 0.00000, 0.00000, 0.00000}, {0.00117, 0.00117, 0.00000, 0.00000}, {0.00351, 0.00000, 0.00000, 0.00000},
    {0.00527, 0.00059, 0.00060, 0.00000}, {0.01347, 0.00000, 0.00658, 0.00060}, {0.01288, 0.00000, 0.00598, 0.00120},
    {0.02342, 0.00351, 0.00957, 0.00060}, {0.02869, 0.00761, 0.02751, 0.00120}, {0.06792, 0.01288, 0.04844, 0.01316},
    {0.15398, 0.03396, 0.07596, 0.01316}, {0.18150, 0.07436, 0.10176, 0.04785}, {0.20433, 0.22834, 0.16208, 0.15550},
    {0.30328, 0.63759, 0.56160, 0.76675}};

double fraction(const rebay::QualityReport& q, int bin) {
  return q.cells ? static_cast<double>(q.sigma_histogram[bin]) / static_cast<double>(q.cells) : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : std::string(REBAY_SOURCE_DIR) + "/cases/ellipse_clustered";
  const rebay::CaseConfig config = rebay::load_case(dir);
  rebay::QualityReport q[4];
  double seconds[4];
  for (int c = 0; c < 4; ++c) {
    rebay::MesherOptions o = config.mesher;
    o.method = c < 2 ? rebay::MeshMethod::kVoronoiVertex : rebay::MeshMethod::kVoronoiSegment;
    o.smoothing_passes = (c % 2) ? 3 : 0;
    const rebay::MeshedDomain m = rebay::mesh_domain(config.domain, config.size, config.directory, o, 5e7);
    q[c] = m.quality;
    seconds[c] = m.seconds;
  }
  std::printf("Table I on %s (fractions of triangles; paper | rebay)\n", dir.c_str());
  std::printf("%-12s %-19s %-19s %-19s %-19s\n", "sigma", "method 1", "method 1 smoothed", "method 2",
              "method 2 smoothed");
  std::printf("%-12s", "[0.00,0.35)");
  for (int c = 0; c < 4; ++c) std::printf(" %8s | %7.5f", "-", fraction(q[c], 0));
  std::printf("\n");
  for (int b = 1; b < rebay::QualityReport::kBins; ++b) {
    std::printf("[%.2f,%.2f%c", rebay::QualityReport::bin_lower(b), rebay::QualityReport::bin_upper(b),
                b + 1 == rebay::QualityReport::kBins ? ']' : ')');
    for (int c = 0; c < 4; ++c) std::printf(" %8.5f | %7.5f", kPaper[b - 1][c], fraction(q[c], b));
    std::printf("\n");
  }
  std::printf("%-12s", "triangles");
  for (int c = 0; c < 4; ++c) std::printf(" %8s | %7ld", "", q[c].cells);
  std::printf("\n%-12s", "min sigma");
  for (int c = 0; c < 4; ++c) std::printf(" %8s | %7.3f", "", q[c].min_sigma);
  std::printf("\n%-12s", "seconds");
  for (int c = 0; c < 4; ++c) std::printf(" %8s | %7.3f", "", seconds[c]);
  std::printf("\n\nVariants of method 2 with smoothing (fraction sigma >= 0.95, min sigma, triangles):\n");
  struct Variant {
    const char* name;
    double delta;
    rebay::BoundaryProtection protection;
    rebay::FrontOrder order;
    int levels = -1;  // MesherOptions::front_key_levels; -1 keeps the default
  };
  const Variant variants[] = {
      {"delta 1.3, constrained cavity, relative order (default)", 1.3, rebay::BoundaryProtection::kConstrainedCavity,
       rebay::FrontOrder::kRelativeCircumradius},
      {"delta 1.5 (the paper's value)", 1.5, rebay::BoundaryProtection::kConstrainedCavity,
       rebay::FrontOrder::kRelativeCircumradius},
      {"delta 1.2", 1.2, rebay::BoundaryProtection::kConstrainedCavity, rebay::FrontOrder::kRelativeCircumradius},
      {"paper's protection (discard points reaching external triangles)", 1.3,
       rebay::BoundaryProtection::kDiscardPoint, rebay::FrontOrder::kRelativeCircumradius},
      {"paper's front order (largest circumradius first)", 1.3, rebay::BoundaryProtection::kConstrainedCavity,
       rebay::FrontOrder::kCircumradius},
      {"exact front key (front_key_levels 0)", 1.3, rebay::BoundaryProtection::kConstrainedCavity,
       rebay::FrontOrder::kRelativeCircumradius, 0},
      {"quantised front key (front_key_levels 256)", 1.3, rebay::BoundaryProtection::kConstrainedCavity,
       rebay::FrontOrder::kRelativeCircumradius, 256},
  };
  for (const Variant& v : variants) {
    rebay::MesherOptions o = config.mesher;
    o.delta = v.delta;
    o.protection = v.protection;
    o.front_order = v.order;
    if (v.levels >= 0) o.front_key_levels = v.levels;
    const rebay::MeshedDomain m = rebay::mesh_domain(config.domain, config.size, config.directory, o, 5e7);
    std::printf("  %-66s %.4f  %.3f  %ld\n", v.name, m.quality.fraction_sigma_095, m.quality.min_sigma, m.quality.cells);
  }
  return 0;
}
