#pragma once
// The viabot program's subcommands. Each lives in its own file and registers
// itself on the CLI11 app; main() runs the one the user chose and maps
// exceptions to the exit status (0 ok, 2 invalid input, 1 other failure).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "viabot/core/error.hpp"
#include "viabot/io/scenario.hpp"

namespace viabot::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> execute;
};

/// --max-samples and friends, shared by the commands that load scenarios.
struct LimitOptions {
  std::optional<std::int64_t> max_samples, max_robots, max_facets, max_output_bytes;
  void add_to(CLI::App& app);
  io::LoadOptions load_options() const;
};

/// --record-every and --no-trajectory: which trajectory rows a run writes.
/// `run` and `validate` share them, so that the output-size limit is
/// checked against the rows the run will write, the same in both.
struct RecordOptions {
  std::int64_t every = 1;
  bool none = false;
  void add_to(CLI::App& app);
  /// Into the loader's options (LoadOptions::record_every, trajectory).
  void apply_to(io::LoadOptions& load) const;
};

/// The names `viabot run` writes into its folder with these options (what
/// run_scenario() writes: run_scenario.hpp), for check_output_names().
/// Throws OutputError for an unknown format, as the run would.
std::vector<std::string> run_output_names(bool plot, bool html, const std::vector<std::string>& formats);

// An error of the computing layers inside the run ("robot 'r' at t = 2 s
// (supervisor): ...": a set built beyond the coordinate range, a profile
// that overflows) names the scenario file too, as the loader's errors do;
// it has no line, since it comes of the run, not of one line. Its type, and
// so the exit status, stay.
template <class Run>
auto run_in_scenario_file(const std::string& file, Run&& run) {
  try {
    return run();
  } catch (const GeometryError& e) {
    throw GeometryError(file + ": " + e.what());
  } catch (const ModelError& e) {
    throw ModelError(file + ": " + e.what());
  } catch (const BehaviorError& e) {
    throw BehaviorError(file + ": " + e.what());
  }
}

/// Prints the loader's warnings on stderr.
void print_warnings(const io::ScenarioSpec& spec);

Command add_run_command(CLI::App& app);
Command add_validate_command(CLI::App& app);
Command add_plot_command(CLI::App& app);
Command add_replay_command(CLI::App& app);
/// `sweep` needs argc/argv for MPI_Init under mpirun.
Command add_sweep_command(CLI::App& app, int* argc, char*** argv);

}  // namespace viabot::cli
