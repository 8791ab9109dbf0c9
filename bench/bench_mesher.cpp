// 2D meshing benchmark (issue 3, "Quality and speed"): the ellipse_uniform domain (semi-axes 2 and 1,
// uniform target edge length h) meshed at about 1e4, 1e5 and 1e6 triangles, in the same run, by
//   rebay   rebay::generate_mesh, UniformSizeField(h), default MesherOptions (method 2, smoothing);
//           time = generate_mesh only (boundary discretisation included, output excluded);
//   gmsh    Gmsh's Frontal-Delaunay, `gmsh -2 -algo front2d -nt 1 -format msh22` on a .geo of the same
//           ellipse (four Ellipse arcs, size h on the points and Mesh.MeshSizeMin/Max = h) as a
//           subprocess; time = Gmsh's own "Done meshing 1D" + "Done meshing 2D" wall times (the
//           process wall clock, which adds start-up and writing the .msh, is printed alongside);
//   cgal    CGAL's Delaunay_mesher_2: a constrained Delaunay triangulation of the ellipse boundary
//           discretised at spacing h (rebay's discretise_boundary with the same uniform field), then
//           refine_Delaunay_mesh_2 with Delaunay_mesh_size_criteria_2(0.125, h); time = refine only.
// Quality for all three: rebay::measure_quality on the resulting Mesh2 with the tool's own h.
//
// h is chosen per tool and target so that every tool gets about the same number of triangles: two
// calibration runs per tool (about 1e4 and 1e5 triangles) fit N(h) = a / h^2 + b / h, which is
// solved for the target. Each measurement is repeated (default 3 times, the tools taking turns) and
// the best time is kept.
//
// Columns: wall s / cpu s (best of the repeats; CPU time is printed because the benchmark machine
// is shared, and it is what the load disturbs least), tri/s = triangles / wall s, /rebay and
// cpu/reb = the tool's time over rebay's at the same target in this run, s>=.95 = fraction of
// triangles with sigma = 2 r_in / r_circ >= 0.95, min s = min sigma, edge ok = fraction of interior
// edges with length / h in [0.7, 1.4] (h the tool's own; CGAL's size bound caps the longest edge,
// so its edges are shorter than h by design), gmsh proc w/cpu = the gmsh subprocess wall and CPU.
//
//   build/bench/bench_mesher                    1e4, 1e5, 1e6; rebay, gmsh, cgal; 3 repeats
//   build/bench/bench_mesher --quick            1e4 and 1e5 only
//   build/bench/bench_mesher --repeat N         N repeats per measurement
//   build/bench/bench_mesher --tools rebay,cgal a subset of the tools

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "core/error.hpp"
#include "io/gmsh_reader.hpp"
#include "mesh/boundary_mesh.hpp"
#include "mesh/domain.hpp"
#include "mesh/mesh2.hpp"
#include "quality/quality.hpp"
#include "rebay/mesher.hpp"
#include "size/size_field.hpp"

#ifdef REBAY_HAVE_CGAL
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#endif

namespace {

namespace fs = std::filesystem;
using rebay::Index;
using rebay::Vec2;
using namespace rebay::bench;

constexpr double kA = 2.0, kB = 1.0;  // semi-axes of the ellipse (cases/ellipse_uniform)

rebay::Domain ellipse_domain() {
  rebay::Domain d;
  d.loops.push_back(rebay::make_ellipse("ellipse", Vec2(0, 0), kA, kB));
  d.loops[0].pieces[0].marker = "wall";
  return d;
}

struct Run {
  long triangles = 0;
  double seconds = 0;          // the meshing wall time reported in the table
  double cpu = 0;              // the meshing CPU time
  double process_seconds = 0;  // gmsh only: the subprocess wall clock
  double process_cpu = 0;      // gmsh only: the subprocess CPU time (user + system)
  rebay::QualityReport quality;
};

// ---- rebay ---------------------------------------------------------------------------------------

Run run_rebay(double h, bool with_quality) {
  const rebay::Domain domain = ellipse_domain();
  const rebay::UniformSizeField size(h);
  const rebay::MesherOptions options;
  const auto t0 = Clock::now();
  const double c0 = cpu_seconds();
  rebay::PlanarMesh mesh = rebay::generate_mesh(domain, size, options);
  Run r;
  r.cpu = cpu_seconds() - c0;
  r.seconds = seconds_since(t0);
  const rebay::Mesh2 m = rebay::to_mesh2(mesh);
  r.triangles = m.num_triangles();
  if (with_quality) r.quality = rebay::measure_quality(m, &size);
  return r;
}

// ---- Gmsh ----------------------------------------------------------------------------------------

fs::path g_tmp;  // the benchmark's scratch directory

// From the last "Done meshing <dim> (Wall Xs, CPU Ys)" in gmsh's log: X (which = "Wall") or Y
// (which = "CPU"), or NaN.
double gmsh_reported(const std::string& log, const std::string& dim, const std::string& which) {
  const std::size_t at = log.rfind("Done meshing " + dim + " (Wall ");
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t v = log.find(which + " ", at);
  if (v == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  return std::strtod(log.c_str() + v + which.size() + 1, nullptr);
}

Run run_gmsh(double h, bool with_quality) {
  const fs::path geo = g_tmp / "ellipse.geo", msh = g_tmp / "out.msh", log = g_tmp / "gmsh.log";
  {
    std::ofstream out(geo);
    out.precision(17);
    out << "// ellipse_uniform: semi-axes " << kA << " and " << kB << ", uniform size h\n"
        << "h = " << h << ";\n"
        << "Mesh.MeshSizeMin = h;\nMesh.MeshSizeMax = h;\n"
        << "Point(1) = {0, 0, 0, h};\n"
        << "Point(2) = {" << kA << ", 0, 0, h};\nPoint(3) = {0, " << kB << ", 0, h};\n"
        << "Point(4) = {" << -kA << ", 0, 0, h};\nPoint(5) = {0, " << -kB << ", 0, h};\n"
        // Ellipse(tag) = {start, centre, point on the major axis, end}; arcs below pi.
        << "Ellipse(1) = {2, 1, 2, 3};\nEllipse(2) = {3, 1, 4, 4};\n"
        << "Ellipse(3) = {4, 1, 4, 5};\nEllipse(4) = {5, 1, 2, 2};\n"
        << "Curve Loop(1) = {1, 2, 3, 4};\nPlane Surface(1) = {1};\n";
    REBAY_CHECK(out.good(), "cannot write " << geo);
  }
  fs::remove(msh);
  const std::string cmd = "gmsh -2 -algo front2d -nt 1 -format msh22 -o '" + msh.string() + "' '" + geo.string() +
                          "' > '" + log.string() + "' 2>&1";
  const auto t0 = Clock::now();
  const double c0 = children_cpu_seconds();
  const int status = std::system(cmd.c_str());
  Run r;
  r.process_cpu = children_cpu_seconds() - c0;
  r.process_seconds = seconds_since(t0);
  const std::string text = read_text(log);
  REBAY_CHECK(status == 0 && fs::exists(msh), "gmsh failed (status " << status << "); its log:\n" << text);
  // Gmsh's own meshing times (1D + 2D); the process figures if it printed none.
  auto reported = [&](const std::string& which, double fallback) {
    const double t1 = gmsh_reported(text, "1D", which), t2 = gmsh_reported(text, "2D", which);
    return std::isnan(t2) ? fallback : (std::isnan(t1) ? 0.0 : t1) + t2;
  };
  r.seconds = reported("Wall", r.process_seconds);
  r.cpu = reported("CPU", r.process_cpu);
  const rebay::Mesh2 m = rebay::gmsh_to_mesh2(rebay::read_gmsh(msh));
  r.triangles = m.num_triangles();
  if (with_quality) {
    const rebay::UniformSizeField size(h);
    r.quality = rebay::measure_quality(m, &size);
  }
  return r;
}

// ---- CGAL ----------------------------------------------------------------------------------------

#ifdef REBAY_HAVE_CGAL
Run run_cgal(double h, bool with_quality) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
  using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
  using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;

  const rebay::Domain domain = ellipse_domain();
  const rebay::UniformSizeField size(h);
  const rebay::BoundaryMesh boundary = rebay::discretise_boundary(domain, size);
  CDT cdt;
  std::vector<CDT::Vertex_handle> handles;
  handles.reserve(boundary.points.size());
  for (const Vec2& p : boundary.points) handles.push_back(cdt.insert(K::Point_2(p.x(), p.y())));
  for (const rebay::BoundaryEdge& e : boundary.edges) cdt.insert_constraint(handles[static_cast<std::size_t>(e.a)], handles[static_cast<std::size_t>(e.b)]);

  const auto t0 = Clock::now();
  const double c0 = cpu_seconds();
  CGAL::refine_Delaunay_mesh_2(cdt, Criteria(0.125, h));
  Run r;
  r.cpu = cpu_seconds() - c0;
  r.seconds = seconds_since(t0);

  // The faces in the domain as a Mesh2 (CGAL's faces are CCW); boundary edges where the neighbour
  // is outside the domain, with the domain on their left.
  rebay::Mesh2 m;
  std::map<CDT::Vertex_handle, Index> ids;
  auto id = [&](CDT::Vertex_handle v) {
    auto [it, fresh] = ids.try_emplace(v, m.num_points());
    if (fresh) m.points.emplace_back(v->point().x(), v->point().y());
    return it->second;
  };
  m.marker_names = {"wall"};
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    for (int k = 0; k < 3; ++k) m.tri2vert.push_back(id(f->vertex(k)));
    for (int k = 0; k < 3; ++k) {
      if (cdt.is_infinite(f->neighbor(k)) || !f->neighbor(k)->is_in_domain()) {
        m.bedge2vert.push_back(id(f->vertex(CDT::ccw(k))));
        m.bedge2vert.push_back(id(f->vertex(CDT::cw(k))));
        m.bedge2marker.push_back(0);
      }
    }
  }
  r.triangles = m.num_triangles();
  if (with_quality) r.quality = rebay::measure_quality(m, &size);
  return r;
}
#endif

// ---- driver --------------------------------------------------------------------------------------

using Runner = Run (*)(double, bool);

struct Tool {
  std::string name;
  Runner run;
  double a = 0, b = 0;  // N(h) = a / h^2 + b / h
};

// Equilateral triangles of edge h cover the area pi a b: N = pi a b / (sqrt(3)/4 h^2).
double equilateral_h(double n) { return std::sqrt(M_PI * kA * kB / (std::sqrt(3.0) / 4.0 * n)); }

void calibrate(Tool& tool) {
  const double h1 = equilateral_h(1e4), h2 = equilateral_h(1e5);
  const double n1 = static_cast<double>(tool.run(h1, false).triangles);
  const double n2 = static_cast<double>(tool.run(h2, false).triangles);
  // n = a u^2 + b u with u = 1/h: two equations, two unknowns.
  const double u1 = 1 / h1, u2 = 1 / h2;
  const double det = u1 * u1 * u2 - u2 * u2 * u1;
  tool.a = (n1 * u2 - n2 * u1) / det;
  tool.b = (u1 * u1 * n2 - u2 * u2 * n1) / det;
  if (!(tool.a > 0)) tool.a = n2 * h2 * h2, tool.b = 0;
}

double h_for(const Tool& tool, double n) {
  const double u = (-tool.b + std::sqrt(tool.b * tool.b + 4 * tool.a * n)) / (2 * tool.a);
  return 1 / u;
}

struct Row {
  std::string tool;
  double target = 0, h = 0;
  Run best;
};

}  // namespace

int main(int argc, char** argv) {
  PeerBenchArgs args;
  args.repeat = 3;
  args.tools = "rebay,gmsh,cgal";
  if (!parse_peer_bench_args(argc, argv, args)) return 2;
  const int repeat = args.repeat;
  std::vector<Tool> tools;
  if (args.wants("rebay")) tools.push_back({"rebay", run_rebay});
  if (args.wants("gmsh")) {
    if (command_works("gmsh --version > /dev/null 2>&1"))
      tools.push_back({"gmsh", run_gmsh});
    else
      std::printf("# gmsh not found on PATH: skipped\n");
  }
#ifdef REBAY_HAVE_CGAL
  if (args.wants("cgal")) tools.push_back({"cgal", run_cgal});
#else
  if (args.wants("cgal")) std::printf("# built without CGAL: skipped\n");
#endif
  if (tools.empty()) return 2;

  const ScratchDirectory scratch("rebay-bench-mesher");
  g_tmp = scratch.path();

  std::vector<double> targets = {1e4, 1e5};
  if (!args.quick) targets.push_back(1e6);

  try {
    std::printf("# ellipse_uniform (semi-axes %g, %g), best of %d; load average at start: %s\n", kA, kB, repeat,
                loadavg().c_str());
    for (Tool& t : tools) {
      calibrate(t);
      std::printf("# %-5s calibration N(h) = %.4f / h^2 + %.3f / h\n", t.name.c_str(), t.a, t.b);
    }
    std::fflush(stdout);
    // The repeats are interleaved: round k runs every size with every tool once, so that a change of
    // the machine's load during the run hits every tool and every size alike (t(1e6)/t(1e5) is a
    // ratio of minima taken over the same rounds).
    std::vector<Row> rows;
    const double inf = std::numeric_limits<double>::infinity();
    for (double target : targets)
      for (const Tool& t : tools) {
        Row row{t.name, target, h_for(t, target), {}};
        row.best.seconds = row.best.cpu = row.best.process_seconds = row.best.process_cpu = inf;
        rows.push_back(row);
      }
    for (int k = 0; k < repeat; ++k) {
      for (std::size_t s = 0; s < targets.size(); ++s) {
        const double target = targets[s];
        const std::size_t first = s * tools.size();
        for (std::size_t i = 0; i < tools.size(); ++i) {
          Row& row = rows[first + i];
          const Run r = tools[i].run(row.h, k == 0);
          if (k == 0) row.best.quality = r.quality, row.best.triangles = r.triangles;
          row.best.seconds = std::min(row.best.seconds, r.seconds);  // best of each figure
          row.best.cpu = std::min(row.best.cpu, r.cpu);
          row.best.process_seconds = std::min(row.best.process_seconds, r.process_seconds);
          row.best.process_cpu = std::min(row.best.process_cpu, r.process_cpu);
          std::fprintf(stderr, "  %-5s %8.0e  wall %.3f s  cpu %.3f s  (load %s)\n", row.tool.c_str(), target,
                       r.seconds, r.cpu, loadavg().c_str());
        }
      }
    }

    std::printf("\n%-6s %7s %9s %9s %8s %8s %9s %7s %7s %8s %8s %7s %15s\n", "tool", "target", "h", "triangles",
                "wall s", "cpu s", "tri/s", "/rebay", "cpu/reb", "s>=.95", "min s", "edge ok", "gmsh proc w/cpu");
    std::map<double, double> rebay_seconds, rebay_cpu;
    for (const Row& r : rows)
      if (r.tool == "rebay") rebay_seconds[r.target] = r.best.seconds, rebay_cpu[r.target] = r.best.cpu;
    for (const Row& r : rows) {
      const double ratio = rebay_seconds.count(r.target) ? r.best.seconds / rebay_seconds[r.target] : NAN;
      const double cpu_ratio = rebay_cpu.count(r.target) ? r.best.cpu / rebay_cpu[r.target] : NAN;
      char process[48] = "-";
      if (r.tool == "gmsh") std::snprintf(process, sizeof process, "%.3f/%.3f", r.best.process_seconds, r.best.process_cpu);
      std::printf("%-6s %7.0e %9.5f %9ld %8.3f %8.3f %9.0f %7.2f %7.2f %7.2f%% %8.3f %6.1f%% %15s\n", r.tool.c_str(),
                  r.target, r.h, r.best.triangles, r.best.seconds, r.best.cpu,
                  static_cast<double>(r.best.triangles) / r.best.seconds, ratio, cpu_ratio,
                  100 * r.best.quality.fraction_sigma_095, r.best.quality.min_sigma,
                  100 * r.best.quality.edge_ratio_within, process);
    }
    if (rebay_seconds.count(1e5) && rebay_seconds.count(1e6))
      std::printf("rebay t(1e6) / t(1e5) = %.2f (wall), %.2f (cpu)\n", rebay_seconds[1e6] / rebay_seconds[1e5],
                  rebay_cpu[1e6] / rebay_cpu[1e5]);
    std::printf("# load average at end: %s\n", loadavg().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_mesher: %s\n", e.what());
    return 1;
  }
  return 0;
}
