#include "viabot/sim/obstacle_avoidance_task.hpp"

#include <cmath>

#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"

namespace viabot {

ObstacleAvoidanceTask::ObstacleAvoidanceTask(std::vector<DiskObstacle> points,
                                             std::vector<ConvexObstacle> polygons, double width)
    : points_(std::move(points)), polygons_(std::move(polygons)), width_(width) {
  if (!(width > 0) || !std::isfinite(width)) {
    throw InputError("obstacle avoidance: width must be a finite number > 0 m (got " + format_value(width) + ")");
  }
  for (const auto& p : points_) {
    if (!(p.safety_distance >= 0) || !std::isfinite(p.safety_distance)) {
      throw InputError("obstacle avoidance: safety distance must be a finite number >= 0 m (got " +
                       format_value(p.safety_distance) + ")");
    }
  }
}

void ObstacleAvoidanceTask::avoidance_rows(const Vector2& x, std::vector<Eigen::Vector3d>& rows) const {
  rows.clear();
  auto tangent_row = [&](const Vector2& nearest, double safety) {
    const Vector2 gap = nearest - x;
    const double distance = gap.norm();
    if (distance >= safety + width_) return;
    // At the obstacle itself there is no direction to face; the robot is
    // then inside the safety region anyway, so any tangent line excludes the
    // obstacle. Pick +x deterministically.
    const Vector2 n = distance > 0 ? Vector2(gap / distance) : Vector2(1.0, 0.0);
    rows.emplace_back(n.x(), n.y(), n.dot(nearest) - safety);
  };
  for (const auto& p : points_) tangent_row(p.center, p.safety_distance);
  for (const auto& o : polygons_) {
    Vector2 nearest;
    distance_to(o, x, &nearest);
    tangent_row(nearest, o.safety_distance);
  }
}

Polytope ObstacleAvoidanceTask::avoidance_set(const Vector2& x) const {
  std::vector<Eigen::Vector3d> rows;
  avoidance_rows(x, rows);
  return Polytope::from_halfplanes(rows);
}

TaskOutput ObstacleAvoidanceTask::update(const SupervisorView& view) {
  TaskOutput out;
  update_into(view, out);
  return out;
}

void ObstacleAvoidanceTask::update_into(const SupervisorView& view, TaskOutput& out) {
  const auto& me = view.robots()[static_cast<std::size_t>(view.self())];
  avoidance_rows(RobotModel::position(me.q), rows_);
  out.soft.assign_halfplanes({});
  out.hard.assign_halfplanes(rows_);
  out.profile.clear();  // the null profile p_oa = 0 of Sec. 5
  out.set_velocity = Vector2::Zero();
  out.label.clear();
}

}  // namespace viabot
