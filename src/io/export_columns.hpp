#pragma once
// The trajectory regrouped per robot, as the exports lay it out (private to
// the io layer; see export_json.hpp and export_mat.hpp).
#include <span>
#include <string>
#include <vector>

#include "viabot/io/records.hpp"

namespace viabot::export_detail {

struct RobotColumns {
  std::string name;
  std::vector<double> t, x, y, theta, v, w;
  std::vector<TrajectoryRow::Mode> mode;
  std::vector<int> behavior;                ///< index into behavior_names
  std::vector<std::string> behavior_names;  ///< in order of first use
};

/// One RobotColumns per robot, in the order of the robot's first row; each
/// holds that robot's rows in order. Throws NonFiniteValueError naming
/// `file`, the row and the field for a NaN or an infinity.
std::vector<RobotColumns> robot_columns(std::span<const TrajectoryRow> rows, const char* file);

/// Throws NonFiniteValueError naming `file` and the event for a non-finite t.
void check_events_finite(std::span<const EventRow> events, const char* file);

}  // namespace viabot::export_detail
