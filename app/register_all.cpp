#include "commands.hpp"

namespace rebay::app {

void register_triangulate(CLI::App& app, Commands& commands);
void register_mesh(CLI::App& app, Commands& commands);

void register_all(CLI::App& app, Commands& commands) {
  register_triangulate(app, commands);
  register_mesh(app, commands);
}

}  // namespace rebay::app
