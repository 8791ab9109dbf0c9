#include "commands.hpp"

namespace rebay::app {

void register_triangulate(CLI::App& app, Commands& commands);
void register_mesh(CLI::App& app, Commands& commands);
void register_check(CLI::App& app, Commands& commands);
void register_fields(CLI::App& app, Commands& commands);
void register_solve(CLI::App& app, Commands& commands);
void register_run(CLI::App& app, Commands& commands);
void register_convert(CLI::App& app, Commands& commands);
void register_vdb(CLI::App& app, Commands& commands);

void register_all(CLI::App& app, Commands& commands) {
  register_triangulate(app, commands);
  register_mesh(app, commands);
  register_check(app, commands);
  register_fields(app, commands);
  register_solve(app, commands);
  register_run(app, commands);
  register_convert(app, commands);
  register_vdb(app, commands);
}

}  // namespace rebay::app
