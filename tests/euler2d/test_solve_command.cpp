// `rebay solve` on a solve that blows up: the command stops with a message naming the iteration and
// the point, exits non-zero, and leaves the earlier outputs in the output directory untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../app/run_command.hpp"

namespace rebay::euler2d {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(EulerSolveCommand, AFailingSolveNamesIterationAndPointAndExitsNonZero) {
  const std::filesystem::path dir = rebay::testing::fresh_directory("euler_solve_failure");
  // "Earlier outputs": files a previous run left; a failing solve must not overwrite them.
  { std::ofstream(dir / "solution.vtu") << "earlier solution\n"; }
  { std::ofstream(dir / "history.csv") << "earlier history\n"; }
  // Explicit Runge-Kutta at CFL 40 on the shipped wedge case: far above the stability limit.
  const std::string cases = std::string(REBAY_SOURCE_DIR) + "/cases/wedge";
  const rebay::testing::CommandResult r = rebay::testing::run_rebay("solve " + cases + " -o " + dir.string() +
                                                      " --set 'solver.time=\"explicit\"' --set solver.cfl=40");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("rebay: error:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("at iteration "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(x, y) = ("), std::string::npos) << r.output;
  EXPECT_TRUE(r.output.find("negative") != std::string::npos || r.output.find("NaN") != std::string::npos ||
              r.output.find("divergence") != std::string::npos)
      << r.output;
  EXPECT_EQ(read_text(dir / "solution.vtu"), "earlier solution\n");
  EXPECT_EQ(read_text(dir / "history.csv"), "earlier history\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "solution.png"));
  std::filesystem::remove_all(dir);
}

// The same case at a stable setting succeeds, so the failure above is the solver's, not the command
// line's.
TEST(EulerSolveCommand, TheSameCaseAtAStableSettingSucceeds) {
  const std::filesystem::path dir = rebay::testing::fresh_directory("euler_solve_ok");
  const std::string cases = std::string(REBAY_SOURCE_DIR) + "/cases/wedge";
  const rebay::testing::CommandResult r = rebay::testing::run_rebay("solve " + cases + " -o " + dir.string() +
                                                      " --set solver.iterations=20 --set output.previews=false");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "solution.vtu"));
  EXPECT_TRUE(std::filesystem::exists(dir / "history.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rebay::euler2d
