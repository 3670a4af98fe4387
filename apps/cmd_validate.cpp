#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "viabot/app/scenario_builder.hpp"

namespace viabot::cli {

Command add_validate_command(CLI::App& app) {
  struct State {
    std::string scenario;
    LimitOptions limits;
    RecordOptions record;
  };
  auto state = std::make_shared<State>();
  auto* sub = app.add_subcommand("validate", "Check a scenario file without running it");
  sub->add_option("scenario", state->scenario, "Scenario file (YAML)")->required();
  state->record.add_to(*sub);
  state->limits.add_to(*sub);
  sub->footer("\nThe same checks as `viabot run` makes before it starts: a file that validates\n"
              "also starts running, and one that does not gets the same message. Give the\n"
              "run's --record-every or --no-trajectory too: the output-size limit counts\n"
              "the rows the run will write.");
  return {sub, [state] {
            io::LoadOptions load = state->limits.load_options();
            state->record.apply_to(load);
            const auto spec = io::load_scenario_file(state->scenario, load);
            // Building the simulation checks what only the models and the
            // automata know (a set too thin to be reached, for one).
            (void)build_scenario(spec);
            print_warnings(spec);
            std::printf("viabot: %s is valid: %zu robot(s), %lld samples each\n", state->scenario.c_str(),
                        spec.robots.size(), static_cast<long long>(spec.samples_per_robot));
            return 0;
          }};
}

}  // namespace viabot::cli
