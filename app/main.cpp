// build/rebay: one program with subcommands. Each subcommand lives in its own file (app/cmd_*.cpp)
// and registers itself through app/commands.hpp.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"rebay: adaptive Delaunay meshing after Rebay (1993), with a 2D Euler solver"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "rebay 0.1.0");
  rebay::app::Commands commands;
  rebay::app::register_all(app, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return commands.run();
  } catch (const rebay::Error& e) {
    std::fprintf(stderr, "rebay: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rebay: internal error: %s\n", e.what());
    return 2;
  }
}
