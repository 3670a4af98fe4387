#pragma once
// A robot model is the differential inclusion of Eqs. (1)–(3):
//
//     q̇ = f(q, u),  u ∈ U,        q̇ ∈ F(q, U) = { f(q, u) : u ∈ U },
//
// with U ⊂ Rᵐ a compact convex polygon (a box for the unicycle, a triangle
// for the car) and a stop input u* with f(q, u*) = 0 (Eq. (2)).
//
// State layout: every model's state begins with the planar pose
// q = (x, y, θ, …) in the world frame (SI units, θ counter-clockwise from the
// world x axis, wrapped to (−π, π]). Viable sets constrain the position
// (x, y); the heading is free (C × S¹).
//
// Sampled-data semantics: a controller holds u over [t, t + dt]. advance()
// is the model's exact (or, for models without a closed form, documented
// error-bounded) motion under the held input, and path_support() is the
// largest value a linear functional of the position takes along that motion.
// The active controller keeps a robot in its set *between* samples by
// bounding path_support() for each nearby facet; nothing outside the model
// assumes a box-shaped U or a control-affine f.
//
// All members are const, allocation-free and never throw after construction:
// they are the per-step path. Constructors validate parameters and throw
// ModelError naming the parameter, its value and what is allowed.
#include <Eigen/Core>
#include <span>
#include <string_view>

#include "viabot/core/numeric.hpp"
#include "viabot/geometry/polytope.hpp"

namespace viabot {

/// One facet constraint on a held-input motion: over the sample interval
/// the position may advance along `normal` (unit) by at most `allowed_growth`
/// ≥ 0 beyond its value at the start of the interval:
///     max_{s ∈ [0, dt]} normal·(pos(s) − pos(0)) ≤ allowed_growth.
struct PathConstraint {
  Vector2 normal;
  double allowed_growth = 0.0;
};

/// The active controller's command: the input nearest to the profile among
/// those whose held motion satisfies every PathConstraint.
struct AdmissibleInput {
  InputVector u;
  /// ‖f(q, u) − p‖², the squared distance in velocity space.
  double cost = 0.0;
  /// True when u is the paper's projection π(p, F(q, U)) itself (Eq. (5)),
  /// i.e. no constraint had to change it.
  bool is_projection = false;
};

/// Memory a stabilizer keeps between samples (alignment hysteresis).
struct StabilizerMemory {
  bool driving = false;
  /// Direction [rad] of the desired velocity at the previous sample, for
  /// the turn-rate feed-forward towards a moving set.
  bool has_bearing = false;
  double bearing = 0.0;
};

class RobotModel {
 public:
  virtual ~RobotModel() = default;

  /// "unicycle", "car", … as written in scenario files.
  virtual std::string_view type_name() const = 0;
  /// n, the size of q (≥ 3: x, y, θ first).
  virtual int state_size() const = 0;
  /// m, the size of u.
  virtual int input_size() const = 0;
  /// U, a compact convex polytope in Rᵐ.
  virtual const Polytope& input_set() const = 0;

  /// f(q, u) of Eq. (1), an n-vector.
  virtual StateVector velocity(const StateVector& q, const InputVector& u) const = 0;
  /// ‖f(q, u)‖, for the at-rest test of every z0 step (DESIGN point 5). The
  /// default takes the norm of velocity(); a model may give the same value
  /// (to rounding) without building the vector.
  virtual double speed(const StateVector& q, const InputVector& u) const { return velocity(q, u).norm(); }
  /// u* of Eq. (2): f(q, u*) = 0, u* ∈ U.
  virtual InputVector stop_input(const StateVector& q) const = 0;
  /// The state after holding u for dt ≥ 0 from q (exact for the unicycle and
  /// the car; θ wrapped to (−π, π]).
  virtual StateVector advance(const StateVector& q, const InputVector& u, double dt) const = 0;
  /// The positions after holding u for dt·k/n from q, k = 1 … n = out.size():
  /// position(advance(q, u, dt·k/n)), to the bit (the simulator's interval
  /// counters sub-sample every step with it). The default calls advance();
  /// a model may share the work the instants have in common.
  virtual void sample_positions(const StateVector& q, const InputVector& u, double dt,
                                std::span<Vector2> out) const;
  /// advance(q, u, dt), to the bit, with sample_positions(q, u, dt, out)
  /// filled on the way: a simulator that both moves a robot and sub-samples
  /// its interval asks once. The default makes both calls; a model may reuse
  /// the last instant, which is dt itself.
  virtual StateVector advance_sampled(const StateVector& q, const InputVector& u, double dt,
                                      std::span<Vector2> out) const;

  /// argmin_{u ∈ U} ‖f(q, u) − p‖: the model's own projection onto F(q, U)
  /// (Eq. (5)), returned as the input that realizes it. p is an n-vector.
  virtual InputVector project_velocity(const StateVector& q, const StateVector& p) const = 0;

  /// max_{s ∈ [0, dt]} normal·(pos(s) − pos(0)) under the held input u
  /// (≥ 0, since s = 0 is included). Closed form for arc motion.
  virtual double path_support(const StateVector& q, const InputVector& u, double dt,
                              const Vector2& normal) const = 0;

  /// argmin ‖f(q, u) − p‖ over u ∈ U such that, holding u for dt, every
  /// constraint holds (sampled-data viability, DESIGN point 3). The stop
  /// input is always admissible, so a result always exists. Ties are broken
  /// deterministically as each model documents. With no constraints the
  /// input must be project_velocity(q, p), bit for bit: the automaton calls
  /// that instead when no facet is within reach (the tests check it).
  virtual AdmissibleInput nearest_admissible_input(const StateVector& q, const StateVector& p,
                                                   double dt,
                                                   std::span<const PathConstraint> constraints) const = 0;

  /// The behavior-inactive controller (Sec. 4.2): an input in U that drives
  /// the position towards `target`, a point that itself moves at
  /// `target_velocity` (feed-forward for moving sets, DESIGN point 2).
  virtual InputVector stabilizing_input(const StateVector& q, const Vector2& target,
                                        const Vector2& target_velocity,
                                        StabilizerMemory& memory) const = 0;

  /// The same law, knowing that the command is held for the control period
  /// dt > 0: a model may then limit its command so that one held step does
  /// not overshoot (the heading or the target). min_reachable_radius(dt) is
  /// guaranteed for this form. The default ignores dt.
  virtual InputVector stabilizing_input(const StateVector& q, const Vector2& target,
                                        const Vector2& target_velocity, double /*dt*/,
                                        StabilizerMemory& memory) const {
    return stabilizing_input(q, target, target_velocity, memory);
  }

  /// The smallest Chebyshev radius of a set the stabilizer is guaranteed to
  /// enter in finite time at control period dt. Behaviors refuse thinner
  /// viable sets.
  virtual double min_reachable_radius(double dt) const = 0;

  /// An upper bound on the speed ‖d pos/dt‖ over U: in dt the position moves
  /// at most max_speed()·dt, so farther facets cannot be reached.
  virtual double max_speed() const = 0;

  static Vector2 position(const StateVector& q) { return {q[0], q[1]}; }
  static double heading(const StateVector& q) { return q[2]; }
};

inline void RobotModel::sample_positions(const StateVector& q, const InputVector& u, double dt,
                                         std::span<Vector2> out) const {
  const double n = static_cast<double>(out.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k] = position(advance(q, u, dt * static_cast<double>(k + 1) / n));
  }
}

inline StateVector RobotModel::advance_sampled(const StateVector& q, const InputVector& u, double dt,
                                              std::span<Vector2> out) const {
  sample_positions(q, u, dt, out);
  return advance(q, u, dt);
}

}  // namespace viabot
