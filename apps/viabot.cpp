// viabot — run, validate and plot scenarios of mobile-robot behaviors built
// as hybrid automata (viable sets + velocity profiles).
//
// Exit status: 0 success; 2 invalid input (one message on stderr naming the
// file, the line and what is wrong); 1 any other failure (a full disk, an
// unwritable folder, an internal error).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "viabot/app/run_scenario.hpp"
#include "viabot/io/output_error.hpp"
#include "viabot/io/plot.hpp"
#include "viabot/io/scenario.hpp"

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

struct LimitOptions {
  std::optional<std::int64_t> max_samples, max_robots, max_facets, max_output_bytes;
  void add_to(CLI::App& app) {
    app.add_option("--max-samples", max_samples,
                   "Largest robots x samples a run may have (default 5e7); raise it for bigger runs")
        ->group("Limits");
    app.add_option("--max-robots", max_robots, "Largest number of robots (default 10000)")->group("Limits");
    app.add_option("--max-facets", max_facets, "Largest number of facets of one set (default 4096)")->group("Limits");
    app.add_option("--max-output-bytes", max_output_bytes, "Largest estimated output size (default 1e10 bytes)")
        ->group("Limits");
  }
  viabot::io::LoadOptions load_options() const {
    viabot::io::LoadOptions o;
    o.max_samples = max_samples;
    o.max_robots = max_robots;
    o.max_facets = max_facets;
    o.max_output_bytes = max_output_bytes;
    return o;
  }
};

void print_warnings(const viabot::io::ScenarioSpec& spec) {
  for (const auto& w : spec.warnings) std::cerr << "viabot: " << w.to_string() << "\n";
}

int run_command(const std::string& scenario, const std::string& out, bool plot, bool force, bool quiet,
                const LimitOptions& limits) {
  const auto spec = viabot::io::load_scenario_file(scenario, limits.load_options());
  print_warnings(spec);
  ProgressBar bar(!quiet);
  viabot::RunRequest request;
  request.out = out;
  request.plot = plot;
  request.force = force;
  request.progress = [&bar](double f) { bar.update(f); };
  const auto result = viabot::run_scenario(spec, request);
  if (!quiet) {
    std::int64_t violations = result.summary.value("viability_violations", std::int64_t{0});
    std::printf("viabot: %s: %lld steps, %d robot(s), %lld viability violations -> %s\n", scenario.c_str(),
                static_cast<long long>(result.stats.steps), static_cast<int>(result.stats.robots.size()),
                static_cast<long long>(violations), out.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kDescription, "viabot"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show help for every command");

  std::string scenario, out, dir;
  bool plot = false, force = false, quiet = false;
  LimitOptions limits;

  auto* run = app.add_subcommand("run", "Run a scenario and write its outputs to a folder");
  run->add_option("scenario", scenario, "Scenario file (YAML, see docs/scenarios.md)")->required();
  run->add_option("--out,-o", out, "Output folder: trajectory.csv, events.csv, sets.json, then summary.json last")
      ->required();
  run->add_flag("--plot", plot, "Also draw plot.png and plot.svg");
  run->add_flag("--force", force,
                "Write into a non-empty folder that no viabot run made (its files of the same names are replaced)");
  run->add_flag("--quiet,-q", quiet, "No progress bar and no closing line");
  limits.add_to(*run);
  run->footer(
      "\nOutputs (SI units): trajectory.csv has one row per robot per sample,\n"
      "t,robot,x,y,theta,v,w,mode,behavior, where (v, w) is the input held until the\n"
      "next sample and mode is viable (z0) or not_viable (z1). events.csv lists mode\n"
      "switches with their located crossing times, stuck robots and supervisor\n"
      "events. summary.json holds the run's counters and is written last: a folder\n"
      "without it is not a complete run.");

  auto* validate = app.add_subcommand("validate", "Check a scenario file without running it");
  validate->add_option("scenario", scenario, "Scenario file (YAML)")->required();
  limits.add_to(*validate);

  auto* replot = app.add_subcommand("plot", "Draw plot.png and plot.svg again from an output folder");
  replot->add_option("dir", dir, "An output folder of `viabot run`")->required();
  replot->add_flag("--force", force, "Also for a folder that no viabot run made");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    if (*run) return run_command(scenario, out, plot, force, quiet, limits);
    if (*validate) {
      const auto spec = viabot::io::load_scenario_file(scenario, limits.load_options());
      // Building the simulation checks what only the models and the automata
      // know (sets too thin to be reached, for one).
      (void)viabot::build_scenario(spec);
      print_warnings(spec);
      std::printf("viabot: %s is valid: %zu robot(s), %lld samples each\n", scenario.c_str(), spec.robots.size(),
                  static_cast<long long>(spec.samples_per_robot));
      return 0;
    }
    if (*replot) {
      viabot::plot_output_directory(dir, {}, force);
      return 0;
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
