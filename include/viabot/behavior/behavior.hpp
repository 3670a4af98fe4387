#pragma once
// A behavior ⟨C_τ, p(t), Γ⟩ (Def. 3): a viable set C, valid during a time
// window τ = [t0, t1], and a velocity profile p. The automaton Γ that runs it
// is BehaviorAutomaton (behavior_automaton.hpp).
//
// Beyond the paper (DESIGN point 10) the set is split in two parts:
//   soft set  C_s — the task (a region, a slot, a corridor). The automaton's
//                   mode z0/z1 refers to it.
//   hard set  C_h — safety (obstacle avoidance, robot avoidance, walls). It
//                   is enforced in both modes: no command ever takes the robot
//                   out of it between two samples.
// The paper's C is C_s ∩ C_h. Both are closed convex polytopes in the plane
// (they constrain the position; the heading is free, DESIGN point 9).
//
// Composition ⊙_g (Def. 6), g = sum by default (Eq. (16)):
//     C_s³ = C_s¹ ∩ C_s²,  C_h³ = C_h¹ ∩ C_h²,  p³ = g(p¹, p²),
//     τ³ = [max(t0¹, t0²), min(t1¹, t1²)].
// compose() takes any number of behaviors. Because intersections and sums
// are stored in a canonical order (Polytope::intersect, VelocityProfile::sum)
// a composition is flattened and bit-identical whatever order or nesting it
// was written in. Its identity is identity_behavior(): the whole plane, the
// zero profile, the unbounded window.
//
// The composition rule applies only if C³ ≠ ∅ and τ³ ≠ ∅. compose() refuses an
// empty result with BehaviorError naming a smallest infeasible subset of its
// operands: in the plane at most three of them (Helly's theorem), one or two
// for windows. At run time an intersection that becomes empty (moving sets) is
// not an error but a status of the automaton (StepStatus::kEmptySet).
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "viabot/behavior/velocity_profile.hpp"
#include "viabot/geometry/polytope.hpp"

namespace viabot {

/// τ = [t0, t1], closed; t0 may be −∞ and t1 +∞. Empty when t0 > t1.
struct TimeWindow {
  double t0 = -std::numeric_limits<double>::infinity();
  double t1 = std::numeric_limits<double>::infinity();

  bool contains(double t) const { return t >= t0 && t <= t1; }
  bool is_empty() const { return t0 > t1; }
  bool is_unbounded() const { return t0 == -std::numeric_limits<double>::infinity() &&
                                     t1 == std::numeric_limits<double>::infinity(); }
  TimeWindow intersect(const TimeWindow& other) const {
    return {std::max(t0, other.t0), std::min(t1, other.t1)};
  }
  /// Throws BehaviorError, the message starting with `who`, unless t0 is
  /// finite or −∞, t1 is finite or +∞, and t0 ≤ t1.
  void validate(const std::string& who) const;
  bool operator==(const TimeWindow&) const = default;
};

struct Behavior {
  std::string name;
  Polytope soft_set{2};           // C_s, the task; the whole plane by default
  Polytope hard_set{2};           // C_h, safety; the whole plane by default
  VelocityProfile profile;        // p; zero by default
  TimeWindow window;              // τ; unbounded by default

  /// The paper's C = C_s ∩ C_h.
  Polytope viable_set() const { return soft_set.intersect(hard_set); }
  /// Validates: 2-D sets, finite window bounds or ±∞, t0 ≤ t1. Throws
  /// BehaviorError naming the behavior.
  void validate() const;
};

/// The identity of composition: whole plane, zero profile, unbounded window.
Behavior identity_behavior(std::string name = "identity");

/// g of Def. 6 applied to the operands' profiles (evaluated at the same t, q).
/// Must be Lipschitz; must not allocate or throw when called.
using ProfileCombiner = std::function<StateVector(std::span<const StateVector> profiles)>;

/// Γ¹ ⊙ … ⊙ Γᵏ with g = sum (Eq. (16)). k ≥ 1. Throws BehaviorError if the
/// intersection of the sets or of the windows is empty, naming a smallest
/// infeasible subset ("behaviors 'a' and 'b' have disjoint sets").
Behavior compose(std::span<const Behavior> behaviors, std::string name);
/// The same with a general g: p³(t, q) = g(p¹(t, q), …, pᵏ(t, q)).
Behavior compose(std::span<const Behavior> behaviors, std::string name, ProfileCombiner g);

}  // namespace viabot
