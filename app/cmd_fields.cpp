// rebay fields   list every size-field provider (built-in, estimators) with its keys
#include <cstdio>

#include "adapt/estimator_fields.hpp"
#include "commands.hpp"
#include "pipeline/mesh_case.hpp"

namespace rebay::app {

void register_fields(CLI::App& app, Commands& commands) {
  CLI::App* sub = app.add_subcommand("fields", "List the size-field providers and their keys");
  commands.add(sub, [] {
    SizeFieldRegistry registry = make_registry();
    register_estimators(registry, nullptr);
    std::fputs(registry.describe().c_str(), stdout);
    return 0;
  });
}

}  // namespace rebay::app
