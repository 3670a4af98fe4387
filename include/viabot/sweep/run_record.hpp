#pragma once
// One run of a sweep: what it drew and what the simulator measured.
//
// Metrics over the run's robots (sim/simulation.hpp's RunStats):
//   viability_violations, hard_violations  Σ over robots
//   min_clearance        min over robots and obstacles of distance − safety
//                        distance [m]; absent without obstacles
//   time_to_enter        max over robots of the first entry into the soft set
//                        [s]; absent when some robot never entered
//   stuck_events         Σ of "stuck" events (the trivial trajectory, Sec. 4)
//   deadlock_events      Σ of "empty_set" events: the supervisor's soft set and
//                        the hard sets did not intersect, so no viable motion
//                        existed (DESIGN.md point 10)
//   min_robot_distance   min distance between two robots [m]; absent with one
//   collision            min_robot_distance < the smallest avoid_robots radius;
//                        absent when no robot uses avoid_robots
// A run is `completed` when its scenario was valid and ran to the end, and
// `failed` otherwise, with the loader's or builder's message.
//
// A record serializes to one line of JSON followed by a tab and its FNV-1a
// checksum (the sweep's append-only log). Doubles are written in the
// shortest form that reads back bit for bit, so a record parsed from the log
// equals the record computed.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "viabot/sweep/sweep_spec.hpp"

namespace viabot::sweep {

struct RunRecord {
  std::int64_t index = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> values;  ///< drawn parameters, as in draw_parameters()
  bool completed = false;
  std::string message;              ///< why it failed; empty for a completed run
  std::int64_t viability_violations = 0;
  std::int64_t hard_violations = 0;
  std::optional<double> min_clearance;
  std::optional<double> time_to_enter;
  std::int64_t stuck_events = 0;
  std::int64_t deadlock_events = 0;
  std::optional<double> min_robot_distance;
  std::optional<bool> collision;

  bool operator==(const RunRecord&) const = default;
};

/// Builds and runs run k (without outputs). Never throws for a bad draw: an
/// invalid scenario is a failed record.
RunRecord evaluate_run(const SweepSpec& spec, std::int64_t run);

/// The log line (ending in '\n').
std::string to_log_line(const RunRecord& record);
/// Parses a line written by to_log_line() (with or without '\n'); nullopt
/// for a torn or corrupt line (wrong checksum, bad JSON, missing field).
std::optional<RunRecord> from_log_line(std::string_view line);

}  // namespace viabot::sweep
