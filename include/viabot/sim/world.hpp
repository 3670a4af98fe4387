#pragma once
// The world the supervisor sees (Fig. 1): obstacles and scripted intruders.
//
// Obstacles (DESIGN point 7) are
//   - points c with a safety distance d: the safety region is the closed
//     disk ‖x − c‖ < d, as in the paper's Sec. 5;
//   - convex polygons P with a safety distance d: the region of points closer
//     than d to P (walls, boxes).
// A robot's position must stay out of every safety region; the clearance of
// a position x is dist(x, obstacle) − d (negative inside the region).
//
// An intruder is a moving point the robots never see directly: its true
// position follows a script (waypoints at a speed, looping or not, or timed
// samples interpolated linearly), and the supervisor only receives noisy
// estimates of it (see InterceptTask).
#include <string>
#include <vector>

#include "viabot/core/numeric.hpp"
#include "viabot/geometry/polytope.hpp"

namespace viabot {

struct DiskObstacle {
  Vector2 center = Vector2::Zero();
  double safety_distance = 0.0;  // [m] ≥ 0
};

struct ConvexObstacle {
  Polytope shape{2};             // bounded, non-empty convex polygon
  std::vector<Vector2> vertices; // its vertices, for drawing
  double safety_distance = 0.0;  // [m] ≥ 0
  /// Convenience: the convex hull of `points`.
  static ConvexObstacle from_points(const std::vector<Vector2>& points, double safety_distance);
};

/// Distance from x to a polygon obstacle's shape (0 inside), and the point of
/// the shape nearest to x.
double distance_to(const ConvexObstacle& o, const Vector2& x, Vector2* nearest = nullptr);

/// A scripted moving point.
class IntruderPath {
 public:
  /// Waypoints visited in order at a constant `speed` > 0; with `loop` the
  /// path closes back to the first waypoint and repeats, otherwise the
  /// intruder stops at the last one. At least one waypoint.
  static IntruderPath from_waypoints(std::vector<Vector2> waypoints, double speed, bool loop);
  /// Timed samples (t strictly increasing), interpolated linearly; held
  /// constant before the first and after the last sample.
  static IntruderPath from_samples(std::vector<double> times, std::vector<Vector2> points);

  Vector2 position(double t) const;
  /// An upper bound on its speed [m/s].
  double max_speed() const { return max_speed_; }
  const std::vector<Vector2>& points() const { return points_; }

 private:
  std::vector<double> times_;
  std::vector<Vector2> points_;
  double period_ = 0.0;  // > 0 for a looping path
  double max_speed_ = 0.0;
};

struct Intruder {
  std::string name;
  IntruderPath path;
};

struct World {
  std::vector<DiskObstacle> point_obstacles;
  std::vector<ConvexObstacle> polygon_obstacles;
  std::vector<Intruder> intruders;
  int intruder_index(const std::string& name) const;
  /// Throws InputError naming the first obstacle whose centre is not
  /// finite or lies beyond ±kMaxCoordinate, whose safety distance is not a
  /// finite number ≥ 0, or (a polygon) whose shape is not a bounded,
  /// non-empty planar set. The Simulation checks its world with it.
  void validate() const;
};

}  // namespace viabot
