#pragma once
// Patrol (Sec. 1): "constraining the robot position to a closed and narrow
// region containing the locations to visit", made convex one leg at a time.
//
// A route w₀, w₁, …, w_{n−1} (closed: back to w₀ and around again; open:
// there and back again) is split into legs. Leg i, from a = wᵢ to b = wᵢ₊₁,
// has the corridor
//     Cᵢ = { y : |n·(y − a)| ≤ W/2,  −W/2 ≤ d·(y − a) ≤ ‖b − a‖ + W/2 },
// d = (b − a)/‖b − a‖, n ⊥ d, W the corridor width, and the steering profile
// goto(b, speed) (DESIGN point 11), slowing within 2·tolerance of b. Since
// both Cᵢ and Cᵢ₊₁ contain the disk of radius W/2 about b, consecutive
// corridors intersect. The supervisor hands over from leg i to leg i+1 by
// the paper's rule (Sec. 4): when the robot is within `tolerance` ≤ W/2 of b
// it lies in Cᵢ₊₁ (in its interior unless exactly at distance W/2, a case the
// handover waits out), so C ∩ C′ ≠ ∅ and q ∈ int C′, and the robot never has
// to leave a set to change leg. Each handover is a "waypoint" event.
#include <vector>

#include "viabot/sim/supervisor_task.hpp"

namespace viabot {

struct PatrolRoute {
  std::vector<Vector2> waypoints;  // at least 2, consecutive ones distinct, within ±kMaxCoordinate
  bool closed = true;
  double width = 0.0;      // W [m] > 0
  double speed = 0.0;      // [m/s] > 0
  double tolerance = 0.0;  // [m], 0 < tolerance ≤ W/2; 0 means W/4
  double heading_gain = 1.0;  // [1/s] > 0, of the go_to profile
};

class PatrolTask final : public SupervisorTask {
 public:
  explicit PatrolTask(PatrolRoute route);

  std::string_view kind() const override { return "patrol"; }
  TaskOutput update(const SupervisorView& view) override;
  void update_into(const SupervisorView& view, TaskOutput& out) override;

  /// The corridor of leg i (legs counted along the route: for an open route
  /// of n waypoints, legs n−1 … 2n−3 run back).
  Polytope corridor(int leg) const;
  int leg_count() const;
  int current_leg() const { return leg_; }
  /// Index of the waypoint leg i runs to.
  int leg_target(int leg) const;
  int leg_origin(int leg) const;
  const PatrolRoute& route() const { return route_; }

 private:
  void corridor_into(int leg, Polytope& out) const;

  PatrolRoute route_;
  int leg_ = 0;
  Polytope next_{2};  // the next leg's corridor, kept for its buffer
};

}  // namespace viabot
