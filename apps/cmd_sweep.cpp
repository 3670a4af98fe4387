// `viabot sweep`: Monte-Carlo sweeps (docs/sweeps.md), with `merge` and
// `replay` subcommands. Under mpirun (when built with MPI) the runs spread
// over the ranks and rank 0 writes the folder.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "whole_number_option.hpp"
#include "viabot/io/output_writer.hpp"
#include "viabot/sweep/mpi_sweep.hpp"

namespace viabot::cli {
namespace {

// "runs done/total, rate, ETA" on one line of stderr, on a terminal only.
class SweepProgress {
 public:
  explicit SweepProgress(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO) == 1) {}
  ~SweepProgress() {
    if (shown_) std::fputs("\n", stderr);
  }
  void operator()(std::int64_t done, std::int64_t total) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    ++since_start_;
    if (done < total && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(since_start_) / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
    constexpr int kWidth = 32;
    const int filled = total > 0 ? static_cast<int>(kWidth * done / total) : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '=');
    bar.resize(kWidth, ' ');
    std::fprintf(stderr, "\r|%s| %lld/%lld runs  %.1f runs/s  ETA %02d:%02d ", bar.c_str(),
                 static_cast<long long>(done), static_cast<long long>(total), rate, static_cast<int>(eta) / 60,
                 static_cast<int>(eta) % 60);
    std::fflush(stderr);
    shown_ = true;
  }

 private:
  bool enabled_;
  bool shown_ = false;
  std::int64_t since_start_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace

Command add_sweep_command(CLI::App& app, int* argc, char*** argv) {
  struct State {
    std::string sweep, out, replay_dir, replay_out;
    std::vector<std::string> merge_dirs;
    std::string merge_out;
    int threads = 1;
    std::int64_t shard_index = 0, shard_count = 1, max_new_runs = -1, replay_run = -1;
    bool force = false, quiet = false, plot = true;
    LimitOptions limits;
    CLI::App *merge = nullptr, *replay = nullptr;
  };
  auto state = std::make_shared<State>();
  auto* sweep = app.add_subcommand("sweep", "Run a Monte-Carlo sweep of a scenario (docs/sweeps.md)");
  sweep->add_option("sweep", state->sweep, "Sweep file (YAML)");
  sweep->add_option("--out,-o", state->out, "Output folder: runs.log, runs.csv, hist_*.png, summary.json last");
  sweep->add_option("--threads,-j", state->threads, "Worker threads (default 1)")
      ->transform(whole_number(1, 1024));
  sweep->add_option("--shard-index", state->shard_index, "This shard: runs k with k mod shard-count = index")
      ->transform(whole_number(INT64_MIN, INT64_MAX));
  sweep->add_option("--shard-count", state->shard_count, "Number of shards (default 1)")
      ->transform(whole_number(INT64_MIN, INT64_MAX));
  sweep->add_option("--max-new-runs", state->max_new_runs,
                    "Stop after this many new runs, leaving the sweep to resume later")
      ->transform(whole_number(INT64_MIN, INT64_MAX));
  sweep->add_flag("--force", state->force, "Start over in a folder that holds something else");
  sweep->add_flag("--quiet,-q", state->quiet, "No progress bar and no closing line");
  state->limits.add_to(*sweep);
  sweep->footer(
      std::string(sweep::mpi_compiled() ? "\nThis build has MPI: yes.\n" : "\nThis build has MPI: no.\n") +
      "Rerunning into the same folder resumes: finished runs (runs.log) are kept.\n"
      "Under mpirun (when viabot was built with OpenMPI) the runs spread over the ranks:\n"
      "  mpirun -np 4 viabot sweep SWEEP.yaml --out DIR\n"
      "The outputs are byte-identical for any --threads, shards merged, or ranks.");

  state->merge = sweep->add_subcommand("merge", "Combine the shard folders of one sweep");
  state->merge->add_option("dirs", state->merge_dirs, "Shard folders")->required();
  state->merge->add_option("--out,-o", state->merge_out, "Merged folder")->required();
  state->merge->add_flag("--force", state->force, "Start over in a folder that holds something else");
  state->merge->add_flag("--quiet,-q", state->quiet, "No closing line");

  state->replay = sweep->add_subcommand("replay", "Re-run one run of a sweep with full outputs and plot");
  state->replay->add_option("dir", state->replay_dir, "Sweep folder")->required();
  state->replay->add_option("--run", state->replay_run, "Run index")
      ->transform(whole_number(INT64_MIN, INT64_MAX))
      ->required();
  state->replay->add_option("--out,-o", state->replay_out, "Run folder (as `viabot run --out`)")->required();
  state->replay->add_flag("--force", state->force, "Write into a non-empty folder that no viabot run made");
  state->replay->add_flag("--quiet,-q", state->quiet, "No closing line");

  return {sweep, [state, argc, argv] {
            if (state->merge->parsed()) {
              std::vector<std::filesystem::path> dirs(state->merge_dirs.begin(), state->merge_dirs.end());
              const auto summary = sweep::merge_sweeps(dirs, state->merge_out, state->force);
              if (!state->quiet) {
                std::printf("viabot: merged %zu folder(s), %lld runs -> %s\n", dirs.size(),
                            static_cast<long long>(summary.at("runs_in_folder").get<std::int64_t>()),
                            state->merge_out.c_str());
              }
              return 0;
            }
            if (state->replay->parsed()) {
              RunRequest request;
              request.out = state->replay_out;
              request.plot = true;
              request.force = state->force;
              check_output_names(request.out, run_output_names(request.plot, request.html, request.formats),
                                 request.force);
              const auto result = sweep::replay_run(state->replay_dir, state->replay_run, request);
              if (!state->quiet) {
                std::printf("viabot: replayed run %lld (%lld steps) -> %s\n",
                            static_cast<long long>(state->replay_run), static_cast<long long>(result.stats.steps),
                            state->replay_out.c_str());
              }
              return 0;
            }
            if (state->sweep.empty() || state->out.empty()) {
              throw InputError("sweep: give a sweep file and --out DIR (or use `sweep merge` / `sweep replay`)");
            }
            sweep::SweepOptions options;
            options.threads = state->threads;
            options.shard = {state->shard_index, state->shard_count};
            options.force = state->force;
            options.max_new_runs = state->max_new_runs;
            const bool use_mpi = sweep::mpi_compiled() && sweep::mpi_launched();
            std::optional<sweep::MpiSession> session;
            if (use_mpi) session.emplace(argc, argv);
            const bool coordinator = !session || session->rank() == 0;
            SweepProgress progress(coordinator && !state->quiet);
            options.progress = [&progress](std::int64_t done, std::int64_t total) { progress(done, total); };
            sweep::SweepResult result;
            try {
              const auto spec = sweep::load_sweep_file(state->sweep, state->limits.load_options());
              result = session ? sweep::run_sweep_mpi(*session, spec, state->out, options)
                               : sweep::run_sweep(spec, state->out, options);
            } catch (const std::exception&) {
              if (coordinator) throw;
              return 2;  // rank 0 reports the same error
            }
            if (!coordinator) return 0;
            if (!state->quiet) {
              std::printf("viabot: %s: %lld of %lld runs done (%lld reused, %lld run now)%s -> %s\n",
                          state->sweep.c_str(), static_cast<long long>(result.runs_reused + result.runs_executed),
                          static_cast<long long>(result.runs_in_shard), static_cast<long long>(result.runs_reused),
                          static_cast<long long>(result.runs_executed),
                          result.complete ? "" : ", unfinished: rerun to resume", state->out.c_str());
            }
            return 0;
          }};
}

}  // namespace viabot::cli
