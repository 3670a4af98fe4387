#pragma once
// A sweep's tables and aggregates, built from its run records in index order
// only, so that the bytes do not depend on which thread, shard or rank ran
// which run, nor on the order in which runs finished.
//
// Aggregates of a metric over the completed runs that have it (n values
// x₍₁₎ ≤ … ≤ x₍ₙ₎): mean = (Σ xᵢ in index order)/n, and the quantile q by
// linear interpolation between order statistics (Hyndman & Fan type 7):
// h = (n − 1)·q, Q(q) = x₍⌊h⌋₊₁₎ + (h − ⌊h⌋)·(x₍⌊h⌋₊₂₎ − x₍⌊h⌋₊₁₎).
//
// Outcome counts k of n runs come with the Wilson score interval at 95 %
// (z = 1.959963984540054):
//   centre = (p̂ + z²/2n)/(1 + z²/n),
//   half   = z/(1 + z²/n) · √(p̂(1 − p̂)/n + z²/4n²),   p̂ = k/n,
// which stays inside [0, 1] and is informative at k = 0 (unlike p̂ ± z·√(p̂(1−p̂)/n)).
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "viabot/sweep/run_record.hpp"

namespace viabot::sweep {

/// Wilson 95 % interval (lo, hi) for k successes in n > 0 trials.
std::pair<double, double> wilson_interval(std::int64_t k, std::int64_t n);

/// Type-7 quantile of sorted values (non-empty), q ∈ [0, 1].
double quantile(std::span<const double> sorted, double q);

/// runs.csv: header `index,seed,<parameter paths...>,status,viability_violations,
/// hard_violations,min_clearance,time_to_enter,stuck_events,deadlock_events,
/// min_robot_distance,collision,message`, one row per record (sorted by
/// index). A metric a run does not have is `n/a`; a failed run has `n/a`
/// for every metric and its message.
std::string runs_csv(const SweepSpec& spec, std::span<const RunRecord> records);

/// Which part of the sweep a folder holds (shard_count 1: all of it).
struct ShardInfo {
  std::int64_t index = 0;
  std::int64_t count = 1;
};

/// summary.json's content (without "completed").
nlohmann::json sweep_summary(const SweepSpec& spec, std::span<const RunRecord> records, const ShardInfo& shard);

/// The metrics aggregated and plotted: name and the value of a record.
struct MetricColumn {
  const char* name;
  std::optional<double> (*value)(const RunRecord&);
};
std::span<const MetricColumn> metric_columns();

}  // namespace viabot::sweep
