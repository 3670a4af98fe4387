#pragma once
// Robot avoidance (beyond the paper; the reciprocal split of ORCA): a hard
// set that keeps every pair of robots at least 2r apart, between samples too.
//
// At a supervisor instant, for a robot at x_i and each other robot at x_j
// within `range` (d = ‖x_j − x_i‖, n = (x_j − x_i)/d), the gap beyond the two
// safety disks is split evenly and robot i keeps to its half:
//     n·y ≤ n·x_i + (d − 2r)/2.
// Robot j's task writes the mirror row, from the same snapshot. While both
// hold, n·(y_j − y_i) ≥ 2r, so ‖y_j − y_i‖ ≥ 2r. The rows are hard, so the
// automaton keeps each robot inside them at every instant of the interval
// (sampled-data viability), and the pair cannot collide until the next
// instant, when the rows are rebuilt from the new positions. A pair that is
// already closer than 2r (a bad start) gets rows its robots may not cross
// further.
#include "viabot/sim/supervisor_task.hpp"

namespace viabot {

class AvoidRobotsTask final : public SupervisorTask {
 public:
  /// radius r > 0 [m], each robot's safety radius; range > 2r [m].
  AvoidRobotsTask(double radius, double range);

  std::string_view kind() const override { return "avoid_robots"; }
  TaskOutput update(const SupervisorView& view) override;

  double radius() const { return radius_; }
  double range() const { return range_; }

 private:
  double radius_;
  double range_;
};

}  // namespace viabot
