// kanegen command line. Each subcommand lives in its own file (cmd_*.cpp).
#include <functional>
#include <iostream>

#include "cli_common.hpp"

int main(int argc, char** argv) {
  CLI::App app{"kanegen: Kane's equations (b y' = f) for trees of rigid bodies and flexible beams"};
  app.set_version_flag("--version", std::string("kanegen ") + KANEGEN_VERSION);
  app.require_subcommand(1);
  std::function<int()> run;
  kanegen::cli::add_check(app, run);
  kanegen::cli::add_modes(app, run);
  kanegen::cli::add_eval(app, run);
  kanegen::cli::add_simulate(app, run);
  kanegen::cli::add_plot(app, run);
  kanegen::cli::add_study(app, run);
  kanegen::cli::add_generate(app, run);
  kanegen::cli::add_linearize(app, run);
  kanegen::cli::add_campbell(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    // CLI11 returns 0 for --help/--version; any real usage error is bad input.
    return rc == 0 ? 0 : kanegen::cli::kExitBadInput;
  }
  return kanegen::cli::guarded(run);
}
