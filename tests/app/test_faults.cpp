// Determinism across thread counts and faults (issue 8): the same case gives byte-identical VTU
// files with 1 and 3 solver threads; a SIGKILL in the middle of an adaptive run leaves every file
// under a final name complete and readable (only hidden temporaries may remain), and the run then
// resumes from its last complete cycle.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run_command.hpp"
#include "vtk/vtu_reader.hpp"

namespace rebay {
namespace {

namespace fs = std::filesystem;
const fs::path kWedge = fs::path(REBAY_SOURCE_DIR) / "cases/wedge";

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// history.csv without its timing columns (*_seconds, time): what must not depend on the threads.
std::string history_without_timings(const fs::path& p) {
  std::ifstream in(p);
  std::string line, out;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string cell;
    std::size_t k = 0;
    while (std::getline(cells, cell, ',')) {
      if (keep.size() <= k) keep.push_back(cell.find("seconds") == std::string::npos && cell != "time");
      if (keep[k]) out += cell + ",";
      ++k;
    }
    out += "\n";
  }
  return out;
}

TEST(Determinism, SameBytesWithOneAndThreeThreads) {
  const std::string common = " --cycles 1 --set solver.iterations=60 --set adaptation.complexity=[1500]"
                             " --set output.previews=false";
  fs::path dirs[2];
  for (int k = 0; k < 2; ++k) {
    dirs[k] = testing::fresh_directory("threads_" + std::to_string(k));
    const auto r = testing::run_rebay("run " + kWedge.string() + " -o " + dirs[k].string() + common +
                                      " --set solver.threads=" + (k == 0 ? "1" : "3"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  for (const char* file : {"cycle_000.vtu", "cycle_001.vtu"}) {
    const std::string a = bytes_of(dirs[0] / file), b = bytes_of(dirs[1] / file);
    EXPECT_GT(a.size(), 10000u) << file;
    EXPECT_TRUE(a == b) << file << " differs between 1 and 3 threads";
  }
  EXPECT_EQ(history_without_timings(dirs[0] / "history.csv"), history_without_timings(dirs[1] / "history.csv"));
}

// Starts `rebay run`, waits until cycle_001.vtu exists, lets it run `delay` seconds more, SIGKILLs it.
// Returns the shell's report "exit=N" (137 when killed, 0 if it finished first).
int run_and_kill(const std::string& run_args, const fs::path& dir, double delay) {
  const std::string script = "sh -c '" + std::string(REBAY_BINARY) + " " + run_args + " > /dev/null 2>&1 & pid=$!; " +
                             "while [ ! -e " + (dir / "cycle_001.vtu").string() + " ] && kill -0 $pid 2>/dev/null; " +
                             "do sleep 0.05; done; sleep " + std::to_string(delay) + "; kill -KILL $pid 2>/dev/null; " +
                             "wait $pid; echo exit=$?'";
  FILE* pipe = popen(script.c_str(), "r");
  if (!pipe) return -1;
  std::string output;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  pclose(pipe);
  const std::size_t at = output.find("exit=");
  return at == std::string::npos ? -1 : std::stoi(output.substr(at + 5));
}

TEST(Faults, SigkillMidRunLeavesOnlyCompleteFilesAndResumes) {
  const fs::path dir = testing::fresh_directory("sigkill_wedge");
  const std::string run = "run " + kWedge.string() + " -o " + dir.string() +
                          " --cycles 4 --set solver.iterations=80 --set adaptation.complexity=[1500,2500,3500,4500]";
  const int code = run_and_kill(run, dir, 0.7);
  EXPECT_TRUE(code == 137 || code == 0) << code;
  // Every file under a final name is complete: the cycle VTUs read with their arrays, the PVD and
  // history.csv list only cycles whose VTU exists. Temporaries are hidden (".name.tmpXXXX.ext").
  int cycles = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name[0] == '.') {
      EXPECT_NE(name.find(".tmp"), std::string::npos) << name;
      continue;
    }
    if (name.rfind("cycle_", 0) == 0 && e.path().extension() == ".vtu") {
      ++cycles;
      const VtuMesh m = read_vtu(e.path());
      EXPECT_GT(m.mesh2.num_triangles(), 100) << name;
      EXPECT_NE(m.fields.find_point_field("density"), nullptr) << name;
    }
  }
  EXPECT_GE(cycles, 2);  // cycle_000 and cycle_001 were complete before the kill
  if (fs::exists(dir / "history.csv")) {
    std::ifstream in(dir / "history.csv");
    std::string line;
    std::getline(in, line);
    const auto columns = std::count(line.begin(), line.end(), ',');
    int rows = 0;
    while (std::getline(in, line)) {
      EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << "a partial row: " << line;
      ++rows;
    }
    EXPECT_LE(rows, cycles);
  }
  if (fs::exists(dir / "wedge.pvd")) {
    const std::string pvd = bytes_of(dir / "wedge.pvd");
    EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos) << pvd;
    for (std::size_t at = pvd.find("file=\""); at != std::string::npos; at = pvd.find("file=\"", at + 1)) {
      const std::string file = pvd.substr(at + 6, pvd.find('"', at + 6) - at - 6);
      EXPECT_TRUE(fs::exists(dir / file)) << file;
    }
  }
  // The killed run resumes from its last complete cycle and finishes.
  const auto resumed = testing::run_rebay(run + " --resume");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming from cycle_00"), std::string::npos) << resumed.output;
  EXPECT_TRUE(fs::exists(dir / "cycle_004.vtu")) << resumed.output;
  EXPECT_EQ(read_vtu(dir / "cycle_004.vtu").fields.find_point_field("density") != nullptr, true);
}

}  // namespace
}  // namespace rebay
