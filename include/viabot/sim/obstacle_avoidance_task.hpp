#pragma once
// Obstacle avoidance (Sec. 5, DESIGN point 7): a hard set C_oa with the null
// profile.
//
// Free space is not convex, so C_oa is built around the robot at each
// supervisor instant: for every obstacle whose clearance from the robot's
// position x is below `width` (dist(x, obstacle) < safety_distance + width),
// the half-plane tangent to its safety region and facing the robot,
//     point c:    n·y ≤ n·c − d,           n = (c − x)/‖c − x‖,
//     polygon P:  n·y ≤ n·p − d,           p = π(x, P), n = (p − x)/‖p − x‖,
// where d is the safety distance. Every point of the safety region violates
// its half-plane (P is convex), so C_oa excludes every safety region near the
// robot; it contains x whenever x is clear of them; it is unbounded; and far
// from every obstacle it is the whole plane. Being hard, it is enforced in
// both modes of the automaton, so no mode ever drives the robot into an
// obstacle's safety region.
#include <Eigen/Core>
#include <vector>

#include "viabot/sim/supervisor_task.hpp"

namespace viabot {

class ObstacleAvoidanceTask final : public SupervisorTask {
 public:
  /// safety_distance ≥ 0 [m]; width > 0 [m], the clearance at which an
  /// obstacle starts to count.
  ObstacleAvoidanceTask(std::vector<DiskObstacle> points, std::vector<ConvexObstacle> polygons, double width);

  std::string_view kind() const override { return "obstacle_avoidance"; }
  TaskOutput update(const SupervisorView& view) override;
  void update_into(const SupervisorView& view, TaskOutput& out) override;

  /// The half-planes for a robot at x (the same as update() computes).
  Polytope avoidance_set(const Vector2& x) const;

  const std::vector<DiskObstacle>& points() const { return points_; }
  const std::vector<ConvexObstacle>& polygons() const { return polygons_; }

 private:
  // The rows (n, n·p − d) for a robot at x, into `rows` (cleared first).
  void avoidance_rows(const Vector2& x, std::vector<Eigen::Vector3d>& rows) const;

  std::vector<DiskObstacle> points_;
  std::vector<ConvexObstacle> polygons_;
  double width_;
  std::vector<Eigen::Vector3d> rows_;  // update_into()'s scratch, kept between instants
};

}  // namespace viabot
