// What the peer benchmarks share: clocks (wall, process and thread CPU, waited-for children's CPU),
// the load average that goes into every table, a scratch directory for the peers' files, and the
// command line `[--quick] [--repeat N] [--tools a,b,c]`. Header-only: every .cpp in bench/ is its
// own executable.
#pragma once

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace rebay::bench {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

inline double to_seconds(const timespec& ts) {
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// CPU seconds of this process (all its threads).
inline double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return to_seconds(ts);
}

// CPU seconds of the calling thread.
inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return to_seconds(ts);
}

// User + system CPU seconds of the children this process has waited for (peer tools run by system()).
inline double children_cpu_seconds() {
  rusage r{};
  getrusage(RUSAGE_CHILDREN, &r);
  auto sec = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return sec(r.ru_utime) + sec(r.ru_stime);
}

// "1.23 0.98 0.75": the 1, 5 and 15 minute load averages, printed with every timing.
inline std::string loadavg() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// True if `command` runs with exit status 0 (e.g. "gmsh --version > /dev/null 2>&1").
inline bool command_works(const std::string& command) { return std::system(command.c_str()) == 0; }

// A fresh directory under /tmp for the peers' input and output files, removed with everything in it
// when the object goes (also when the benchmark fails with an exception).
class ScratchDirectory {
 public:
  explicit ScratchDirectory(const std::string& prefix) {
    std::string pattern = "/tmp/" + prefix + "-XXXXXX";
    REBAY_CHECK(mkdtemp(pattern.data()) != nullptr, "cannot create a temporary directory " << pattern);
    path_ = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// `[--quick] [--repeat N] [--tools a,b,c]`, the options of the peer benchmarks.
struct PeerBenchArgs {
  bool quick = false;
  int repeat = 1;
  std::string tools;
  bool wants(const std::string& name) const {
    return ("," + tools + ",").find("," + name + ",") != std::string::npos;
  }
};

// Parses argv over the defaults; on an unknown argument prints the usage and returns false.
inline bool parse_peer_bench_args(int argc, char** argv, PeerBenchArgs& args) {
  const std::string all_tools = args.tools;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--quick") {
      args.quick = true;
    } else if (arg == "--repeat" && i + 1 < argc) {
      args.repeat = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "--tools" && i + 1 < argc) {
      args.tools = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--quick] [--repeat N] [--tools %s]\n", argv[0], all_tools.c_str());
      return false;
    }
  }
  return true;
}

}  // namespace rebay::bench
