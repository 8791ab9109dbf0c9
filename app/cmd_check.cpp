// rebay check CASE_DIR [--set SECTION.KEY=VALUE]...   validate a case, do nothing else
#include <cstdio>

#include "commands.hpp"
#include "config/case_config.hpp"
#include "flow_case.hpp"

namespace rebay::app {

namespace {

struct CheckArgs {
  std::string input;
  std::vector<std::string> overrides;
};

int run_check(const CheckArgs& args) {
  const CaseConfig config = load_case(args.input, args.overrides);
  if (config.flow.present) {
    require_flow_case(config);
    euler_options(config);  // the solver's own range checks
    boundary_conditions(config);
  }
  std::string sections;
  for (const std::string& s : known_sections())
    if (config.root.contains(s)) sections += (sections.empty() ? "" : ", ") + s;
  std::printf("%s: OK (case '%s'; sections: %s)\n", config.file.string().c_str(), config.name.c_str(),
              sections.c_str());
  return 0;
}

}  // namespace

void register_check(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* sub = app.add_subcommand("check", "Validate a case directory (case.toml and the files it names) and stop");
  sub->add_option("CASE_DIR", args->input, "case directory (with case.toml) or a .toml file")->required();
  sub->add_option("--set", args->overrides, "override a key: SECTION.KEY=VALUE (TOML value), repeatable");
  commands.add(sub, [args] { return run_check(*args); });
}

}  // namespace rebay::app
