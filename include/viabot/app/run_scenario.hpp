#pragma once
// `viabot run`: a scenario run end to end into an output folder, with the
// formats and the safety rules of output_writer.hpp. Written in this order:
// trajectory.csv, events.csv and sets.json (streamed during the run),
// plot.png and plot.svg (with `plot`), replay.html (with `html`), and last
// summary.json, which says the run completed. A run that fails or is stopped
// leaves no summary.json.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "viabot/app/scenario_builder.hpp"

namespace viabot {

struct RunRequest {
  std::filesystem::path out;
  bool force = false;  // write into a foreign non-empty folder
  bool plot = false;   // also plot.png and plot.svg
  bool html = false;   // also replay.html (io/html_replay.hpp), after the plot
  /// Extra exports (io/export_format.hpp): values of `--format`, each a name
  /// or a comma list ("mat", "json"), checked before the run starts (an
  /// unknown one throws OutputError). Written from the files just written,
  /// after the plot and before summary.json.
  std::vector<std::string> formats;
  /// Fleet execution (simulation.hpp, ExecutionOptions): robots stepped on
  /// `threads` threads (output bit-identical for any count); trajectory.csv
  /// rows at every `record_every`-th sample and the last; `trajectory` false
  /// writes no rows. The summary's counters are the same either way.
  int threads = 1;
  std::int64_t record_every = 1;
  bool trajectory = true;
  /// Called with the fraction done (0…1), for a progress bar; may be empty.
  std::function<void(double)> progress;
};

struct RunResult {
  RunStats stats;
  nlohmann::json summary;
};

RunResult run_scenario(const io::ScenarioSpec& spec, const RunRequest& request);
/// The same for a caller that has no further use for the spec: it is
/// released once the simulation is built, before the run, and with glibc
/// the heap's free pages are handed back to the system (malloc_trim). A
/// fleet's parsed scenario is several times the simulation's memory
/// (circle_10000: about 65 MB against 20 MB).
RunResult run_scenario(io::ScenarioSpec&& spec, const RunRequest& request);

/// summary.json's content (without "completed"): the scenario, the run's
/// size, and every counter of RunStats per robot and per intruder.
nlohmann::json summary_json(const io::ScenarioSpec& spec, const Simulation& sim, const RunStats& stats);

/// One robot's entry of summary.json's "robots" (and of the Python
/// RunResult.stats): its counters, with distances never measured as null
/// (JSON has no infinity) and time_to_goal / deadlock_events only for a
/// robot with a goal.
nlohmann::json robot_stats_json(const RobotStats& r);
/// One intruder's entry of summary.json's "intruders".
nlohmann::json intruder_stats_json(const IntruderStats& i);

}  // namespace viabot
