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
// In floating point. Each row is moved inwards by a rounding margin
//     μ = scaled_tolerance(2·max(|x_i|∞, |x_j|∞) + range),
// 64 ε of the coordinates' size (for range 15 m: 2.1e-13 m near the
// origin, 2.3e-11 m at 800 m, 2.8e-9 m at 1e5 m), the same for both
// robots of a pair (both read the same four coordinates). What the
// real-number argument above leaves out is rounding: of the rows'
// normalisation, of the held motion (the automaton keeps a robot in its
// rows to rounding), and of the positions the separation counter compares,
// each a few ulps of those coordinates. Without the margin they showed:
// circle_1000 measured 2.9999999999999707 m for 2r = 3 m. With it the pair
// keeps n·(y_j − y_i) ≥ 2r + 2μ − (those errors) > 2r, and the measured
// minimum is ≥ 2r to the last bit (test:
// SimulationFleet.SeparationHoldsToTheLastBitFarFromTheOrigin).
//
// Two things keep the cost linear in the number of robots:
//  - neighbours come from NeighborLists over the snapshot (set_neighbors;
//    the simulator finds them once per instant and its separation counter
//    reads the same lists), else from a scan of all robots;
//  - a row whose slack (d − 2r)/2 exceeds the distance the robot can cover
//    before the next supervisor instant (bind(): v_max·period) cannot be
//    reached, so it is left out: it would not change the command. Far from
//    every other robot the set is the whole plane and unchanged, and the
//    automaton's set update is skipped.
// Robots farther apart than `range` are not constrained: the guarantee needs
// range ≥ 2r + (v_i + v_j)·period, which the simulator checks at the start
// of a run (a "warning" event when it does not hold).
//
// Liveness (the profile part). Position half-planes alone deadlock two
// robots heading straight at each other: each stops on its row with its
// heading into it. A unicycle cannot slide sideways, so the way out is to
// turn its heading out of the directions that close in on a neighbour and
// drive along that edge. The task contributes a profile term
// p = (drive − v_y·h, ω) that composes with the robot's own profile by the
// sum of Eq. (16) (h = (cos θ, sin θ) the heading):
//  - Blocked headings. Each neighbour j with gap d − 2r below the lookahead
//    L = kLookaheadRadii·r blocks the cone of headings within
//    asin((2 + kConeMarginRadii)·r/d) of its bearing (π/2 at contact: every
//    heading with a component towards it), with urgency
//    u_j = 1 − (d − 2r)/L ∈ (0, 1]. The heading is blocked when it lies in
//    a cone; u = the largest urgency of the cones that hold it.
//  - Escape. From the heading, walk right (clockwise) out of the cone that
//    holds it, past its edge by kEscapeMargin, and on out of any cone that
//    holds the new heading (a crowd's cones chain); likewise to the left.
//    The robot takes the right exit unless it is more than kRightBias times
//    the left one: a consistent right-hand rule, so a head-on pair swerves
//    apart and a crowd turns into a roundabout, without making a robot turn
//    far right past a neighbour that it could clear by a small left turn.
//  - Give way to the right. A robot with a near neighbour (one with a
//    cone) ahead on its right that moves to its left faster than
//    kCrossingSpeed (from the snapshot's velocity, across the heading)
//    takes the right exit however long it is: it passes behind the robot
//    that crosses its path, as at sea. The other robot, which has it on its
//    left, keeps the rule above and mostly its course. Without it, in a
//    crossing at right angles, the one coming from the left took its right
//    exit, the other its left (its right exit, behind the other, being the
//    long one), and the two ran side by side away from both goals: 2–3.6
//    times the straight-line time. With it, 1.0–1.2 times at every angle
//    tested (docs/fleet.md).
//  - Turn ω = pass_gain·u·tanh(δ/kTurnSaturation) towards the exit δ, and
//    drive slide_speed·u·(cos(θ+δ), sin(θ+δ)): a robot whose heading has
//    reached the exit also has a reason to move along it, though the goal
//    lies behind. Both scale with u: far neighbours bend the path a little
//    (the robot's own profile still wins), near ones take over (pass_gain
//    above the goto's heading pull, slide_speed above its speed).
//  - Commitment. The side, once taken, is kept while the heading stays
//    blocked: choosing afresh at every instant lets a robot swing between
//    two exits. A robot at rest (below kRestSpeed) that took a side stays
//    blocked until its heading is past the exit by the whole kEscapeMargin
//    (hysteresis): otherwise its first turn step out of the cone ended the
//    escape, its own profile turned it back in, and it swung across the
//    edge with no room to move, so that two robots head-on stopped face to
//    face for good. Moving robots need no hysteresis, and in a crowd it
//    held them in long detours (circle_1000's 90th percentile of the time
//    to goal grew by 18% when it applied to all). A robot that has
//    nevertheless been at rest (planar speed below kRestSpeed) for
//    kFlipTime while blocked switches sides: its own profile's pull and
//    the escape turn can balance at a heading that is still blocked (the
//    goal lies across the other exit), and the other side is then the way
//    out.
//  - Yield. The Circle's front of robots that advance side by side (the
//    ring shrinks until neighbours touch, and then none may move) is broken
//    by a fixed pseudo-random priority (a hash of the index): a robot
//    brakes, v_y = yield_gain·max_j c_j, towards the neighbours j of higher
//    priority in its forward half-plane (n·h > 0) that it is closing in on
//    ((v_i − v_j)·n > kRestSpeed, from the snapshot's velocities; without
//    them, at the first instant, every such neighbour counts),
//    c_j = min(1, (range − d)/(range − 2r)) their closeness. The front
//    staggers instead of jamming, and robots that move together (a
//    formation's wings beside their leader) do not brake for each other:
//    braking for them made a wing lag until its moving slot left it behind
//    (about one leave/enter pair per wing every 0.7 s in
//    formation_patrol_1000).
// All terms are heuristic (liveness), never safety: safety is the hard set
// alone. pass_gain = yield_gain = slide_speed = 0 gives the null profile.
// The defaults and the sensitivity of RVO2's Circle to them are in
// docs/fleet.md.
#include <algorithm>
#include <cmath>
#include <vector>

#include "viabot/core/heading_trig.hpp"
#include "viabot/sim/neighbor_grid.hpp"
#include "viabot/sim/supervisor_task.hpp"

namespace viabot {

class AvoidRobotsTask final : public SupervisorTask {
 public:
  /// radius r > 0 [m], each robot's safety radius; range > 2r [m];
  /// pass_gain ≥ 0 [rad/s], the largest escape turn asked for;
  /// yield_gain ≥ 0 [m/s], the largest braking asked for;
  /// slide_speed ≥ 0 [m/s], the largest drive along the escape heading.
  AvoidRobotsTask(double radius, double range, double pass_gain = kDefaultPassGain,
                  double yield_gain = kDefaultYieldGain, double slide_speed = kDefaultSlideSpeed);
  static constexpr double kDefaultPassGain = 4.0;
  static constexpr double kDefaultYieldGain = 0.3;
  static constexpr double kDefaultSlideSpeed = 1.5;
  /// The lookahead L beyond contact, in radii: nearer neighbours block.
  static constexpr double kLookaheadRadii = 2.0;
  /// The blocked cone's margin beyond the two safety disks, in radii.
  static constexpr double kConeMarginRadii = 0.3;
  /// How far past a cone's edge the escape heading lies [rad].
  static constexpr double kEscapeMargin = 0.15;
  /// The right exit is taken unless it is this many times the left one.
  static constexpr double kRightBias = 1.5;
  /// A near neighbour ahead on the right that moves to the left faster than
  /// this [m/s] crosses the robot's path: the robot gives way to the right
  /// (twice kRestSpeed: a robot at rest crosses nothing).
  static constexpr double kCrossingSpeed = 0.1;
  /// The turn saturates beyond about this much heading error [rad].
  static constexpr double kTurnSaturation = 0.2;
  /// At rest while blocked this long [s], a robot switches sides.
  static constexpr double kFlipTime = 5.0;
  /// Below this planar speed [m/s] a robot counts as at rest.
  static constexpr double kRestSpeed = 0.05;

  /// The profile part: the turn rate ω (counter-clockwise > 0), the braking
  /// v_y ≥ 0, the drive velocity along the escape heading, and the side of
  /// the escape (−1 right, +1 left, 0 when the heading is not blocked).
  struct Liveness {
    double turn = 0.0;
    double brake = 0.0;
    Vector2 drive = Vector2::Zero();
    int side = 0;
  };

  /// The rounding margin μ of the row between robots at x and `other`
  /// (header comment); symmetric in the two.
  double rounding_margin(const Vector2& x, const Vector2& other) const {
    const double largest =
        std::max(std::max(std::abs(x.x()), std::abs(x.y())), std::max(std::abs(other.x()), std::abs(other.y())));
    return scaled_tolerance(2.0 * largest + range_);
  }

  std::string_view kind() const override { return "avoid_robots"; }
  TaskOutput update(const SupervisorView& view) override;
  void update_into(const SupervisorView& view, TaskOutput& out) override;

  /// update() without building its output, for a caller that composes in
  /// place: afterwards `rows` (cleared first) holds the hard set's rows
  /// (empty: the whole plane) and, when it returns true, `profile` the
  /// constant profile vector (false: the null profile; `profile` is then
  /// left as it was). The rows go into the caller's buffer, one per
  /// thread rather than one per robot of a fleet; allocation-free once it
  /// has grown. update() is exactly this plus the TaskOutput.
  bool update_rows(const SupervisorView& view, StateVector& profile, std::vector<Eigen::Vector3d>& rows);

  /// The rows of update()'s hard set, (a1, a2, b) meaning a1 x + a2 y ≤ b,
  /// into `rows` (cleared first), and the profile part; allocation-free once
  /// `rows` has grown. `side` ≠ 0 imposes the escape side (update() passes
  /// its commitment); 0 chooses by the right-hand rule. It reads the
  /// heading's sincos through the view (self_heading_sincos).
  Liveness compute(const SupervisorView& view, std::vector<Eigen::Vector3d>& rows, int side = 0) const;

  /// Rows with slack beyond `reach` [m] are left out (the robot's v_max
  /// times the supervisor period, plus tolerance); +∞ (the default) keeps
  /// every row within range.
  void bind(double reach) { reach_ = reach; }
  /// Neighbours from `lists` (filled over view.robots()' positions with a
  /// radius ≥ range): the same rows and profile as the scan of all robots,
  /// the rows possibly in another order. nullptr (the default) scans.
  void set_neighbors(const NeighborLists* lists) { lists_ = lists; }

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
  const NeighborLists* lists_ = nullptr;
  // The commitment: the side taken while blocked, and how long the robot has
  // been at rest since (reset when it moves or is no longer blocked).
  int side_ = 0;
  double rest_time_ = 0.0;
  double last_time_ = 0.0;
  // The robot's heading sincos comes from the view
  // (SupervisorView::self_heading_sincos): in the simulator, the memo of
  // the robot's automaton, which its step then finds filled. A memo of
  // the task's own held the same entry (24 bytes per robot of a fleet).
};

}  // namespace viabot
