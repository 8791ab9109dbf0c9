// Size-field evaluation throughput (issue 4): evaluations per second on one core, for queries in the
// mesher's spatially coherent order (1e6 random points in the unit square, visited in Hilbert
// order, so consecutive queries are close, as the front's are) and, for reference, in random order.
//
//   build/bench/bench_size_fields            targets: background mesh and OpenVDB >= 1e7/s,
//                                            formula >= 1e6/s (one core)
//   build/bench/bench_size_fields --threads  also with 2 threads sharing each field (wall clock)
// One-thread rates use the thread's CPU time, so a busy machine does not count against them.
// Last, the time to mesh a domain with a background-mesh field against the uniform field of the
// same size (same cell count; target: at most 1.3 times).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "bench_common.hpp"
#include "delaunay/spatial_sort.hpp"
#include "mesh/domain.hpp"
#include "rebay/mesher.hpp"
#include "openvdb/vdb_size_field.hpp"
#include "openvdb/vdb_size_writer.hpp"
#include "size/background_mesh.hpp"
#include "size/distance.hpp"
#include "size/formula_size_field.hpp"
#include "size/gradation.hpp"

using rebay::bench::seconds_since;
using rebay::bench::thread_cpu_seconds;

namespace {

using rebay::Vec2;

// Evaluations per second of field.size() over xs (best of 3 passes). With one thread the time is
// the thread's CPU time (the machine may be shared: this is the rate of one core); with several,
// each evaluates all of xs and the time is wall-clock. The sum keeps the calls from being dropped.
double rate(const rebay::SizeField& field, const std::vector<Vec2>& xs, int threads, double& sum) {
  double best = 0.0;
  for (int pass = 0; pass < 3; ++pass) {
    if (threads == 1) {
      const double t0 = thread_cpu_seconds();
      double s = 0.0;
      for (const Vec2& x : xs) s += field.size(x);
      const double dt = thread_cpu_seconds() - t0;
      best = std::max(best, static_cast<double>(xs.size()) / dt);
      sum += s;
      continue;
    }
    std::vector<double> sums(static_cast<std::size_t>(threads), 0.0);
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        double s = 0.0;
        for (const Vec2& x : xs) s += field.size(x);
        sums[static_cast<std::size_t>(t)] = s;
      });
    for (auto& th : pool) th.join();
    const double dt = seconds_since(t0);
    best = std::max(best, static_cast<double>(xs.size()) * threads / dt);
    for (double s : sums) sum += s;
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const bool with_threads = argc > 1 && std::strcmp(argv[1], "--threads") == 0;
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);

  std::vector<Vec2> random_order;
  for (int i = 0; i < 1'000'000; ++i) random_order.emplace_back(u(rng), u(rng));
  std::vector<Vec2> coherent;
  for (const rebay::Index i : rebay::hilbert_order(random_order))
    coherent.push_back(random_order[static_cast<std::size_t>(i)]);

  // The fields, set up as a case would: a background mesh of 1e5 back-points (a previous cycle's
  // mesh), a size grid written by `rebay vdb` around an ellipse, a formula, the distance law.
  std::vector<Vec2> back;
  std::vector<double> back_h;
  for (int i = 0; i < 100'000; ++i) {
    back.emplace_back(u(rng) * 1.2 - 0.1, u(rng) * 1.2 - 0.1);
    back_h.push_back(0.002 + 0.05 * std::abs(back.back().x() - 0.5) + 0.02 * back.back().y());
  }
  auto t0 = std::chrono::steady_clock::now();
  const rebay::BackgroundMeshSizeField background(back, back_h);
  const double background_setup = seconds_since(t0);

  std::vector<rebay::BoundaryPolyline> curves(2);
  curves[0].marker = "wall";
  for (int i = 0; i < 2000; ++i) {
    const double a = 2 * M_PI * i / 2000;
    curves[0].points.emplace_back(0.5 + 0.3 * std::cos(a), 0.5 + 0.08 * std::sin(a));
  }
  curves[1].marker = "farfield";
  curves[1].points = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  const std::vector<std::string> wall = {"wall"};
  const rebay::DistanceSizeLaw law{0.002, 0.2, 0.05, 0.0};
  const auto vdb_file = std::filesystem::temp_directory_path() /
                        ("bench_size_fields_" + std::to_string(::getpid()) + ".vdb");
  rebay::VdbSizeGridOptions vdb_options;
  vdb_options.voxel_size = 0.001;
  t0 = std::chrono::steady_clock::now();
  const rebay::VdbSizeGridStats stats =
      rebay::write_distance_size_vdb(vdb_file, curves, wall, law, vdb_options);
  const double vdb_write = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const rebay::SizeFieldPtr vdb = rebay::read_vdb_size_field(vdb_file);
  const double vdb_read = seconds_since(t0);
  std::filesystem::remove(vdb_file);

  const rebay::FormulaSizeField formula("0.002 + 0.05 * sqrt((x - 0.5)^2 + (y - 0.5)^2)");
  const rebay::DistanceSizeField distance(rebay::segments_of(curves, wall), law);
  auto steep = std::make_shared<rebay::FormulaSizeField>("0.002 + 0.5 * abs(x - 0.5)");
  t0 = std::chrono::steady_clock::now();
  const rebay::GradedSizeField graded(steep, 0.3, rebay::Box2{Vec2(0, 0), Vec2(1, 1)});
  const double graded_setup = seconds_since(t0);
  const rebay::UniformSizeField uniform(0.01);

  std::printf("setup: background mesh of %zu back-points %.3f s; vdb grid %lld x %lld voxels "
              "(%lld active) written in %.3f s, read in %.3f s; gradation of a steep formula "
              "(%zu samples) %.3f s\n\n",
              back.size(), background_setup, static_cast<long long>(stats.nx),
              static_cast<long long>(stats.ny), static_cast<long long>(stats.active_voxels),
              vdb_write, vdb_read, graded.num_samples(), graded_setup);

  struct Row {
    const char* name;
    const rebay::SizeField* field;
    double target;
  };
  const Row rows[] = {{"uniform (reference)", &uniform, 0},
                      {"background_mesh", &background, 1e7},
                      {"openvdb", vdb.get(), 1e7},
                      {"formula", &formula, 1e6},
                      {"distance", &distance, 0},
                      {"gradation(formula)", &graded, 0}};
  double sink = 0.0;
  std::printf("%-22s %16s %16s %s%10s\n", "field", "coherent [1/s]", "random [1/s]",
              with_threads ? "  coherent 2 thr " : "", "target");
  for (const Row& r : rows) {
    const double c = rate(*r.field, coherent, 1, sink);
    const double rnd = rate(*r.field, random_order, 1, sink);
    std::printf("%-22s %16.3g %16.3g", r.name, c, rnd);
    if (with_threads) std::printf(" %16.3g", rate(*r.field, coherent, 2, sink));
    if (r.target > 0)
      std::printf("  %8.0e %s\n", r.target, c >= r.target ? "met" : "MISSED");
    else
      std::printf("\n");
  }
  // Meshing with a background mesh (1e4 back-points, all h = 0.004) against uniform h = 0.004.
  rebay::Domain domain;
  domain.loops.push_back(rebay::make_rectangle("box", Vec2(0, 0), Vec2(1, 1), {"farfield"}));
  domain.loops.push_back(rebay::make_circle("wall", Vec2(0.5, 0.5), 0.1));
  std::vector<Vec2> flat_points;
  for (int i = 0; i < 10'000; ++i) flat_points.emplace_back(u(rng) * 1.1 - 0.05, u(rng) * 1.1 - 0.05);
  const rebay::BackgroundMeshSizeField flat(flat_points, std::vector<double>(flat_points.size(), 0.004));
  const rebay::UniformSizeField same(0.004);
  double times[2] = {1e300, 1e300};
  long cells[2] = {0, 0};
  for (int pass = 0; pass < 5; ++pass)
    for (int k = 0; k < 2; ++k) {
      const double t = thread_cpu_seconds();
      const rebay::PlanarMesh mesh =
          rebay::generate_mesh(domain, k == 0 ? static_cast<const rebay::SizeField&>(same) : flat, {});
      times[k] = std::min(times[k], thread_cpu_seconds() - t);
      cells[k] = rebay::to_mesh2(mesh).num_triangles();
    }
  {
    // The mesher's own query order, recorded and replayed against the background mesh alone.
    struct Recording final : rebay::SizeField {
      const rebay::SizeField& f;
      mutable std::vector<Vec2> xs;
      explicit Recording(const rebay::SizeField& field) : f(field) {}
      double size(const Vec2& x) const override { xs.push_back(x); return f.size(x); }
      std::string name() const override { return "recording"; }
    } recording(flat);
    rebay::generate_mesh(domain, recording, {});
    double jump = 0.0, replay_sum = 0.0;
    for (std::size_t i = 1; i < recording.xs.size(); ++i)
      jump += (recording.xs[i] - recording.xs[i - 1]).norm();
    const double t = thread_cpu_seconds();
    for (const Vec2& x : recording.xs) replay_sum += flat.size(x);
    const double replay = thread_cpu_seconds() - t;
    sink += replay_sum;
    std::printf("\nthe mesher asks for h %zu times (mean distance between consecutive queries %.3g, "
                "i.e. %.1f h); replayed on the background mesh alone: %.3g queries/s\n",
                recording.xs.size(), jump / static_cast<double>(recording.xs.size()),
                jump / static_cast<double>(recording.xs.size()) / 0.004,
                static_cast<double>(recording.xs.size()) / replay);
  }
  std::printf("meshing (CPU s, best of 5): uniform %.3f s (%ld triangles), background mesh %.3f s (%ld "
              "triangles): ratio %.3f (target <= 1.3: %s)\n",
              times[0], cells[0], times[1], cells[1], times[1] / times[0],
              times[1] <= 1.3 * times[0] ? "met" : "MISSED");
  std::printf("\n(checksum %.6g)\n", sink);
  return 0;
}
