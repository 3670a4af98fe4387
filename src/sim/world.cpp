#include "viabot/sim/world.hpp"

#include <algorithm>
#include <cmath>

#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"

namespace viabot {

ConvexObstacle ConvexObstacle::from_points(const std::vector<Vector2>& points, double safety_distance) {
  if (!(safety_distance >= 0) || !std::isfinite(safety_distance)) {
    throw InputError("polygon obstacle: safety distance must be a finite number >= 0 m (got " +
                     format_value(safety_distance) + ")");
  }
  ConvexObstacle o;
  o.shape = Polytope::convex_hull(points);
  o.vertices = o.shape.vertices_2d();
  o.safety_distance = safety_distance;
  return o;
}

void World::validate() const {
  const auto check_safety = [](const std::string& who, double d) {
    if (!(d >= 0) || !std::isfinite(d)) {
      throw InputError(who + ": safety distance must be a finite number >= 0 m (got " + format_value(d) + ")");
    }
  };
  for (std::size_t i = 0; i < point_obstacles.size(); ++i) {
    const DiskObstacle& o = point_obstacles[i];
    const std::string who = "point obstacle " + std::to_string(i);
    if (!(o.center.cwiseAbs().maxCoeff() <= kMaxCoordinate)) {  // NaN fails too
      throw InputError(who + ": centre " + format_point(o.center.data(), 2) +
                       " must be finite, each coordinate within [-1e6, 1e6] m (kMaxCoordinate)");
    }
    check_safety(who, o.safety_distance);
  }
  for (std::size_t i = 0; i < polygon_obstacles.size(); ++i) {
    const ConvexObstacle& o = polygon_obstacles[i];
    const std::string who = "polygon obstacle " + std::to_string(i);
    if (o.shape.dim() != 2 || !o.shape.is_bounded() || o.shape.is_empty()) {
      throw InputError(who + ": its shape must be a bounded, non-empty polygon (ConvexObstacle::from_points)");
    }
    check_safety(who, o.safety_distance);
  }
}

double distance_to(const ConvexObstacle& o, const Vector2& x, Vector2* nearest) {
  // Nearest point of the polygon's boundary edges (or x itself inside).
  if (o.shape.max_violation(x) <= 0.0) {
    if (nearest) *nearest = x;
    return 0.0;
  }
  double best = std::numeric_limits<double>::infinity();
  Vector2 best_point = x;
  const std::size_t n = o.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2& a = o.vertices[i];
    const Vector2& b = o.vertices[(i + 1) % n];
    const Vector2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0 ? std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Vector2 p = a + s * ab;
    const double d = (x - p).norm();
    if (d < best) {
      best = d;
      best_point = p;
    }
  }
  if (nearest) *nearest = best_point;
  return best;
}

IntruderPath IntruderPath::from_waypoints(std::vector<Vector2> waypoints, double speed, bool loop) {
  if (waypoints.empty()) throw InputError("intruder path: at least one waypoint is required");
  if (!(speed > 0) || !std::isfinite(speed)) {
    throw InputError("intruder path: speed must be a finite number > 0 m/s (got " + format_value(speed) + ")");
  }
  IntruderPath path;
  if (loop && waypoints.size() > 1) waypoints.push_back(waypoints.front());
  double t = 0.0;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    if (i > 0) t += (waypoints[i] - waypoints[i - 1]).norm() / speed;
    path.times_.push_back(t);
  }
  path.points_ = std::move(waypoints);
  path.period_ = loop && t > 0 ? t : 0.0;
  path.max_speed_ = speed;
  return path;
}

IntruderPath IntruderPath::from_samples(std::vector<double> times, std::vector<Vector2> points) {
  if (times.empty() || times.size() != points.size()) {
    throw InputError("intruder trajectory: needs at least one sample, with one time per point");
  }
  IntruderPath path;
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1])) {
      throw InputError("intruder trajectory: sample times must increase strictly (sample " + std::to_string(i) +
                       " at t = " + format_value(times[i]) + ")");
    }
    path.max_speed_ = std::max(path.max_speed_, (points[i] - points[i - 1]).norm() / (times[i] - times[i - 1]));
  }
  path.times_ = std::move(times);
  path.points_ = std::move(points);
  return path;
}

Vector2 IntruderPath::position(double t) const {
  if (period_ > 0.0) t = times_.front() + std::fmod(std::max(0.0, t - times_.front()), period_);
  if (t <= times_.front()) return points_.front();
  if (t >= times_.back()) return points_.back();
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - times_.begin());
  const double s = (t - times_[i - 1]) / (times_[i] - times_[i - 1]);
  return points_[i - 1] + s * (points_[i] - points_[i - 1]);
}

int World::intruder_index(const std::string& name) const {
  for (std::size_t i = 0; i < intruders.size(); ++i) {
    if (intruders[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace viabot
