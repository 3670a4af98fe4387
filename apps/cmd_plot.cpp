#include <memory>

#include "commands.hpp"
#include "viabot/io/plot.hpp"

namespace viabot::cli {

Command add_plot_command(CLI::App& app) {
  struct State {
    std::string dir;
    bool force = false;
  };
  auto state = std::make_shared<State>();
  auto* sub = app.add_subcommand("plot", "Draw plot.png and plot.svg again from an output folder");
  sub->add_option("dir", state->dir, "An output folder of `viabot run`")->required();
  sub->add_flag("--force", state->force,
                "Also for a folder that no viabot run made, and to replace a plot.png or plot.svg viabot did not write");
  sub->footer("\nReads trajectory.csv, events.csv, sets.json (and scene.json, if present, in\n"
              "place of the scene stored in sets.json) and writes plot.png and plot.svg.");
  return {sub, [state] {
            plot_output_directory(state->dir, {}, state->force);
            return 0;
          }};
}

}  // namespace viabot::cli
