// viabot — run, validate and plot scenarios of mobile-robot behaviors built
// as hybrid automata (viable sets + velocity profiles).
//
// Exit status: 0 success; 2 invalid input (one message on stderr naming the
// file, the line and what is wrong); 1 any other failure (a full disk, an
// unwritable folder, an internal error).
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "viabot/core/error.hpp"

namespace {

constexpr const char* kDescription =
    "viabot runs mobile-robot behaviors as the two-state behavior automata of\n"
    "Goncalves & Sequeira, 'Modeling robot behaviors with hybrid automata': a\n"
    "behavior is a viable set C (a convex polygon) plus a velocity profile p.\n"
    "Inside C (mode viable, z0) a robot follows the admissible velocity nearest\n"
    "to p and never leaves C, not even between samples; outside (not_viable, z1)\n"
    "a stabilizing law brings it in. Behaviors compose: sets intersect, profiles\n"
    "add.\n\n"
    "Examples:\n"
    "  viabot run scenarios/paper/fig4_elliptic.yaml --out out/fig4 --plot\n"
    "  viabot validate my_scenario.yaml\n"
    "  viabot plot out/fig4\n\n"
    "Scenario keys are documented in docs/scenarios.md.";

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kDescription, "viabot"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show help for every command");
  const std::vector<viabot::cli::Command> commands = {
      viabot::cli::add_run_command(app),
      viabot::cli::add_validate_command(app),
      viabot::cli::add_plot_command(app),
      viabot::cli::add_replay_command(app),
      viabot::cli::add_sweep_command(app, &argc, &argv),
  };
  // CLI11 answers an unknown first word with "A subcommand is required",
  // which does not say what was wrong: name it and the allowed commands.
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string allowed;
    for (const auto& c : commands) {
      known = known || c.app->get_name() == argv[1];
      allowed += (allowed.empty() ? "" : ", ") + c.app->get_name();
    }
    if (!known) {
      std::cerr << "viabot: unknown command '" << argv[1] << "'; allowed: " << allowed
                << " (see viabot --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    for (const auto& c : commands) {
      if (c.app->parsed()) return c.execute();
    }
  } catch (const viabot::InputError& e) {
    std::cerr << "viabot: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "viabot: error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
