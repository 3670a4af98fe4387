#pragma once
// Robot avoidance (beyond the paper; the reciprocal split of ORCA): a hard
// set that keeps every pair of robots at least 2r apart, between samples too.
//
// At a supervisor instant, for a robot at x_i and each other robot at x_j
// within `range` (d = ‖x_j − x_i‖, n = (x_j − x_i)/d), the gap beyond the two
// safety disks is split evenly and robot i keeps to its half:
//     n·y ≤ n·x_i + (d − 2r)/2.
// Robot j's task writes the mirror row, from the same snapshot (every task
// of a supervisor instant reads the positions of that instant, never a
// position already advanced). While both hold, n·(y_j − y_i) ≥ 2r, so
// ‖y_j − y_i‖ ≥ 2r. The rows are hard, so the automaton keeps each robot
// inside them at every instant of the interval (sampled-data viability), and
// the pair cannot collide until the next instant, when the rows are rebuilt
// from the new positions. A pair that is already closer than 2r (a bad
// start) gets rows its robots may not cross further.
//
// Two things keep the cost linear in the number of robots:
//  - neighbours come from a NeighborGrid over the snapshot (set_grid; the
//    simulator builds it once per instant), else from a scan of all robots;
//  - a row whose slack (d − 2r)/2 exceeds the distance the robot can cover
//    before the next supervisor instant (bind(): v_max·period) cannot be
//    reached, so it is left out: it would not change the command. Far from
//    every other robot the set is the whole plane and unchanged, and the
//    automaton's set update is skipped.
// Robots farther apart than `range` are not constrained: the guarantee needs
// range ≥ 2r + (v_i + v_j)·period, which the simulator checks at the start
// of a run (a "warning" event when it does not hold).
//
// Symmetry breaking (the profile part). Position half-planes alone deadlock
// two robots heading straight at each other: each stops on its row with its
// heading into it. The task therefore also contributes a profile term, a
// turn to the right p = (0, 0, −ω_b) that composes with the robot's own
// profile by the sum of Eq. (16):
//     ω_b = pass_gain · max_j c_j · a_j,
// over the neighbours j ahead (a_j = (n·h − ½)/½ > 0 with h the heading: within
// 60° of it), c_j = min(1, (range − d)/(range − 2r)) their closeness. Every
// robot passes on the right, so a head-on pair swerves apart and a crowd
// turns into a roundabout. A second term breaks the symmetry of a front of
// robots that advance side by side (RVO2's Circle: the ring shrinks until
// neighbours touch, and then none may move): each robot has a fixed
// pseudo-random priority (a hash of its index), and it brakes,
//     p = −v_y·(cos θ, sin θ, 0),  v_y = yield_gain · max_j c_j,
// over the neighbours j of higher priority in its forward half-plane
// (n·h > 0). The front staggers instead of jamming. A third term makes a
// blocked robot slide along the row of its most blocking neighbour j* (the
// largest c_j²·a_j) to the right: with t = (n_y, −n_x) that row's right
// tangent and φ ∈ (0, π] the angle from t to the heading (counter-
// clockwise), it turns right at kSlideTurnGain·c²a·φ (when that exceeds ω_b)
// and adds the velocity slide_speed·c²a·t, so that a robot whose heading
// has turned along the row also has a reason to drive on. Without it, the
// goal's pull and the right turn settle at a heading that still points into
// the row, and the robot stays at rest. All three terms are heuristic
// (liveness), never safety: safety is the hard set alone. pass_gain =
// yield_gain = slide_speed = 0 gives the null profile. The defaults were
// chosen on RVO2's Circle with 100 robots (docs/fleet.md).
#include <vector>

#include "viabot/sim/neighbor_grid.hpp"
#include "viabot/sim/supervisor_task.hpp"

namespace viabot {

class AvoidRobotsTask final : public SupervisorTask {
 public:
  /// radius r > 0 [m], each robot's safety radius; range > 2r [m];
  /// pass_gain ≥ 0 [rad/s], the largest right turn asked for.
  /// yield_gain ≥ 0 [m/s], the largest braking asked for.
  /// slide_speed ≥ 0 [m/s], the largest slide along a blocking row.
  AvoidRobotsTask(double radius, double range, double pass_gain = kDefaultPassGain,
                  double yield_gain = kDefaultYieldGain, double slide_speed = kDefaultSlideSpeed);
  static constexpr double kDefaultPassGain = 0.25;
  static constexpr double kDefaultYieldGain = 0.3;
  static constexpr double kDefaultSlideSpeed = 0.5;
  /// The slide's turn rate per radian of heading left of the tangent [1/s].
  static constexpr double kSlideTurnGain = 1.0;

  /// The profile part: the right turn ω_b ≥ 0, the braking v_y ≥ 0 and the
  /// slide velocity along the blocking neighbour's row.
  struct Liveness {
    double turn = 0.0;
    double brake = 0.0;
    Vector2 slide = Vector2::Zero();
  };

  std::string_view kind() const override { return "avoid_robots"; }
  TaskOutput update(const SupervisorView& view) override;

  /// The rows of update()'s hard set, (a1, a2, b) meaning a1 x + a2 y ≤ b,
  /// into `rows` (cleared first), and the profile part; allocation-free once
  /// `rows` has grown.
  Liveness compute(const SupervisorView& view, std::vector<Eigen::Vector3d>& rows) const;

  /// Rows with slack beyond `reach` [m] are left out (the robot's v_max
  /// times the supervisor period, plus tolerance); +∞ (the default) keeps
  /// every row within range.
  void bind(double reach) { reach_ = reach; }
  /// Neighbour queries through `grid` (built over view.robots()' positions,
  /// with cell size ≥ range); nullptr scans all robots.
  void set_grid(const NeighborGrid* grid) { grid_ = grid; }

  double radius() const { return radius_; }
  double range() const { return range_; }
  double pass_gain() const { return pass_gain_; }
  double yield_gain() const { return yield_gain_; }

 private:
  double radius_;
  double range_;
  double pass_gain_;
  double yield_gain_;
  double slide_speed_;
  double reach_;
  const NeighborGrid* grid_ = nullptr;
  std::vector<Eigen::Vector3d> rows_;
};

}  // namespace viabot
