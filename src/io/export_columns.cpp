#include "export_columns.hpp"

#include <cmath>
#include <unordered_map>

#include "viabot/io/output_error.hpp"

namespace viabot::export_detail {
namespace {

void finite_or_throw(double value, const char* file, const char* what, std::size_t index, const char* field) {
  if (std::isfinite(value)) return;
  throw NonFiniteValueError(std::string(file) + ": " + what + " " + std::to_string(index + 1) + ": field '" +
                            field + "' is " + (std::isnan(value) ? "NaN" : "infinite") +
                            "; output files hold finite numbers only");
}

}  // namespace

std::vector<RobotColumns> robot_columns(std::span<const TrajectoryRow> rows, const char* file) {
  std::vector<RobotColumns> robots;
  std::unordered_map<std::string, std::size_t> robot_index;
  std::vector<std::unordered_map<std::string, int>> behavior_index;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TrajectoryRow& r = rows[i];
    const std::pair<const char*, double> fields[] = {{"t", r.t},         {"x", r.x}, {"y", r.y},
                                                     {"theta", r.theta}, {"v", r.v}, {"w", r.w}};
    for (const auto& [name, value] : fields) finite_or_throw(value, file, "trajectory row", i, name);
    const auto [it, fresh] = robot_index.try_emplace(r.robot, robots.size());
    if (fresh) {
      robots.emplace_back().name = r.robot;
      behavior_index.emplace_back();
    }
    RobotColumns& c = robots[it->second];
    c.t.push_back(r.t);
    c.x.push_back(r.x);
    c.y.push_back(r.y);
    c.theta.push_back(r.theta);
    c.v.push_back(r.v);
    c.w.push_back(r.w);
    c.mode.push_back(r.mode);
    auto& names = behavior_index[it->second];
    const auto [b, new_behavior] = names.try_emplace(r.behavior, static_cast<int>(c.behavior_names.size()));
    if (new_behavior) c.behavior_names.push_back(r.behavior);
    c.behavior.push_back(b->second);
  }
  return robots;
}

void check_events_finite(std::span<const EventRow> events, const char* file) {
  for (std::size_t i = 0; i < events.size(); ++i) finite_or_throw(events[i].t, file, "event", i, "t");
}

}  // namespace viabot::export_detail
