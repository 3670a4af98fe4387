#include "viabot/sim/avoid_robots_task.hpp"

#include <cmath>

#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"

namespace viabot {

AvoidRobotsTask::AvoidRobotsTask(double radius, double range) : radius_(radius), range_(range) {
  if (!(radius > 0) || !std::isfinite(radius)) {
    throw InputError("avoid_robots: radius must be a finite number > 0 m (got " + format_value(radius) + ")");
  }
  if (!(range > 2 * radius) || !std::isfinite(range)) {
    throw InputError("avoid_robots: range must be a finite number > 2·radius = " + format_value(2 * radius) +
                     " m (got " + format_value(range) + ")");
  }
}

TaskOutput AvoidRobotsTask::update(const SupervisorView& view) {
  const auto robots = view.robots();
  const auto self = static_cast<std::size_t>(view.self());
  const Vector2 x = RobotModel::position(robots[self].q);
  std::vector<Eigen::Vector3d> rows;
  for (std::size_t j = 0; j < robots.size(); ++j) {
    if (j == self) continue;
    const Vector2 gap = RobotModel::position(robots[j].q) - x;
    const double d = gap.norm();
    if (d >= range_) continue;
    // Coincident robots have no separating direction; split along +x by
    // index so that the two rows are mirror images.
    const Vector2 n = d > 0 ? Vector2(gap / d) : Vector2(j > self ? 1.0 : -1.0, 0.0);
    rows.emplace_back(n.x(), n.y(), n.dot(x) + 0.5 * (d - 2.0 * radius_));
  }
  TaskOutput out;
  out.hard = Polytope::from_halfplanes(rows);
  return out;
}

}  // namespace viabot
