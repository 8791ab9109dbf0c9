// Delaunay kernel benchmark (issue 2): rebay's Bowyer-Watson against CGAL's Delaunay_triangulation_2
// (Exact_predicates_inexact_constructions_kernel, points inserted as a range so CGAL spatially
// sorts them) on the same points in the same run.
//
//   build/bench/bench_delaunay [--quick] [--repeat K]
//     the full table (1e5, 1e6, 1e7 uniform; 1e6 jittered grid); --quick: 1e5 and 1e6 only.
//     Each case runs K times (default 3), rebay and CGAL alternating; the seconds are each tool's
//     minimum over the K runs (the run least disturbed by other work on a shared machine), "ratio" is
//     the ratio of the minimum CPU times and "med" the median of the K per-run ratios.
//
// Each measurement runs in a child process so that its peak RSS is its own; "bytes/pt" is the
// child's peak RSS minus its RSS after generating the input, per point. Seconds are given as wall
// clock and as CPU time of the triangulation (user + system, CLOCK_PROCESS_CPUTIME_ID); on a
// shared machine the CPU time is the steadier figure, so the ratio is the CPU-time ratio.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "delaunay/delaunay.hpp"

#ifdef REBAY_HAVE_CGAL
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#endif

namespace {

using rebay::Vec2;

std::vector<Vec2> make_points(const std::string& kind, long n) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> p;
  p.reserve(static_cast<std::size_t>(n));
  if (kind == "uniform") {
    for (long i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng));
  } else {  // jittered grid: a sqrt(n) x sqrt(n) grid, each point moved by up to 1% of the spacing
    const long side = std::lround(std::sqrt(static_cast<double>(n)));
    for (long j = 0; j < side; ++j)
      for (long i = 0; i < side; ++i)
        p.emplace_back((static_cast<double>(i) + 0.01 * (u(rng) - 0.5)) / static_cast<double>(side),
                       (static_cast<double>(j) + 0.01 * (u(rng) - 0.5)) / static_cast<double>(side));
  }
  return p;
}

long rss_kib() {  // current resident set, from /proc
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      long v = 0;
      status >> v;
      return v;
    }
    status.ignore(1 << 20, '\n');
  }
  return 0;
}

long peak_rss_kib() {
  rusage r{};
  getrusage(RUSAGE_SELF, &r);
  return r.ru_maxrss;
}

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Measure {
  double seconds = 0;
  double cpu_seconds = 0;
  long triangles = 0;
  double bytes_per_point = 0;
};

// Runs one measurement in the current process (a child).
Measure measure(const std::string& impl, const std::string& kind, long n) {
  std::vector<Vec2> points = make_points(kind, n);
  const long base = rss_kib();
  Measure m;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_now();
  if (impl == "rebay") {
    rebay::DelaunayResult r = rebay::delaunay_triangulate(std::move(points));
    m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    m.cpu_seconds = cpu_now() - c0;
    m.triangles = r.tri.num_real_triangles();
  }
#ifdef REBAY_HAVE_CGAL
  else {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    std::vector<K::Point_2> cp;
    cp.reserve(points.size());
    for (const Vec2& p : points) cp.emplace_back(p.x(), p.y());
    std::vector<Vec2>().swap(points);
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = cpu_now();
    CGAL::Delaunay_triangulation_2<K> dt(cp.begin(), cp.end());
    m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    m.cpu_seconds = cpu_now() - c1;
    m.triangles = static_cast<long>(dt.number_of_faces());
  }
#endif
  m.bytes_per_point = 1024.0 * static_cast<double>(peak_rss_kib() - base) / static_cast<double>(n);
  return m;
}

Measure in_child(const std::string& impl, const std::string& kind, long n) {
  int fds[2];
  if (pipe(fds) != 0) std::exit(1);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const Measure m = measure(impl, kind, n);
    if (write(fds[1], &m, sizeof m) != static_cast<ssize_t>(sizeof m)) _exit(1);
    _exit(0);
  }
  close(fds[1]);
  Measure m;
  if (read(fds[0], &m, sizeof m) != static_cast<ssize_t>(sizeof m)) m.seconds = m.cpu_seconds = NAN;
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int repeat = 3;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc && std::atoi(argv[i + 1]) > 0) {
      repeat = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: bench_delaunay [--quick] [--repeat K]  (K >= 1, default 3)\n");
      return 2;
    }
  }
  struct Case {
    const char* kind;
    long n;
  };
  std::vector<Case> cases = {{"uniform", 100000}, {"uniform", 1000000}, {"jittered-grid", 1000000}};
  if (!quick) cases.push_back({"uniform", 10000000});
  std::printf("minimum over %d alternating runs per tool; ratio = rebay cpu / CGAL cpu of the minima, med = median "
              "of the per-run ratios\n",
              repeat);
  std::printf("%-14s %9s %8s %8s %9s %9s %7s %7s %10s %10s %10s\n", "points", "N", "rebay s", "CGAL s",
              "rebay cpu", "CGAL cpu", "ratio", "med", "rebay B/pt", "CGAL B/pt", "triangles");
  // The best of k runs: minimum times, largest peak memory.
  auto keep_best = [](Measure& best, const Measure& m, bool first) {
    if (first) return void(best = m);
    best.seconds = std::min(best.seconds, m.seconds);
    best.cpu_seconds = std::min(best.cpu_seconds, m.cpu_seconds);
    best.bytes_per_point = std::max(best.bytes_per_point, m.bytes_per_point);
  };
  double t_1e6 = 0, t_1e7 = 0;
  for (const Case& c : cases) {
    Measure ours, peer{NAN, NAN, 0, NAN};
    std::vector<double> ratios;
    for (int k = 0; k < repeat; ++k) {
      const Measure a = in_child("rebay", c.kind, c.n);
      keep_best(ours, a, k == 0);
#ifdef REBAY_HAVE_CGAL
      const Measure b = in_child("cgal", c.kind, c.n);
      keep_best(peer, b, k == 0);
      ratios.push_back(a.cpu_seconds / b.cpu_seconds);
#endif
    }
    std::sort(ratios.begin(), ratios.end());
    const double median = ratios.empty() ? NAN : ratios[ratios.size() / 2];
    std::printf("%-14s %9ld %8.3f %8.3f %9.3f %9.3f %7.3f %7.3f %10.1f %10.1f %10ld\n", c.kind, c.n, ours.seconds,
                peer.seconds, ours.cpu_seconds, peer.cpu_seconds, ours.cpu_seconds / peer.cpu_seconds, median,
                ours.bytes_per_point, peer.bytes_per_point, ours.triangles);
    if (std::string(c.kind) == "uniform" && c.n == 1000000) t_1e6 = ours.cpu_seconds;
    if (std::string(c.kind) == "uniform" && c.n == 10000000) t_1e7 = ours.cpu_seconds;
  }
  if (t_1e7 > 0) std::printf("t(1e7) / t(1e6) = %.2f (rebay, minimum CPU times)\n", t_1e7 / t_1e6);
  return 0;
}
