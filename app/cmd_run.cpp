// rebay run CASE_DIR [-o OUT_DIR] [--cycles N] [--regenerate] [--resume] [--set SECTION.KEY=VALUE] [--format F]
// the adaptive cycle: solve, estimate, adapt, transfer, write outputs (app/adaptive_run.hpp)
#include "adaptive_run.hpp"
#include "commands.hpp"

#include <memory>
#include <string>
#include <vector>

namespace rebay::app {

void register_run(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "Run a case's adaptive cycle: solve, estimate, adapt, transfer, write");
  sub->add_option("CASE_DIR", args->input, "case directory (with case.toml)")->required();
  sub->add_option("-o,--output", args->output, "output directory (default: the case's output.directory)");
  sub->add_option("--cycles", args->cycles, "number of adaptations (default: adaptation.cycles)")->check(CLI::Range(0, 100));
  sub->add_flag("--regenerate", args->regenerate,
                "mesh every cycle from scratch instead of adapting the current triangulation locally");
  sub->add_flag("--resume", args->resume, "continue the run in OUT_DIR from its last complete cycle");
  sub->add_option("--set", args->overrides, "override a key: SECTION.KEY=VALUE (TOML value), repeatable");
  auto formats = std::make_shared<std::vector<std::string>>();
  sub->add_option("--format", *formats,
                  "mesh formats written per cycle besides the VTU: su2, msh, msh-binary, msh22 "
                  "(default: the case's output.formats)");
  commands.add(sub, [args, formats] {
    if (!formats->empty()) {  // the same validation as the case key
      std::string list = "output.formats=[\"vtu\"";
      for (const std::string& f : *formats) list += ", \"" + f + "\"";
      args->overrides.push_back(list + "]");
    }
    return run_adaptive(*args);
  });
}

}  // namespace rebay::app
