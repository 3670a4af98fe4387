#include <cstdint>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "whole_number_option.hpp"
#include "viabot/io/html_replay.hpp"

namespace viabot::cli {

Command add_replay_command(CLI::App& app) {
  struct State {
    std::string dir, out, title;
    bool force = false, quiet = false;
    ReplayOptions options;
  };
  auto state = std::make_shared<State>();
  auto* sub = app.add_subcommand("replay", "Write an animated HTML replay (replay.html) of an output folder");
  sub->add_option("dir", state->dir, "An output folder of `viabot run`")->required();
  sub->add_option("--out,-o", state->out, "The file to write (default: DIR/replay.html)");
  sub->add_option("--title", state->title, "The page's title (default: the scenario's description)");
  sub->add_option("--max-points", state->options.max_points,
                  "Most trajectory samples embedded, all robots together (default 200000)")
      ->transform(whole_number(INT64_MIN, INT64_MAX))
      ->group("Limits");
  sub->add_option("--max-set-vertices", state->options.max_set_vertices,
                  "Most set vertices embedded, all snapshots together (default 200000)")
      ->transform(whole_number(INT64_MIN, INT64_MAX))
      ->group("Limits");
  sub->add_option("--max-events", state->options.max_events, "Most events embedded (default 20000)")
      ->transform(whole_number(INT64_MIN, INT64_MAX))
      ->group("Limits");
  sub->add_flag("--force", state->force,
                "Also for a folder that no viabot run made, and to replace an --out file that is not a viabot replay");
  sub->add_flag("--quiet,-q", state->quiet, "No closing line");
  sub->footer("\nOne self-contained HTML file (data, script and style inline; it loads nothing\n"
              "from anywhere): play, pause, scrub and speed; trails, headings and mode colours;\n"
              "sets in force at each time, obstacles, routes, the intruder; events on the\n"
              "timeline; zoom (wheel) and pan (drag). A longer run is thinned to the limits:\n"
              "every k-th sample of each robot and its last one, at their exact values.");
  return {sub, [state] {
            state->options.title = state->title;
            const auto written = replay_output_directory(state->dir, state->options, state->force, state->out);
            if (!state->quiet) std::printf("viabot: replay -> %s\n", written.string().c_str());
            return 0;
          }};
}

}  // namespace viabot::cli
