#pragma once
// The behavior automaton Γ(C_τ, p) of Eq. (8) and Fig. 2, for one robot.
//
// Two discrete states:
//   z0  Mode::kViable     the position is in the soft set C_s. The command is
//                         the behavior-active controller V0 (Eq. (9)) made
//                         sampled-data exact (DESIGN point 3):
//                           u = argmin ‖f(q, u) − p(t, q)‖ over inputs u ∈ U
//                               whose held motion over [t, t + dt] stays in
//                               C_s ∩ C_h at every instant,
//                         which is π(p, F(q, U)) (Eq. (5)) whenever that is
//                         admissible.
//   z1  Mode::kNotViable  outside C_s. The command is the model's stabilizer
//                         (V1 = F(q, U), Eqs. (13)–(15)) towards the target
//                         point of C_s, replaced by the admissible input
//                         nearest to it with respect to the hard set C_h only.
//
// Guards (evaluated at each sample, on the position x = (q₀, q₁)):
//   z1 → z0  when  max_violation(C_s, x) ≤ tol_in,
//   z0 → z1  when  max_violation(C_s, x) > tol_out,
// with tol_in = scaled_tolerance(scale) (core/numeric.hpp; scale = the larger
// of the set's and the position's coordinate magnitude) and tol_out =
// kExitToleranceFactor·tol_in. The band between them is the hysteresis: a
// robot that rounding leaves 1e-17 m outside its set stays in z0, and the
// z0 command never lets a facet's value grow past max(bᵢ, aᵢ·x) — so it
// neither freezes on the border nor creeps out.
//
// Event times. A switch is reported in the StepResult of the sample at which
// the guard first holds, with
//   - the located crossing time, when motion caused it: the first instant of
//     the previous interval at which the held motion reaches the border
//     (bracketing on 16 sub-intervals, then bisection to 1e-13·dt). For a
//     transversal crossing the error is at rounding level (≪ 1e-9 s). At a
//     grazing crossing, where the violation behaves like c·(s − s*)², a
//     rounding error δ in the violation moves the root by up to √(δ/c), and
//     a dip into the set shorter than dt/16 between two sub-interval points
//     may be missed (then the switch is reported at the sample where the
//     guard holds, with that interval's first crossing found by bisection);
//   - the time of the jump, when a set update (update_sets) caused it.
//
// Target of z1 (DESIGN point 4): the Chebyshev center of C = C_s ∩ C_h if C is
// bounded (of C_s if C is empty); for an unbounded set, the Chebyshev center
// of C ∩ B∞(π(x, C), L), L = max(10·r_min, dist(x, C)), a point inside C at a
// margin from its nearest facet, recomputed whenever the set changes or the
// robot enters z1.
//
// Statuses a caller must look at (StepStatus bits in StepResult::status):
//   kEnteredSet / kLeftSet   mode switches, with event_time;
//   kStuck                   DESIGN point 5: in z0, at rest (‖f(q,u)‖ ≤
//                            rest_speed) for stuck_time while ‖p‖ >
//                            rest_speed: only the trivial trajectory is
//                            viable. Raised once per episode; is_stuck().
//   kOutsideWindow           t ∉ τ: the behavior no longer applies and the
//                            robot is given the stop input (DESIGN point 10).
//   kEmptySet                C_s ∩ C_h became empty at run time; fallback:
//                            follow p subject to C_h alone if C_h ≠ ∅, else
//                            stop (DESIGN point 6).
//   kThinSet                 a set update left C_s thinner than the model's
//                            min_reachable_radius; the robot is driven as
//                            usual but entry is not guaranteed.
//
// update_sets() and step() allocate nothing once their buffers have grown;
// construction may allocate. update_sets() copies the sets into buffers that
// keep their capacity. The facets within reach that step() gathers for its
// command go into a buffer kept per thread (one per thread, not per robot:
// 24 bytes and the rows' worth less in every automaton of a fleet), which
// update_sets() grows on its thread to the new sets' row count; so a step
// allocates only on a thread that has never seen that many rows, and
// throws nothing but the std::bad_alloc of that growth. The z1 target and the
// emptiness question (when no witness, below, lies in the sets) are
// answered by linear programs and intersections in buffers kept per thread
// (C = C_s ∩ C_h, its Chebyshev ball, an unbounded C's box), which grow to
// the largest row count this thread has seen; only the projection onto a
// sliver allocates (Polytope::project_2d) (tests: StepAllocations.
// SetUpdatesWithChangingRowCountsAllocateNothingOnceGrown,
// UnboundedSetTargetsAllocateNothingOnceGrown).
#include <array>
#include <cstdint>
#include <vector>

#include "viabot/behavior/behavior.hpp"
#include "viabot/behavior/planar_rows.hpp"
#include "viabot/core/heading_trig.hpp"
#include "viabot/models/robot_model.hpp"

namespace viabot {

enum class Mode : std::uint8_t {
  kViable = 0,     // z0
  kNotViable = 1,  // z1
};
const char* to_string(Mode m);

namespace StepStatus {
inline constexpr std::uint32_t kNone = 0;
inline constexpr std::uint32_t kEnteredSet = 1u << 0;
inline constexpr std::uint32_t kLeftSet = 1u << 1;
inline constexpr std::uint32_t kStuck = 1u << 2;
inline constexpr std::uint32_t kOutsideWindow = 1u << 3;
inline constexpr std::uint32_t kEmptySet = 1u << 4;
inline constexpr std::uint32_t kThinSet = 1u << 5;
}  // namespace StepStatus

inline constexpr double kExitToleranceFactor = 8.0;

struct AutomatonOptions {
  /// [s] at rest in z0 with p ≠ 0 before kStuck is raised. > 0.
  double stuck_time = 1.0;
  /// [m/s, rad/s] below this ‖f(q, u)‖ counts as at rest, above it ‖p‖ counts
  /// as non-zero. > 0.
  double rest_speed = 1e-9;
  void validate() const;
};

struct StepResult {
  InputVector u;             // the input to hold over [t, t + dt]
  Mode mode = Mode::kViable; // the mode in force over [t, t + dt]
  std::uint32_t status = StepStatus::kNone;
  double event_time = 0.0;   // for kEnteredSet / kLeftSet
  double soft_violation = 0.0;  // max_violation(C_s, x) at the sample
  double hard_violation = 0.0;  // max_violation(C_h, x) at the sample
  bool has(std::uint32_t bit) const { return (status & bit) != 0; }
};

class BehaviorAutomaton {
 public:
  /// `model` must outlive the automaton. dt > 0 is the control period.
  /// Throws BehaviorError if the behavior is invalid, its set is empty, its
  /// soft set (if bounded) is thinner than model.min_reachable_radius(dt), or
  /// one period could carry the robot past the coordinate range
  /// (model.max_speed()·dt > kMaxCoordinate).
  BehaviorAutomaton(const RobotModel& model, Behavior behavior, double dt,
                    AutomatonOptions options = {});

  /// Sets the initial mode from q at time t (no event) and clears the
  /// history. Call before the first step(). Throws BehaviorError unless q
  /// has the model's state_size() coordinates, all finite, its position
  /// within ±(kMaxCoordinate + kPositionRounding) in x and y, and t is
  /// finite.
  void reset(double t, const StateVector& q);

  /// One control step at sample time t with state q: guards, then the
  /// command to hold over [t, t + dt]. Throws BehaviorError for a q or t as
  /// reset() does (a NaN from a sensor is refused, never judged inside the
  /// set), and for a t that is not one period dt after the previous step's
  /// (up to the rounding of k·dt or of summed periods): the guards and the
  /// located crossing times read the interval between two steps as the
  /// previous command held for dt. After a gap, call reset(t, q). Throws
  /// too for a step before any reset(), and for a command that would not
  /// be finite (a profile whose terms overflow). Changes nothing when it
  /// throws.
  StepResult step(double t, const StateVector& q);

  /// The supervisor's update (Fig. 1): C jumps to (soft, hard) at time t,
  /// and the sets move at `set_velocity` [m/s] (the z1 feed-forward). The
  /// mode is re-evaluated at the next step(); a switch it causes reports t.
  /// Returns the StepStatus bits kEmptySet / kThinSet that apply to the new
  /// sets. Throws BehaviorError, and changes nothing, for a set that is not
  /// planar, a t that is not finite or a set_velocity that is not.
  ///
  /// `witness`, when given, is a point the caller expects to lie in the new
  /// sets (a supervisor passes the robot's position: robot avoidance keeps
  /// it inside its hard rows). A set that contains it is not empty, so the
  /// linear program is_empty() would solve is skipped: the answer is the
  /// same, since a set with a point in it has Chebyshev radius ≥ 0, which
  /// is_empty() never calls empty. A witness outside the hard set by no
  /// more than rounding (a robot the z0 command holds on a hard row lies on
  /// its outer side by an ulp half the time) is first moved off those rows
  /// and checked again. A witness outside a set proves nothing
  /// and changes nothing. Likewise a point at least min_reachable_radius(dt)
  /// (plus a margin far above the LP's error) inside every facet of a
  /// bounded soft set proves it neither empty nor thin, and its Chebyshev
  /// ball is not solved for: the witness, or the last target (which stays
  /// deep inside a set that moves a little between updates).
  std::uint32_t update_sets(const Polytope& soft, const Polytope& hard, double t,
                            const Vector2& set_velocity = Vector2::Zero(), const Vector2* witness = nullptr);
  /// Replaces the profile (e.g. a formation slot's motion). Takes effect at
  /// the next step().
  void update_profile(VelocityProfile&& profile);
  /// The same by copy, into the automaton's own storage: no allocation once
  /// it has held that many terms.
  void update_profile(const VelocityProfile& profile);
  /// The profile in force, for a caller to rewrite in place (its assign_*
  /// and replace_added_constant): a supervisor that recomposes at every
  /// instant then keeps one buffer per robot, copies nothing, and
  /// allocates nothing once it has held that many terms. Like
  /// update_profile(), a change takes effect at the next step(): the
  /// automaton keeps nothing derived from the profile.
  VelocityProfile& profile_in_force() { return behavior_.profile; }
  /// Replaces the time window. Throws BehaviorError, and changes nothing,
  /// for a window the constructor would refuse (TimeWindow::validate).
  void update_window(TimeWindow window);

  Mode mode() const { return mode_; }
  bool is_stuck() const { return stuck_reported_; }
  const Behavior& behavior() const { return behavior_; }
  /// The memo in which step() looks up the heading's sincos (a SinCosMemo
  /// returns reduced_sincos()'s bits whether it hits or not): a supervisor
  /// that asks it for the robot's heading at an instant, before stepping
  /// the robot there, leaves the entry for step(), and keeps no memo of
  /// its own (SupervisorView::self_heading_sincos).
  SinCosMemo& heading_memo() { return heading_memo_; }
  const RobotModel& model() const { return *model_; }
  double dt() const { return dt_; }
  /// The z1 target (DESIGN point 4) currently in force.
  const Vector2& target() const { return target_; }

 private:
  void load_rows(const Polytope& soft, const Polytope& hard);
  void compute_target(const Vector2& x);
  Mode guard(const PlanarRows& rows, const Vector2& x, Mode from) const;
  double tolerance_at(const Vector2& x) const;
  double locate_crossing(const PlanarRows& rows) const;
  // The largest violation of `rows` at x; the facets within `reach` go to
  // constraints[count…], the thread's buffer, fetched by the first of them.
  double scan_rows(const PlanarRows& rows, const Vector2& x, double reach, int& count,
                   PathConstraint*& constraints) const;
  // scan_rows()' second pass, out of line: most steps do not need it.
  void gather_within_reach(const PlanarRows& rows, const Vector2& x, double reach, int& count,
                           PathConstraint*& constraints) const;
  Mode guard_from(double violation, double tolerance, Mode from) const;
  StabilizerMemory stabilizer_memory() const {
    return {stabilizer_driving_, stabilizer_has_bearing_, stabilizer_bearing_};
  }
  void keep_stabilizer_memory(const StabilizerMemory& memory) {
    stabilizer_driving_ = memory.driving;
    stabilizer_has_bearing_ = memory.has_bearing;
    stabilizer_bearing_ = memory.bearing;
  }

  // Members by alignment: the 16-byte-aligned vectors first, then the
  // 8-byte-aligned members, then the flags (five of them bits of one
  // byte), so that there is no padding between them: 336 bytes (a fleet
  // has one automaton per robot). The
  // sets' scale, which the tolerances read, is their own:
  // max(behavior_.soft_set.scale(), behavior_.hard_set.scale()).
  Vector2 set_velocity_ = Vector2::Zero();
  Vector2 target_ = Vector2::Zero();
  // The previous sample's state and input (see previous_t_ below): their
  // coefficients alone, state_size_ and the model's input_size() of them,
  // 80 bytes where a StateVector and an InputVector (each with its size,
  // and padded to 16 bytes) took 112. Read back only to locate a crossing.
  std::array<double, kMaxStateSize> previous_q_{};
  std::array<double, kMaxInputSize> previous_u_{};
  const RobotModel* model_;
  Behavior behavior_;
  double dt_;
  AutomatonOptions options_;
  PlanarRows soft_rows_, previous_soft_rows_, hard_rows_;
  double rest_time_ = 0.0;  // at rest in z0 with p ≠ 0 so far (kStuck)
  // The previous sample, for locating crossings inside its interval (with
  // previous_q_, previous_u_ and has_previous_ below), and the time of the
  // sets' last jump.
  double previous_t_ = 0.0;
  double jump_time_ = 0.0;
  // The heading's sincos, which the model's projection and motion ask for
  // (heading_sincos_through): the thread's memo has served every other robot
  // since this one's last step, but a robot driving straight keeps its
  // heading.
  SinCosMemo heading_memo_;
  // The model's StabilizerMemory for z1 (stabilizer_memory()), its two
  // flags among the bits below: 8 bytes and two bits instead of 16 bytes.
  double stabilizer_bearing_ = 0.0;
  bool viable_set_empty_ = false;
  bool hard_set_empty_ = false;
  bool soft_bounded_ = false;
  bool target_valid_ = false;
  bool sets_jumped_ = false;
  bool stuck_reported_ : 1 = false;
  bool has_previous_ : 1 = false;
  bool was_reset_ : 1 = false;  // step() before any reset() is refused
  bool stabilizer_driving_ : 1 = false;
  bool stabilizer_has_bearing_ : 1 = false;
  Mode mode_ = Mode::kViable;
  // model_->state_size(), kept for the check of every step()'s state.
  std::uint8_t state_size_ = 0;
};

}  // namespace viabot
