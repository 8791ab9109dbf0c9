// Local re-insertion against regeneration (issue 6, locality): a sequence of NACA 0012 size fields
// (a wall-distance growth and an upper-surface "shock" band, sampled at the current mesh's vertices
// as the estimator's nodal sizes are, graded and clamped), whose count grows for three cycles and
// then plateaus while the band drifts slightly (the target changes by < 10% over most of the
// domain). Per cycle: the mesh is adapted (adapt_mesh) and, for comparison, regenerated to the same
// field; printed are the kept fraction (new-mesh triangles with the same three vertex positions as an
// old triangle, over the new mesh's triangles), the fraction of old vertices whose target changed
// by < 10%, and the CPU seconds of both (the best of --repeat runs; the thread's CPU clock).
//
//   build/bench/bench_adapt [--repeat 3] [--cycles 7] [--keep-delta 1.5] [--perf-adapt N]
// --perf-adapt N: only adapt the last cycle N times (for `perf record`).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "adapt/estimator_fields.hpp"
#include "adapt/local_adapt.hpp"
#include "adapt/mesh_change.hpp"
#include "adapt/mesh_topology.hpp"
#include "adapt/nodal_gradation.hpp"
#include "config/case_config.hpp"
#include "quality/quality.hpp"
#include "rebay/mesher.hpp"
#include "size/composition.hpp"

using namespace rebay;

using rebay::bench::thread_cpu_seconds;

namespace {

// The analytic target of cycle k: scale s, shock at x_s.
double target(const Vec2& p, double s, double xs) {
  const double dx = std::clamp(p.x(), 0.0, 1.0) - p.x();
  const double d = std::hypot(dx, p.y());
  double h = 0.012 + 0.3 * d;
  if (p.y() > 0.0 && p.y() < 0.45 && p.x() > 0.3 && p.x() < 0.9) h = std::min(h, 0.0025 + 0.15 * std::fabs(p.x() - xs));
  if (p.x() < 0.05) h = std::min(h, 0.004 + 0.3 * std::hypot(p.x(), p.y()));
  return std::min(6.0, s * h);
}

SizeFieldPtr nodal_field(const Mesh2& mesh, double s, double xs) {
  std::vector<double> h(mesh.points.size());
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = target(mesh.points[i], s, xs);
  const VertexGraph graph = vertex_graph(mesh);
  h = grade_nodal_sizes(mesh, graph, h, 0.3);
  return std::make_shared<ClampedSizeField>(std::make_shared<NodalSizeField>(mesh, std::move(h), "bench"), 0.001, 6.0);
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3, cycles = 7, perf_adapt = 0;
  double keep_delta = AdaptOptions{}.keep_delta;
  bool smooth_neighbours = true;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--repeat")) repeat = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--cycles")) cycles = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--perf-adapt")) perf_adapt = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--keep-delta")) keep_delta = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--smooth-neighbours")) smooth_neighbours = std::atoi(argv[i + 1]) != 0;
  }
  const CaseConfig config = load_case(std::string(REBAY_SOURCE_DIR) + "/cases/naca0012", {});
  const MesherOptions& mo = config.mesher;
  // Counts grow by 1.4x for three cycles, then plateau; the band drifts by 0.001 chord per cycle.
  auto scale = [](int k) { return 0.55 * (k < 3 ? std::pow(1.4, 0.5 * (3 - k)) : 1.0); };
  auto shock = [](int k) { return 0.62 + 0.001 * k; };
  PlanarMesh planar = generate_mesh(config.domain, *nodal_field(to_mesh2(generate_mesh(config.domain, UniformSizeField(0.2), mo)), scale(0), shock(0)), mo);
  Mesh2 mesh = to_mesh2(planar);
  SizeFieldPtr size = nodal_field(mesh, scale(0), shock(0));
  std::printf("| cycle | points | target within 10%% | kept | adapt CPU s | regenerate CPU s | ratio | sigma>=0.95 adapt / regen | min angle adapt / regen | edge/h in [0.7,1.4] adapt / regen |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (int k = 1; k <= cycles; ++k) {
    const SizeFieldPtr next = nodal_field(mesh, scale(k), shock(k));
    std::size_t within = 0;
    for (const Vec2& x : mesh.points) within += std::fabs(next->size(x) / size->size(x) - 1.0) < 0.1 ? 1u : 0u;
    AdaptOptions options;
    options.mesher = mo;
    options.count_kept = false;
    options.keep_delta = keep_delta;
    options.smooth_kept_neighbours = smooth_neighbours;
    if (perf_adapt > 0 && k == cycles) {
      for (int r = 0; r < perf_adapt; ++r) {
        PlanarMesh copy = planar;
        adapt_mesh(copy, *next, options);
      }
      return 0;
    }
    double adapt_cpu = INFINITY, regen_cpu = INFINITY;
    PlanarMesh adapted, regenerated;
    for (int r = 0; r < repeat; ++r) {
      PlanarMesh copy = planar;
      const double c0 = thread_cpu_seconds();
      adapt_mesh(copy, *next, options);
      adapt_cpu = std::min(adapt_cpu, thread_cpu_seconds() - c0);
      const double c1 = thread_cpu_seconds();
      PlanarMesh scratch = generate_mesh(config.domain, *next, mo);
      regen_cpu = std::min(regen_cpu, thread_cpu_seconds() - c1);
      if (r == repeat - 1) regenerated = std::move(scratch);
      if (r == repeat - 1) adapted = std::move(copy);
    }
    const Mesh2 next_mesh = to_mesh2(adapted);
    const MeshChange change = compare_meshes(mesh, next_mesh);
    const QualityReport qa = measure_quality(next_mesh, next.get());
    const QualityReport qr = measure_quality(to_mesh2(regenerated), next.get());
    std::printf("| %d | %d | %.2f | %.3f | %.4f | %.4f | %.2f | %.3f / %.3f | %.1f / %.1f | %.3f / %.3f |\n", k,
                next_mesh.num_points(), static_cast<double>(within) / static_cast<double>(mesh.points.size()),
                change.kept_triangle_fraction, adapt_cpu, regen_cpu, adapt_cpu / regen_cpu, qa.fraction_sigma_095,
                qr.fraction_sigma_095, qa.min_angle_deg, qr.min_angle_deg, qa.edge_ratio_within, qr.edge_ratio_within);
    std::fflush(stdout);
    planar = std::move(adapted);
    mesh = next_mesh;
    size = next;
  }
  return 0;
}
