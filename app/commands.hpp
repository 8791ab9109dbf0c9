// The registry of subcommands: each app/cmd_<name>.cpp defines register_<name>(), which adds its
// CLI11 subcommand and stores the function to run when that subcommand is chosen.
#pragma once

#include <functional>
#include <vector>

#include <CLI/CLI.hpp>

namespace rebay::app {

struct Commands {
  std::vector<std::pair<CLI::App*, std::function<int()>>> entries;
  void add(CLI::App* sub, std::function<int()> run) { entries.emplace_back(sub, std::move(run)); }
  int run() const {
    for (const auto& [sub, fn] : entries)
      if (sub->parsed()) return fn();
    return 1;
  }
};

void register_all(CLI::App& app, Commands& commands);

}  // namespace rebay::app
