#include "viabot/sim/patrol_task.hpp"

#include <cmath>

#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"

namespace viabot {

PatrolTask::PatrolTask(PatrolRoute route) : route_(std::move(route)) {
  if (route_.waypoints.size() < 2) {
    throw InputError("patrol: a route needs at least 2 waypoints (got " + std::to_string(route_.waypoints.size()) +
                     ")");
  }
  for (std::size_t i = 0; i < route_.waypoints.size(); ++i) {
    if (!(route_.waypoints[i].cwiseAbs().maxCoeff() <= kMaxCoordinate)) {  // NaN fails too
      throw InputError("patrol: waypoint " + std::to_string(i) + " " + format_point(route_.waypoints[i].data(), 2) +
                       " must be finite, each coordinate within [-1e6, 1e6] m (kMaxCoordinate)");
    }
  }
  for (std::size_t i = 0; i < route_.waypoints.size(); ++i) {
    const std::size_t j = (i + 1) % route_.waypoints.size();
    if (!route_.closed && j == 0) break;
    if ((route_.waypoints[i] - route_.waypoints[j]).norm() == 0.0) {
      throw InputError("patrol: waypoints " + std::to_string(i) + " and " + std::to_string(j) +
                       " coincide; consecutive waypoints must differ");
    }
  }
  if (!(route_.width > 0) || !std::isfinite(route_.width)) {
    throw InputError("patrol: width must be a finite number > 0 m (got " + format_value(route_.width) + ")");
  }
  if (!(route_.speed > 0) || !std::isfinite(route_.speed)) {
    throw InputError("patrol: speed must be a finite number > 0 m/s (got " + format_value(route_.speed) + ")");
  }
  if (!(route_.heading_gain > 0) || !std::isfinite(route_.heading_gain)) {
    throw InputError("patrol: heading_gain must be a finite number > 0 1/s (got " +
                     format_value(route_.heading_gain) + ")");
  }
  if (route_.tolerance == 0.0) route_.tolerance = 0.25 * route_.width;
  if (!(route_.tolerance > 0) || !(route_.tolerance <= 0.5 * route_.width)) {
    throw InputError("patrol: tolerance must be > 0 and <= width/2 = " + format_value(0.5 * route_.width) +
                     " m (got " + format_value(route_.tolerance) + ")");
  }
}

int PatrolTask::leg_count() const {
  const int n = static_cast<int>(route_.waypoints.size());
  return route_.closed ? n : 2 * (n - 1);
}

int PatrolTask::leg_origin(int leg) const {
  const int n = static_cast<int>(route_.waypoints.size());
  leg %= leg_count();
  if (route_.closed) return leg;
  return leg < n - 1 ? leg : 2 * (n - 1) - leg;
}

int PatrolTask::leg_target(int leg) const {
  const int n = static_cast<int>(route_.waypoints.size());
  leg %= leg_count();
  if (route_.closed) return (leg + 1) % n;
  return leg < n - 1 ? leg + 1 : 2 * (n - 1) - leg - 1;
}

Polytope PatrolTask::corridor(int leg) const {
  Polytope out(2);
  corridor_into(leg, out);
  return out;
}

void PatrolTask::corridor_into(int leg, Polytope& out) const {
  const Vector2 a = route_.waypoints[static_cast<std::size_t>(leg_origin(leg))];
  const Vector2 b = route_.waypoints[static_cast<std::size_t>(leg_target(leg))];
  const double length = (b - a).norm();
  const Vector2 d = (b - a) / length;
  const Vector2 n(-d.y(), d.x());
  const double half = 0.5 * route_.width;
  const Eigen::Vector3d rows[] = {
      {n.x(), n.y(), n.dot(a) + half},
      {-n.x(), -n.y(), -n.dot(a) + half},
      {d.x(), d.y(), d.dot(a) + length + half},
      {-d.x(), -d.y(), -d.dot(a) + half},
  };
  out.assign_halfplanes(rows);
}

TaskOutput PatrolTask::update(const SupervisorView& view) {
  TaskOutput out;
  update_into(view, out);
  return out;
}

void PatrolTask::update_into(const SupervisorView& view, TaskOutput& out) {
  const RobotSnapshot& me = view.robots()[static_cast<std::size_t>(view.self())];
  const Vector2 x = RobotModel::position(me.q);
  const Vector2 goal = route_.waypoints[static_cast<std::size_t>(leg_target(leg_))];
  if ((x - goal).norm() <= route_.tolerance) {
    corridor_into(leg_ + 1, next_);
    // Sec. 4's rule: hand over only where q ∈ int C′ (C ∩ C′ ∋ q then too).
    if (next_.max_violation(x) < -scaled_tolerance(next_.scale())) {
      view.event("waypoint", std::to_string(leg_target(leg_)));
      leg_ = (leg_ + 1) % leg_count();
    }
  }
  corridor_into(leg_, out.soft);
  out.hard.assign_halfplanes({});
  const Vector2 target = route_.waypoints[static_cast<std::size_t>(leg_target(leg_))];
  out.profile.assign_go_to(target, route_.speed, route_.heading_gain, 2.0 * route_.tolerance);
  out.set_velocity.setZero();
  // A short label fits the string's own buffer: no allocation.
  out.label = "patrol[";
  out.label += std::to_string(leg_);
  out.label += ']';
}

}  // namespace viabot
