// Runs the rebay program in a shell and captures its exit code and output (stdout and stderr).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "test_scratch.hpp"

namespace rebay::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;
};

inline CommandResult run_rebay(const std::string& arguments) {
  const std::string command = std::string(REBAY_BINARY) + " " + arguments + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) result.output += buffer.data();
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// A fresh empty directory under the system's temporary directory.
inline std::filesystem::path fresh_directory(const std::string& name) { return scratch_directory(name); }

}  // namespace rebay::testing
