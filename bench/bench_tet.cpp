// 3D meshing benchmark (issue 7, "Speed and quality"): the unit cube with a uniform target edge length
// h, tetrahedralised at about 5e4 and 1e6 tetrahedra in the same run by
//   rebay       rebay::mesh_tet_domain: box faces by the 2D method 2, boundary tetrahedralisation,
//               3D method 2, sliver removal (default options); time = all of it, output excluded;
//   tetgen      Debian's `tetgen -pqa<V>F` on a .poly of the cube (quality bound radius/edge 2, the
//               default, volume bound V = h^3 / (6 sqrt 2), the regular tetrahedron's); CPU = TetGen's
//               own "Total running seconds" minus its "Output seconds" (TetGen measures them with
//               clock(), i.e. CPU time); wall = the whole process (it includes writing the output);
//   gmsh-del3d  `gmsh -3 -algo del3d -nt 1` on an OpenCASCADE Box with Mesh.MeshSizeMin/Max = h;
//   gmsh-hxt    the same with `-algo hxt` (one thread); time = the sum of Gmsh's own "Done meshing
//               1D/2D/3D" and "Done optimizing mesh" wall (CPU) times.
// Quality for all of them: rebay::measure_tet_quality on the tool's tetrahedra with the tool's own h.
//
// h is chosen per tool and target so that every tool gets about the same number of tetrahedra: two
// calibration runs per tool (about 1e4 and 1e5 tetrahedra) fit N(h) = a / h^3 + b / h^2, which is
// solved for the target.
//
// Columns: wall s / cpu s (best of the repeats; the machine is shared, so CPU time is printed too),
// tets/s = tetrahedra / cpu s, /rebay and cpu/reb = the tool's time over rebay's at the same target,
// s>=.95 and s>=.90 = fractions with sigma = 3 r_in / r_circ at least that, mean s, min and max
// dihedral angle (degrees), edge ok = fraction of edges with length / h in [0.7, 1.4]. The sigma
// histograms (Table I bins: [0, 0.35), [0.35, 0.40), ..., [0.95, 1]) follow the table, and for each
// peer whether rebay's histogram is better: at every bin edge s, the fraction of rebay's tetrahedra
// with sigma >= s is at least the peer's (rebay's sigma distribution dominates the peer's).
//
//   build/bench/bench_tet                                5e4 and 1e6; all tools; 1 repeat
//   build/bench/bench_tet --quick                        5e4 only
//   build/bench/bench_tet --repeat N --tools rebay,tetgen
// Not part of the test suite: run it by hand.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "core/error.hpp"
#include "io/gmsh_reader.hpp"
#include "size/size_field.hpp"
#include "tet/quality3.hpp"
#include "tet/tet_domain.hpp"

namespace {

namespace fs = std::filesystem;
using rebay::Index;
using rebay::Vec3;
using namespace rebay::bench;

struct Run {
  long tets = 0;
  double seconds = 0, cpu = 0;
  double extra = NAN;  // rebay: min dihedral before sliver removal
  rebay::TetQualityReport quality;
};

fs::path g_tmp;

// ---- rebay ---------------------------------------------------------------------------------------
Run run_rebay(double h, bool with_quality) {
  rebay::TetDomain domain;
  domain.box = rebay::BoxGeometry{Vec3(0, 0, 0), Vec3(1, 1, 1)};
  const rebay::UniformSizeField size(h);
  const rebay::TetMeshOptions options;
  const auto t0 = Clock::now();
  const double c0 = cpu_seconds();
  const rebay::TetMeshResult result = rebay::mesh_tet_domain(domain, size, options);
  Run r;
  r.cpu = cpu_seconds() - c0;
  r.seconds = seconds_since(t0);
  r.tets = result.mesh.num_tets();
  r.extra = result.sliver_stats.min_dihedral_before;
  if (with_quality) r.quality = rebay::measure_tet_quality(result.mesh, &size);
  return r;
}

// ---- TetGen --------------------------------------------------------------------------------------
double tetgen_reported(const std::string& log, const std::string& label) {
  const std::size_t at = log.rfind(label);
  return at == std::string::npos ? NAN : std::strtod(log.c_str() + at + label.size(), nullptr);
}

Run run_tetgen(double h, bool with_quality) {
  const fs::path poly = g_tmp / "cube.poly", log = g_tmp / "tetgen.log";
  {
    std::ofstream out(poly);
    out << "8 3 0 0\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n"
        << "6 0\n1\n4 1 2 3 4\n1\n4 5 6 7 8\n1\n4 1 2 6 5\n1\n4 2 3 7 6\n1\n4 3 4 8 7\n1\n4 4 1 5 8\n0\n0\n";
  }
  const double volume = h * h * h / (6.0 * std::sqrt(2.0));
  char bound[64];
  std::snprintf(bound, sizeof bound, "%.10g", volume);
  const std::string cmd = "cd '" + g_tmp.string() + "' && tetgen -pqa" + bound + "F cube.poly > '" + log.string() + "' 2>&1";
  const auto t0 = Clock::now();
  const double c0 = children_cpu_seconds();
  const int status = std::system(cmd.c_str());
  Run r;
  r.cpu = children_cpu_seconds() - c0;
  const double process_seconds = seconds_since(t0);
  const std::string text = read_text(log);
  REBAY_CHECK(status == 0, "tetgen failed (status " << status << "); its log:\n" << text);
  const double total = tetgen_reported(text, "Total running seconds:");
  const double output = tetgen_reported(text, "Output seconds:");
  // TetGen's figures come from clock(): CPU time of the process, so they are compared with CPU times.
  r.seconds = process_seconds;
  if (!std::isnan(total)) r.cpu = total - (std::isnan(output) ? 0.0 : output);
  // cube.1.node / cube.1.ele (1-based, as the .poly).
  std::ifstream node(g_tmp / "cube.1.node"), ele(g_tmp / "cube.1.ele");
  long n = 0, dim = 0, attributes = 0, markers = 0;
  node >> n >> dim >> attributes >> markers;
  std::vector<Vec3> points(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) {
    long id;
    double x, y, z, skip;
    node >> id >> x >> y >> z;
    for (long k = 0; k < attributes + markers; ++k) node >> skip;
    points[static_cast<std::size_t>(id - 1)] = Vec3(x, y, z);
  }
  long m = 0, per = 0, eattr = 0;
  ele >> m >> per >> eattr;
  std::vector<Index> tets(static_cast<std::size_t>(4 * m));
  for (long i = 0; i < m; ++i) {
    long id, v[4];
    double skip;
    ele >> id >> v[0] >> v[1] >> v[2] >> v[3];
    for (long k = 0; k < eattr; ++k) ele >> skip;
    for (int k = 0; k < 4; ++k) tets[static_cast<std::size_t>(4 * i + k)] = static_cast<Index>(v[k] - 1);
  }
  REBAY_CHECK(node && ele, "cannot read TetGen's output in " << g_tmp);
  r.tets = m;
  if (with_quality) {
    const rebay::UniformSizeField size(h);
    r.quality = rebay::measure_tet_quality(points, tets, &size);
  }
  return r;
}

// ---- Gmsh ----------------------------------------------------------------------------------------
// The sum over the lines "Done meshing ..." / "Done optimizing mesh" of their (Wall Xs, CPU Ys) figure.
double gmsh_reported(const std::string& log, const std::string& which) {
  double sum = 0;
  bool any = false;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("Done meshing") == std::string::npos && line.find("Done optimizing mesh") == std::string::npos)
      continue;
    const std::size_t at = line.find("(Wall ");
    if (at == std::string::npos) continue;
    const std::size_t v = line.find(which + " ", at);
    if (v == std::string::npos) continue;
    sum += std::strtod(line.c_str() + v + which.size() + 1, nullptr);
    any = true;
  }
  return any ? sum : NAN;
}

Run run_gmsh(double h, bool with_quality, const std::string& algo) {
  const fs::path geo = g_tmp / "cube.geo", msh = g_tmp / "out.msh", log = g_tmp / "gmsh.log";
  {
    std::ofstream out(geo);
    out.precision(17);
    out << "SetFactory(\"OpenCASCADE\");\nh = " << h << ";\nBox(1) = {0, 0, 0, 1, 1, 1};\n"
        << "Mesh.MeshSizeMin = h;\nMesh.MeshSizeMax = h;\n";
  }
  fs::remove(msh);
  const std::string cmd = "gmsh -3 -algo " + algo + " -nt 1 -format msh22 -o '" + msh.string() + "' '" +
                          geo.string() + "' > '" + log.string() + "' 2>&1";
  const auto t0 = Clock::now();
  const double c0 = children_cpu_seconds();
  const int status = std::system(cmd.c_str());
  Run r;
  const double process_cpu = children_cpu_seconds() - c0;
  const double process_seconds = seconds_since(t0);
  const std::string text = read_text(log);
  REBAY_CHECK(status == 0 && fs::exists(msh), "gmsh failed (status " << status << "); its log:\n" << text);
  const double wall = gmsh_reported(text, "Wall"), cpu = gmsh_reported(text, "CPU");
  r.seconds = std::isnan(wall) ? process_seconds : wall;
  r.cpu = std::isnan(cpu) ? process_cpu : cpu;
  const rebay::Mesh3 m = rebay::gmsh_to_mesh3(rebay::read_gmsh(msh));
  r.tets = m.num_tets();
  if (with_quality) {
    const rebay::UniformSizeField size(h);
    r.quality = rebay::measure_tet_quality(m, &size);
  }
  return r;
}
Run run_gmsh_del3d(double h, bool q) { return run_gmsh(h, q, "del3d"); }
Run run_gmsh_hxt(double h, bool q) { return run_gmsh(h, q, "hxt"); }

// ---- driver --------------------------------------------------------------------------------------
using Runner = Run (*)(double, bool);
struct Tool {
  std::string name;
  Runner run;
  double a = 0, b = 0;  // N(h) = a / h^3 + b / h^2
};

// Regular tetrahedra of edge h fill the unit cube with N = 6 sqrt(2) / h^3.
double regular_h(double n) { return std::cbrt(6.0 * std::sqrt(2.0) / n); }

void calibrate(Tool& tool) {
  const double h1 = regular_h(1e4), h2 = regular_h(1e5);
  const double n1 = static_cast<double>(tool.run(h1, false).tets);
  const double n2 = static_cast<double>(tool.run(h2, false).tets);
  // n = a u^3 + b u^2 with u = 1 / h.
  const double u1 = 1 / h1, u2 = 1 / h2;
  const double det = u1 * u1 * u1 * u2 * u2 - u2 * u2 * u2 * u1 * u1;
  tool.a = (n1 * u2 * u2 - n2 * u1 * u1) / det;
  tool.b = (u1 * u1 * u1 * n2 - u2 * u2 * u2 * n1) / det;
  if (!(tool.a > 0)) tool.a = n2 * h2 * h2 * h2, tool.b = 0;
}

double h_for(const Tool& tool, double n) {
  double lo = 1e-3, hi = 1e4;  // in u = 1 / h: N is increasing for u > 0 when a > 0, b > -a u
  for (int i = 0; i < 200; ++i) {
    const double u = 0.5 * (lo + hi);
    (tool.a * u * u * u + tool.b * u * u < n ? lo : hi) = u;
  }
  return 2 / (lo + hi);
}

struct Row {
  std::string tool;
  double target = 0, h = 0;
  Run best;
};

}  // namespace

int main(int argc, char** argv) {
  PeerBenchArgs args;
  args.tools = "rebay,tetgen,gmsh-del3d,gmsh-hxt";
  if (!parse_peer_bench_args(argc, argv, args)) return 2;
  const int repeat = args.repeat;
  std::vector<Tool> tools;
  if (args.wants("rebay")) tools.push_back({"rebay", run_rebay});
  const bool have_tetgen = command_works("command -v tetgen > /dev/null 2>&1");
  const bool have_gmsh = command_works("gmsh --version > /dev/null 2>&1");
  if (args.wants("tetgen")) {
    if (have_tetgen) tools.push_back({"tetgen", run_tetgen});
    else std::printf("# tetgen not found on PATH: skipped\n");
  }
  for (const auto& [name, runner] : {std::pair<std::string, Runner>{"gmsh-del3d", run_gmsh_del3d}, {"gmsh-hxt", run_gmsh_hxt}}) {
    if (!args.wants(name)) continue;
    if (have_gmsh) tools.push_back({name, runner});
    else std::printf("# gmsh not found on PATH: %s skipped\n", name.c_str());
  }
  if (tools.empty()) return 2;
  const ScratchDirectory scratch("rebay-bench-tet");
  g_tmp = scratch.path();
  std::vector<double> targets = {5e4};
  if (!args.quick) targets.push_back(1e6);
  try {
    std::printf("# unit cube, uniform h, best of %d; one thread each; load average at start: %s\n", repeat,
                loadavg().c_str());
    for (Tool& t : tools) {
      calibrate(t);
      std::printf("# %-10s calibration N(h) = %.4f / h^3 + %.3f / h^2\n", t.name.c_str(), t.a, t.b);
    }
    std::fflush(stdout);
    std::vector<Row> rows;
    for (double target : targets) {
      for (const Tool& t : tools) {
        Row row{t.name, target, h_for(t, target), {}};
        row.best.seconds = row.best.cpu = std::numeric_limits<double>::infinity();
        for (int k = 0; k < repeat; ++k) {
          const Run r = t.run(row.h, k == 0);
          if (k == 0) row.best.quality = r.quality, row.best.tets = r.tets, row.best.extra = r.extra;
          row.best.seconds = std::min(row.best.seconds, r.seconds);
          row.best.cpu = std::min(row.best.cpu, r.cpu);
          std::fprintf(stderr, "  %-10s %8.0e  wall %.3f s  cpu %.3f s  (load %s)\n", t.name.c_str(), target,
                       r.seconds, r.cpu, loadavg().c_str());
        }
        rows.push_back(row);
      }
    }
    std::printf("\n%-10s %7s %7s %8s %8s %8s %9s %7s %7s %6s %6s %6s %7s %7s %7s\n", "tool", "target", "h", "tets",
                "wall s", "cpu s", "tets/s", "/rebay", "cpu/reb", "s>=.95", "s>=.90", "mean s", "min dih", "max dih",
                "edge ok");
    std::map<double, double> rebay_seconds, rebay_cpu;
    for (const Row& r : rows)
      if (r.tool == "rebay") rebay_seconds[r.target] = r.best.seconds, rebay_cpu[r.target] = r.best.cpu;
    for (const Row& r : rows) {
      const double ratio = rebay_seconds.count(r.target) ? r.best.seconds / rebay_seconds[r.target] : NAN;
      const double cpu_ratio = rebay_cpu.count(r.target) ? r.best.cpu / rebay_cpu[r.target] : NAN;
      const rebay::TetQualityReport& q = r.best.quality;
      std::printf("%-10s %7.0e %7.4f %8ld %8.3f %8.3f %9.0f %7.2f %7.2f %6.3f %6.3f %6.3f %7.2f %7.2f %7.3f\n",
                  r.tool.c_str(), r.target, r.h, r.best.tets, r.best.seconds, r.best.cpu,
                  static_cast<double>(r.best.tets) / r.best.cpu, ratio, cpu_ratio, q.fraction_sigma_095,
                  q.fraction_sigma_090, q.mean_sigma, q.min_dihedral_deg, q.max_dihedral_deg, q.edge_ratio_within);
    }
    std::printf("\nsigma histogram (fractions; bins [0,.35) [.35,.40) ... [.95,1]):\n");
    for (const Row& r : rows)
      std::printf("%-10s %7.0e  %s\n", r.tool.c_str(), r.target, rebay::sigma_histogram_line(r.best.quality).c_str());
    // Dominance: fraction with sigma >= the lower edge of bin b, for every b.
    auto at_least = [](const rebay::TetQualityReport& q, int b) {
      long n = 0;
      for (int k = b; k < rebay::TetQualityReport::kBins; ++k) n += q.sigma_histogram[static_cast<std::size_t>(k)];
      return q.cells ? static_cast<double>(n) / static_cast<double>(q.cells) : 0.0;
    };
    for (const Row& r : rows) {
      if (r.tool == "rebay") continue;
      for (const Row& mine : rows) {
        if (mine.tool != "rebay" || mine.target != r.target) continue;
        int worse = -1;  // the first bin where rebay has a smaller fraction at or above
        for (int b = 1; b < rebay::TetQualityReport::kBins && worse < 0; ++b)
          if (at_least(mine.best.quality, b) < at_least(r.best.quality, b)) worse = b;
        if (worse < 0)
          std::printf("# %.0e: rebay's sigma histogram dominates %s's\n", r.target, r.tool.c_str());
        else
          std::printf("# %.0e: rebay's sigma histogram does NOT dominate %s's (sigma >= %.2f: %.3f vs %.3f)\n",
                      r.target, r.tool.c_str(), 0.30 + 0.05 * worse, at_least(mine.best.quality, worse),
                      at_least(r.best.quality, worse));
      }
    }
    for (const Row& r : rows)
      if (r.tool == "rebay")
        std::printf("# rebay %.0e: min dihedral %.2f deg before sliver removal, %.2f after\n", r.target, r.best.extra,
                    r.best.quality.min_dihedral_deg);
    std::printf("# load average at end: %s\n", loadavg().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_tet: %s\n", e.what());
    return 1;
  }
  return 0;
}
