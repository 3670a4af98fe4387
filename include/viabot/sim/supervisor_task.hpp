#pragma once
// The supervisor of Fig. 1 computes, at its own period, the sets and the
// profiles of each robot's behavior. A robot's behavior is the composition
// (Def. 6) of a fixed part — sets and profiles written in the scenario — and
// of supervisor tasks, each of which recomputes its own contribution from
// what the supervisor knows at that instant: obstacle avoidance (a set
// around the robot), a formation slot (a set placed in the leader's frame),
// a patrol leg, an interception region, robot avoidance. The contributions
// are composed by the paper's rule: the soft and hard sets intersect, the
// profiles add.
//
// Between two supervisor instants every set is constant: C is the piecewise
// constant map of Def. 2.
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "viabot/behavior/behavior_automaton.hpp"
#include "viabot/core/heading_trig.hpp"
#include "viabot/sim/world.hpp"

namespace viabot {

/// What the supervisor knows of one robot at an instant.
struct RobotSnapshot {
  StateVector q;
  InputVector u;         // the input it holds from that instant on
  StateVector velocity;  // f(q, u): its velocity over that interval
  Mode mode = Mode::kNotViable;
};

/// The supervisor's view when it updates robot `self` at time t.
class SupervisorView {
 public:
  virtual ~SupervisorView() = default;
  virtual double time() const = 0;
  virtual int self() const = 0;
  virtual const World& world() const = 0;
  virtual std::span<const RobotSnapshot> robots() const = 0;
  /// Robot j as received over a link delayed by `delay` ≥ 0 s: the latest
  /// supervisor snapshot taken at or before t − delay (the first one if the
  /// run is younger than the delay).
  virtual const RobotSnapshot& delayed(int j, double delay) const = 0;
  /// The run's seed, for anything random (sensing noise).
  virtual std::uint64_t seed() const = 0;
  /// Appends an event to events.csv for robot `self`.
  virtual void event(std::string_view kind, std::string detail) const = 0;
  /// reduced_sincos(θ) of robot self's heading θ (its robots()[self()].q[2]),
  /// for a task that needs it: the bits of heading_sincos(θ) either way.
  /// Looked up in self_heading_memo_ when the view has set it (the
  /// simulator sets the memo of the robot's automaton,
  /// BehaviorAutomaton::heading_memo(), which its step at the same instant
  /// then finds filled), else in the thread's memo. Not virtual: robot
  /// avoidance asks at every instant.
  SinCos self_heading_sincos(double theta) const {
    return self_heading_memo_ != nullptr ? (*self_heading_memo_)(theta) : heading_sincos(theta);
  }

 protected:
  SinCosMemo* self_heading_memo_ = nullptr;  // robot self's own, if the view has one
};

/// One task's contribution to a robot's behavior.
struct TaskOutput {
  Polytope soft{2};
  Polytope hard{2};
  VelocityProfile profile;
  /// The velocity of a moving soft set, for the z1 feed-forward (DESIGN
  /// point 2); zero for sets that do not move.
  Vector2 set_velocity = Vector2::Zero();
  /// The name shown in trajectory.csv's behavior column, if the task wants
  /// one ("patrol[2]"); empty keeps the robot's behavior name.
  std::string label;
};

class SupervisorTask {
 public:
  virtual ~SupervisorTask() = default;
  /// "obstacle_avoidance", "follow", "patrol", "intercept", "avoid_robots".
  virtual std::string_view kind() const = 0;
  /// Recomputes the contribution at view.time().
  virtual TaskOutput update(const SupervisorView& view) = 0;
  /// update() into `out`, every field of it written, for a supervisor that
  /// keeps one TaskOutput per task and calls this at every instant. Every
  /// built-in task writes into out's own storage (Polytope::assign_*,
  /// VelocityProfile::assign_*), so that nothing is allocated once its
  /// buffers have grown; by default (a user's task that does not override
  /// it), out = update(view).
  virtual void update_into(const SupervisorView& view, TaskOutput& out) { out = update(view); }
  /// The longest delay [s] with which it reads other robots (see
  /// SupervisorView::delayed); the supervisor keeps that much history.
  virtual double link_delay() const { return 0.0; }
};

}  // namespace viabot
