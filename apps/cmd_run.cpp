#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "whole_number_option.hpp"
#include "viabot/app/run_scenario.hpp"
#include "viabot/core/error.hpp"
#include "viabot/io/export_format.hpp"
#include "viabot/io/output_writer.hpp"

namespace viabot::cli {
namespace {

// A one-line progress bar with an ETA, on stderr, for runs longer than a
// second, and only when stderr is a terminal.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO) == 1) {}
  ~ProgressBar() {
    if (drawn_) std::fprintf(stderr, "\r%*s\r", 60, "");
  }
  void update(double fraction) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (elapsed < 1.0 || now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::fprintf(stderr, "\r[%.*s%*s] %3.0f%%  ETA %.0f s ", filled, "##############################",
                 kWidth - filled, "", 100.0 * fraction, eta);
    std::fflush(stderr);
    drawn_ = true;
  }

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_ = start_;
};

}  // namespace

std::vector<std::string> run_output_names(bool plot, bool html, const std::vector<std::string>& formats) {
  std::vector<std::string> names = {"trajectory.csv", "events.csv", "sets.json", "summary.json"};
  if (plot) names.insert(names.end(), {"plot.png", "plot.svg"});
  if (html) names.emplace_back("replay.html");
  for (const ExportFormat f : parse_export_formats(formats)) names.emplace_back(export_file_name(f));
  return names;
}

Command add_run_command(CLI::App& app) {
  struct State {
    std::string scenario, out;
    bool plot = false, force = false, quiet = false;
    bool html = false;
    int threads = 1;
    RecordOptions record;
    std::vector<std::string> formats;
    LimitOptions limits;
  };
  auto state = std::make_shared<State>();
  auto* run = app.add_subcommand("run", "Run a scenario and write its outputs to a folder");
  run->add_option("scenario", state->scenario, "Scenario file (YAML, see docs/scenarios.md)")->required();
  run->add_option("--out,-o", state->out,
                  "Output folder: trajectory.csv, events.csv, sets.json, then summary.json last")
      ->required();
  run->add_flag("--plot", state->plot, "Also draw plot.png and plot.svg");
  run->add_flag("--html", state->html, "Also write replay.html, an animated replay (see `viabot replay`)");
  run->add_flag("--force", state->force,
                "Write into a non-empty folder that viabot did not make, or start over in a sweep's (files of "
                "the names written are replaced, other files kept)");
  run->add_option("--format", state->formats,
                  "Also export the trace: mat (trajectory.mat, MATLAB/Octave) and/or json (trajectory.json); "
                  "repeat it or give a comma list. The CSV files are always written")
      ->type_name("FORMAT[,FORMAT]");
  run->add_option("--threads", state->threads, "Step the robots on up to this many threads, at least 64 robots each (output is identical)")
      ->transform(whole_number(1, 1024));
  state->record.add_to(*run);
  run->add_flag("--quiet,-q", state->quiet, "No progress bar and no closing line");
  state->limits.add_to(*run);
  run->footer(
      "\nOutputs (SI units): trajectory.csv has one row per robot per sample,\n"
      "t,robot,x,y,theta,v,w,mode,behavior, where (v, w) is the input held until the\n"
      "next sample and mode is viable (z0) or not_viable (z1). events.csv lists mode\n"
      "switches with their located crossing times, stuck robots and supervisor\n"
      "events. summary.json holds the run's counters and is written last: a folder\n"
      "without it is not a complete run.");
  return {run, [state] {
            io::LoadOptions load = state->limits.load_options();
            state->record.apply_to(load);
            auto spec = io::load_scenario_file(state->scenario, load);
            print_warnings(spec);
            ProgressBar bar(!state->quiet);
            RunRequest request;
            request.out = state->out;
            request.plot = state->plot;
            request.html = state->html;
            request.force = state->force;
            request.formats = state->formats;
            request.threads = state->threads;
            request.record_every = state->record.every;
            request.trajectory = !state->record.none;
            request.progress = [&bar](double f) { bar.update(f); };
            // A user's file in the way is refused now, not after the run.
            check_output_names(request.out, run_output_names(request.plot, request.html, request.formats),
                               request.force);
            // The spec is released once the run is built: a fleet's parsed
            // scenario would otherwise stay resident for the whole run.
            const auto result = run_in_scenario_file(state->scenario, [&] { return run_scenario(std::move(spec), request); });
            if (!state->quiet) {
              const auto violations = result.summary.value("viability_violations", std::int64_t{0});
              std::printf("viabot: %s: %lld steps, %d robot(s), %lld viability violations -> %s\n",
                          state->scenario.c_str(), static_cast<long long>(result.stats.steps),
                          static_cast<int>(result.stats.robots.size()), static_cast<long long>(violations),
                          state->out.c_str());
            }
            return 0;
          }};
}

}  // namespace viabot::cli
