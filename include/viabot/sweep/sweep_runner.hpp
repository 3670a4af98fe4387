#pragma once
// `viabot sweep`: runs a sweep into a folder, resumably, on threads, shards
// or MPI ranks, with the same bytes whichever way it was run.
//
// The folder (docs/sweeps.md):
//   .viabot-run     the output marker (io/output_writer.hpp): a sweep's, listing
//                   the files above, so that no run takes the folder for its own
//   sweep.yaml      copy of the sweep file;  scenario.yaml  copy of the scenario
//   runs.log        append-only: a header line, then one record per finished
//                   run (run_record.hpp), each written with one write(); a
//                   killed process loses none of them (they are in the page
//                   cache), and fdatasync() makes them survive a power cut
//                   too: at most kSyncInterval after the write, and at the end
//   runs.csv        the records in index order (sweep_summary.hpp)
//   hist_*.png      histogram and CDF of each metric
//   summary.json    aggregates; last, and only once every run of the shard is done
//
// Guarantees:
//  - Run k's record depends only on (sweep, scenario, k) (sweep_spec.hpp), and
//    runs.csv and summary.json only on the set of records. Hence any thread
//    count, any sharding merged, any number of MPI ranks give byte-identical
//    runs.csv and summary.json.
//  - Resume: rerunning into a folder whose runs.log belongs to the same sweep
//    and shard reuses every complete record and runs only the others. A torn
//    last line (a kill during a write) fails its checksum and is cut off. A
//    folder of another sweep, or of a run, is refused (OutputError) unless
//    `force`. Only files the marker lists are deleted: a resume keeps
//    runs.log and a user's files.
//  - Shard i of n holds the runs k with k mod n = i.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "viabot/app/run_scenario.hpp"
#include "viabot/sweep/sweep_summary.hpp"

namespace viabot::sweep {

struct SweepOptions {
  int threads = 1;          ///< ≥ 1; worker threads of this process
  ShardInfo shard;          ///< 0 ≤ index < count
  bool force = false;       ///< start over in a folder that is not this sweep's
  /// Stop after this many newly executed runs (< 0: no limit), leaving the
  /// sweep unfinished as an interruption would; for tests and batch limits.
  std::int64_t max_new_runs = -1;
  /// Called after each finished run with (runs done in the shard, its size).
  std::function<void(std::int64_t, std::int64_t)> progress;
  /// Throws InputError naming the bad option.
  void validate() const;
};

struct SweepResult {
  std::int64_t runs_in_shard = 0;
  std::int64_t runs_reused = 0;    ///< found complete in runs.log
  std::int64_t runs_executed = 0;  ///< run by this call
  bool complete = false;           ///< every run of the shard is done; summary written
  nlohmann::json summary;          ///< summary.json's content when complete
};

/// A sweep folder being filled: resume state, the log, the final files.
class SweepFolder {
 public:
  /// Opens or creates the folder (see the guarantees above).
  static SweepFolder open(const SweepSpec& spec, const std::filesystem::path& dir, const ShardInfo& shard, bool force);
  SweepFolder(SweepFolder&&) noexcept;
  SweepFolder& operator=(SweepFolder&&) noexcept;
  ~SweepFolder();

  /// The shard's run indices that have no record yet, ascending.
  std::vector<std::int64_t> pending() const;
  std::int64_t shard_size() const;
  std::int64_t done() const;
  std::int64_t reused() const;
  /// Appends the record (not thread-safe: callers serialize). It is durable
  /// once sync() has returned.
  void record(RunRecord record);
  /// fdatasync() of the log; thread-safe, and may run while another thread
  /// appends.
  void sync() const;
  /// sync() if none has started for kSyncInterval and no other thread is in
  /// one; else returns at once. A group commit: with runs of a millisecond,
  /// a sync per run would make the disk, not the CPU, set the pace (one
  /// thread waited on 10⁴ fdatasyncs per 10⁴ runs). A power cut then costs
  /// at most kSyncInterval of runs, which a resume does again.
  void sync_if_due() const;
  static constexpr double kSyncInterval = 0.2;  // [s]
  /// Syncs the log; then, when every run is done, writes runs.csv, the
  /// plots, summary.json (last) and returns the summary; otherwise returns
  /// nullopt and writes nothing more.
  std::optional<nlohmann::json> finish();

 private:
  struct State;
  explicit SweepFolder(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

/// Runs `pending` on `threads` threads (dynamic distribution: each thread
/// takes the next index when it is free) and hands each record to `sink`,
/// one call at a time; then calls `after` (if set) outside that lock, where
/// a slow fdatasync does not hold up the other threads. Rethrows the first
/// exception of either.
void execute_local(const SweepSpec& spec, std::span<const std::int64_t> pending, int threads,
                   const std::function<void(RunRecord)>& sink, const std::function<void()>& after = {});

/// The whole sweep in this process.
SweepResult run_sweep(const SweepSpec& spec, const std::filesystem::path& out, const SweepOptions& options);

/// Reads a sweep folder's spec (from its copies) and records.
struct SweepFolderContents {
  SweepSpec spec;
  ShardInfo shard;
  std::map<std::int64_t, RunRecord> records;
};
SweepFolderContents read_sweep_folder(const std::filesystem::path& dir);

/// Combines shard folders of one sweep into `out` (records of every run,
/// runs.csv, plots, summary.json), byte-identical in runs.csv and
/// summary.json to the unsharded sweep. Throws InputError if the folders are
/// of different sweeps or some run is missing.
nlohmann::json merge_sweeps(std::span<const std::filesystem::path> dirs, const std::filesystem::path& out, bool force);

/// Re-runs run k of the sweep in `dir` with full outputs (run_scenario.hpp).
RunResult replay_run(const std::filesystem::path& dir, std::int64_t run, const RunRequest& request);

}  // namespace viabot::sweep
