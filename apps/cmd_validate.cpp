#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "viabot/app/scenario_builder.hpp"

namespace viabot::cli {
namespace {

// Stops a run after its first step, recording nothing.
class FirstStepOnly final : public RunObserver {
 public:
  bool on_progress(double /*fraction*/) override { return false; }
};

}  // namespace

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
  sub->footer("\nThe checks `viabot run` makes before it starts, then the run's first step,\n"
              "recording nothing: a file that validates also runs its first step, and one\n"
              "that does not gets the same message. Give the run's --record-every or\n"
              "--no-trajectory too: the output-size limit counts the rows the run will write.");
  return {sub, [state] {
            io::LoadOptions load = state->limits.load_options();
            state->record.apply_to(load);
            const auto spec = io::load_scenario_file(state->scenario, load);
            // Building the simulation checks what only the models and the
            // automata know (a set too thin to be reached, for one).
            BuiltScenario built = build_scenario(spec);
            // Its first step, run and discarded, checks what only the run
            // knows: the sets the supervisors build at t = 0 around moving
            // points (an intercept's disk about the intruder's estimate, a
            // formation slot), which can reach beyond the coordinate range
            // although every number in the file is within it. Such a file
            // is refused here with the message `run` gives.
            FirstStepOnly first_step;
            run_in_scenario_file(state->scenario, [&] { return built.simulation.run(first_step); });
            print_warnings(spec);
            std::printf("viabot: %s is valid: %zu robot(s), %lld samples each\n", state->scenario.c_str(),
                        spec.robots.size(), static_cast<long long>(spec.samples_per_robot));
            return 0;
          }};
}

}  // namespace viabot::cli
