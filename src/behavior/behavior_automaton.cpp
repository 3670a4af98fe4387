#include "viabot/behavior/behavior_automaton.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "viabot/core/error.hpp"
#include "viabot/core/format.hpp"

namespace viabot {
namespace {

// Sub-intervals scanned for the first crossing before bisection.
constexpr int kCrossingBrackets = 16;
constexpr int kCrossingBisections = 60;

// A point of the planar `set` near p, for a witness that lies outside it by
// rounding only (by at most `limit`): a robot that the z0 command holds on
// a hard row, as in robot avoidance's crowds, is on the row's line to within
// an ulp, and then on its outer side half the time. p moves off each row it
// violates along the row's unit normal, by twice the violation plus a few
// ulps of p (less would not move it at all), in up to three passes, for a
// corner's rows. nullopt unless that lands in the set.
std::optional<Vector2> nudge_inside(const Polytope& set, Vector2 p, double limit) {
  const Polytope::RowsView A = set.A();
  const Polytope::OffsetsView b = set.b();
  const double floor = 8.0 * kEps * std::max(1.0, p.cwiseAbs().maxCoeff());
  for (int pass = 0; pass < 3; ++pass) {
    bool inside = true;
    for (int i = 0; i < set.num_facets(); ++i) {
      const double violation = A(i, 0) * p.x() + A(i, 1) * p.y() - b[i];
      if (violation <= 0.0) continue;
      if (violation > limit) return std::nullopt;
      p -= (2.0 * violation + floor) * Vector2(A(i, 0), A(i, 1));
      inside = false;
    }
    if (inside) return p;
  }
  if (set.max_violation(p) <= 0.0) return p;
  return std::nullopt;
}

// Scratch of update_sets() and compute_target(), kept per thread: C = C_s ∩ C_h
// and its Chebyshev ball, which a moving bounded set (a formation slot)
// needs at every supervisor instant. Built in buffers that keep their
// capacity, so that those updates allocate nothing once grown; every call
// writes what it reads.
struct TargetScratch {
  Polytope set{2};
  Polytope box{2}, local{2};  // an unbounded C's box about the robot's projection, and C within it
  Polytope::Ball ball;
};

TargetScratch& target_scratch() {
  thread_local TargetScratch scratch;
  return scratch;
}

// step()'s facets within reach, gathered for the command, in a buffer kept
// per thread (a step runs inside no other) of at least `rows` entries: one
// buffer per thread instead of one per robot, asked for only by a step that
// has a facet within reach.
PathConstraint* constraint_scratch(std::size_t rows) {
  thread_local std::vector<PathConstraint> scratch;
  if (scratch.size() < rows) scratch.resize(rows);
  return scratch.data();
}

// reset() and step() judge only a state they can: the model's size, every
// coordinate finite, a position within the coordinate range, and a finite
// time. A NaN compares false with every facet, so a NaN position would be
// judged inside its set and given a command; beyond the range the
// tolerances, scaled to coordinates within it, no longer cover the rounding
// (a robot 1e12 m out left its set by 4e-5 m in z0). Refused instead, with
// what was passed.
[[noreturn]] void throw_bad_state(const RobotModel& model, const std::string& name, const char* who, double t,
                                  const StateVector& q) {
  const std::string got = "(got q = " + format_point(q.data(), q.size()) + ", t = " + format_value(t) + ")";
  const bool finite = q.size() == model.state_size() && std::isfinite(t) && q.allFinite();
  if (finite) {
    throw BehaviorError("behavior '" + name + "': " + who + ": the position must lie within [-1e6, 1e6] m in x and " +
                        "y (kMaxCoordinate), the range that sets and the guarantees' tolerances are built for " + got);
  }
  throw BehaviorError("behavior '" + name + "': " + who + ": the state must be " +
                      std::to_string(model.state_size()) + " finite numbers and the time finite " + got);
}

[[noreturn]] void throw_not_reset(const std::string& name, double t) {
  throw BehaviorError("behavior '" + name + "': step: at t = " + format_exact(t) +
                      " s, before any reset(t, q): reset() sets the initial mode from the robot's state, which the "
                      "first step's guards start from");
}

// Whether t is the sample after `previous`: t − previous is dt up to the
// rounding of the two times (k·dt and (k − 1)·dt, or a sum of dt's, differ
// from dt by an ulp of t at most; |previous| ≤ |t| + dt).
bool one_period_after(double previous, double t, double dt) {
  return std::abs((t - previous) - dt) <= 1e-9 * dt + 4.0 * kEps * std::abs(t);
}

[[noreturn]] void throw_off_schedule(const std::string& name, double previous, double t, double dt) {
  throw BehaviorError("behavior '" + name + "': step: the step at t = " + format_exact(t) +
                      " s is not one control period after the previous one at t = " + format_exact(previous) +
                      " s (dt = " + format_exact(dt) +
                      " s): the command of a step is held for dt, so steps come every dt; after a gap, call "
                      "reset(t, q) first");
}

[[noreturn]] void throw_bad_update(const std::string& name, int soft_dim, int hard_dim, double t,
                                   const Vector2& set_velocity) {
  std::string what = "behavior '" + name + "': update_sets: ";
  if (soft_dim != 2 || hard_dim != 2) {
    what += "the sets must be planar (dimension 2), got dimensions " + std::to_string(soft_dim) + " and " +
            std::to_string(hard_dim);
  } else {
    what += "the time and the sets' velocity must be finite (got t = " + format_exact(t) + ", velocity " +
            format_point(set_velocity.data(), 2) + ")";
  }
  throw BehaviorError(what);
}

// x − x is 0 for every finite x and NaN for a NaN or an infinity, so one
// sum tells whether the time and every coordinate are finite (a few
// instructions: step() runs this for every robot at every sample); the
// position's range is one more comparison.
// The caller has checked q.size() == state_size() ≥ 3 (x, y, θ first).
bool state_in_domain(double t, const StateVector& q) {
  double zero = (t - t) + (q[0] - q[0]) + (q[1] - q[1]) + (q[2] - q[2]);
  for (Eigen::Index k = 3; k < q.size(); ++k) zero += q[k] - q[k];
  return zero == 0.0 && std::max(std::abs(q[0]), std::abs(q[1])) <= kMaxCoordinate + kPositionRounding;
}

// The command a step returns is finite whatever went into it: a profile
// whose terms overflow (weights near the largest double) evaluates to
// infinities, and the projection of those is NaN.
bool command_finite(const InputVector& u) {
  if (u.size() == 2) return (u[0] - u[0]) + (u[1] - u[1]) == 0.0;  // (v, ω): the loop cost 20 instructions
  double zero = 0.0;
  for (Eigen::Index k = 0; k < u.size(); ++k) zero += u[k] - u[k];
  return zero == 0.0;
}

[[noreturn, gnu::cold]] void throw_bad_command(const Behavior& behavior, double t, const StateVector& q,
                                               const InputVector& u) {
  std::string profile;
  try {
    const StateVector p = behavior.profile.evaluate(t, q);
    profile = format_point(p.data(), p.size());
  } catch (const Error& e) {
    profile = std::string("an error (") + e.what() + ")";
  }
  throw BehaviorError("behavior '" + behavior.name + "': step at t = " + format_exact(t) +
                      " s: the command is not finite (u = " + format_point(u.data(), u.size()) +
                      "); its profile gives " + profile + " at q = " + format_point(q.data(), q.size()) +
                      ": a profile's terms must add up to finite numbers");
}

}  // namespace

const char* to_string(Mode m) { return m == Mode::kViable ? "viable" : "not_viable"; }

void AutomatonOptions::validate() const {
  if (!(stuck_time > 0) || !std::isfinite(stuck_time)) {
    throw BehaviorError("automaton option stuck_time must be a finite number > 0 s (got " +
                        format_value(stuck_time) + ")");
  }
  if (!(rest_speed > 0) || !std::isfinite(rest_speed)) {
    throw BehaviorError("automaton option rest_speed must be a finite number > 0 (got " +
                        format_value(rest_speed) + ")");
  }
}

BehaviorAutomaton::BehaviorAutomaton(const RobotModel& model, Behavior behavior, double dt,
                                     AutomatonOptions options)
    : model_(&model), behavior_(std::move(behavior)), dt_(dt), options_(options),
      state_size_(static_cast<std::uint8_t>(model.state_size())) {
  const std::string who = "behavior '" + behavior_.name + "'";
  if (!(dt > 0) || !std::isfinite(dt)) {
    throw BehaviorError(who + ": control period dt must be a finite number > 0 s (got " + format_value(dt) +
                        ")");
  }
  // One held period may not carry the robot past the coordinate range: the
  // scaled tolerances, and with them the sampled-data guarantee, hold only
  // within it (a dt of 1e160 s moved a unicycle 1e160 m in one step, where
  // rounding alone is 1e144 m: found by fuzz_automaton_step).
  if (!(model.max_speed() * dt <= kMaxCoordinate)) {
    std::ostringstream msg;
    msg << who << ": control period dt = " << dt << " s lets the " << model.type_name() << " move up to "
        << model.max_speed() * dt << " m in one period, beyond the coordinate range of " << kMaxCoordinate
        << " m (max speed " << model.max_speed() << " m/s: dt must be at most " << kMaxCoordinate / model.max_speed()
        << " s)";
    throw BehaviorError(msg.str());
  }
  options_.validate();
  behavior_.validate();
  if (behavior_.viable_set().is_empty()) {
    throw BehaviorError(who + ": its viable set (soft set ∩ hard set) is empty");
  }
  if (behavior_.soft_set.is_bounded()) {
    const double r = behavior_.soft_set.chebyshev_ball().radius;
    const double r_min = model.min_reachable_radius(dt);
    if (r < r_min) {
      std::ostringstream msg;
      msg << who << ": its set is too thin to be reached: Chebyshev radius " << r
          << " m is below the minimum " << r_min << " m that a " << model.type_name()
          << " is guaranteed to enter at dt = " << dt << " s";
      throw BehaviorError(msg.str());
    }
  }
  update_sets(behavior_.soft_set, behavior_.hard_set, 0.0);
  sets_jumped_ = false;
}

void BehaviorAutomaton::load_rows(const Polytope& soft, const Polytope& hard) {
  soft_rows_.assign(soft);
  hard_rows_.assign(hard);
  // Grown here, at the supervisor's rate, so that a step on this thread
  // allocates nothing; a step on another thread grows that thread's once.
  constraint_scratch(static_cast<std::size_t>(soft_rows_.size() + hard_rows_.size()));
}

std::uint32_t BehaviorAutomaton::update_sets(const Polytope& soft, const Polytope& hard, double t,
                                             const Vector2& set_velocity, const Vector2* witness) {
  if (soft.dim() != 2 || hard.dim() != 2 || !std::isfinite(t) || !set_velocity.allFinite()) [[unlikely]]
    throw_bad_update(behavior_.name, soft.dim(), hard.dim(), t, set_velocity);
  previous_soft_rows_.swap(soft_rows_);
  load_rows(soft, hard);
  behavior_.soft_set = soft;
  behavior_.hard_set = hard;
  set_velocity_ = set_velocity;
  sets_jumped_ = true;
  jump_time_ = t;
  // In a crowd the supervisor updates the hard set on every tick, and these
  // two linear programs (with the intersection) were half of all the work:
  // a witness inside both sets answers both.
  // A witness outside by rounding is moved in first: crowds hold robots on
  // their hard rows, and the linear program allocates.
  std::optional<Vector2> in_hard;
  if (witness != nullptr) {
    in_hard = hard.max_violation(*witness) <= 0.0
                  ? std::optional<Vector2>(*witness)
                  : nudge_inside(hard, *witness, scaled_tolerance(std::max(hard.scale(), witness->cwiseAbs().maxCoeff())));
  }
  const bool witness_in_hard = in_hard.has_value();
  hard_set_empty_ = !witness_in_hard && hard.is_empty();
  if (hard_set_empty_) {
    viable_set_empty_ = true;
  } else if (witness_in_hard && soft.max_violation(*in_hard) <= 0.0) {
    viable_set_empty_ = false;
  } else {
    Polytope& both = target_scratch().set;
    both.assign_intersection(soft, hard);
    viable_set_empty_ = both.is_empty();
  }
  soft_bounded_ = soft.is_bounded();
  // A bounded soft set makes C (or C_s when C is empty) bounded, and then
  // the z1 target is its Chebyshev center, independent of the position:
  // computed here, at the supervisor's rate, it stays valid across reset()
  // and z1 entries, so that step() never builds polytopes (which allocates).
  target_valid_ = false;
  std::uint32_t status = StepStatus::kNone;
  if (viable_set_empty_) status |= StepStatus::kEmptySet;
  if (soft_bounded_) {
    const double r_min = model_->min_reachable_radius(dt_);
    // A point at least r_min inside every facet of C_s is the center of a
    // ball of radius r_min in C_s: C_s is then neither empty nor thin, with
    // no linear program. Tried: the last target (the center of the last C,
    // which stays deep inside a set that moves a little at every tick, a
    // formation slot's) and the witness. The margin beyond r_min, 10⁻⁶ of
    // it plus 10⁻⁹ of the coordinates' size, is far above the Chebyshev
    // LP's own error (10⁻¹² on slivers), so that the LP, asked instead,
    // would not call the set thin. Otherwise one Chebyshev ball of C_s
    // answers both questions.
    auto deep_inside = [&](const Vector2& p) {
      const double margin = 1e-6 * r_min + 1e-9 * std::max(soft.scale(), p.cwiseAbs().maxCoeff());
      return -soft.max_violation(p) >= r_min + margin;
    };
    bool soft_empty = false;
    if (!deep_inside(target_) && !(witness != nullptr && deep_inside(*witness))) {
      Polytope::Ball& ball = target_scratch().ball;
      soft.chebyshev_ball(ball);
      soft_empty = soft.is_empty(ball);
      if (!soft_empty && ball.radius < r_min) status |= StepStatus::kThinSet;
    }
    if (!soft_empty) compute_target(Vector2::Zero());
  }
  return status;
}

void BehaviorAutomaton::update_profile(VelocityProfile&& profile) { behavior_.profile = std::move(profile); }

void BehaviorAutomaton::update_profile(const VelocityProfile& profile) { behavior_.profile = profile; }

void BehaviorAutomaton::update_window(TimeWindow window) {
  window.validate("behavior '" + behavior_.name + "': update_window");
  behavior_.window = window;
}

double BehaviorAutomaton::tolerance_at(const Vector2& x) const {
  const double set_scale = std::max(behavior_.soft_set.scale(), behavior_.hard_set.scale());
  return scaled_tolerance(std::max(set_scale, std::max(std::abs(x.x()), std::abs(x.y()))));
}

Mode BehaviorAutomaton::guard(const PlanarRows& rows, const Vector2& x, Mode from) const {
  return guard_from(rows.violation(x), tolerance_at(x), from);
}

void BehaviorAutomaton::compute_target(const Vector2& x) {
  // DESIGN point 4: the center of C. Prefer C = C_s ∩ C_h so that the target
  // is safe; fall back to C_s when that intersection is empty.
  TargetScratch& scratch = target_scratch();
  const Polytope* c = &behavior_.soft_set;
  if (!viable_set_empty_) {
    scratch.set.assign_intersection(behavior_.soft_set, behavior_.hard_set);
    c = &scratch.set;
  }
  // c has every row of C_s: a bounded C_s (no d ≠ 0 with A_s d ≤ 0) leaves
  // c no recession direction either, and is_bounded() reads the rows only.
  if (soft_bounded_ || c->is_bounded()) {
    c->chebyshev_ball(scratch.ball);
    target_ = scratch.ball.center.head<2>();
  } else {
    const Vector2 p = c->project_2d(x);
    const double r_min = model_->min_reachable_radius(dt_);
    const double half = std::max(10.0 * r_min, (p - x).norm());
    // Boxes live within the coordinate range (an absurd v_max would push a
    // side past it, found by fuzz_automaton_step); p stays inside the box.
    auto clamp = [](double v) { return std::clamp(v, -kMaxCoordinate, kMaxCoordinate); };
    const Vector2 lo(clamp(std::min(p[0] - half, p[0])), clamp(std::min(p[1] - half, p[1])));
    const Vector2 hi(clamp(std::max(p[0] + half, p[0])), clamp(std::max(p[1] + half, p[1])));
    // Polytope::box(lo, hi)'s rows, built in place.
    const std::array<Eigen::Vector3d, 4> sides = {Eigen::Vector3d(1.0, 0.0, hi.x()), Eigen::Vector3d(-1.0, 0.0, -lo.x()),
                                                  Eigen::Vector3d(0.0, 1.0, hi.y()), Eigen::Vector3d(0.0, -1.0, -lo.y())};
    scratch.box.assign_halfplanes(sides);
    scratch.local.assign_intersection(*c, scratch.box);
    scratch.local.chebyshev_ball(scratch.ball);
    target_ = scratch.ball.center.head<2>();
  }
  target_valid_ = true;
}

void BehaviorAutomaton::reset(double t, const StateVector& q) {
  if (q.size() != state_size_ || !state_in_domain(t, q)) [[unlikely]]
    throw_bad_state(*model_, behavior_.name, "reset", t, q);
  const Vector2 x = RobotModel::position(q);
  mode_ = guard(soft_rows_, x, Mode::kNotViable);
  keep_stabilizer_memory({});
  rest_time_ = 0.0;
  stuck_reported_ = false;
  has_previous_ = false;
  was_reset_ = true;
  sets_jumped_ = false;
  previous_t_ = t;
  target_valid_ = target_valid_ && soft_bounded_;
}

double BehaviorAutomaton::locate_crossing(const PlanarRows& rows) const {
  // First instant s ∈ (0, dt] at which the held motion from the previous
  // sample is inside `rows` (violation ≤ 0); the end of the interval is
  // known to be inside within tolerance.
  const StateVector q0 = Eigen::Map<const Eigen::VectorXd>(previous_q_.data(), state_size_);
  const InputVector u0 = Eigen::Map<const Eigen::VectorXd>(previous_u_.data(), model_->input_size());
  auto inside_at = [&](double s) {
    const StateVector qs = model_->advance(q0, u0, s);
    return rows.violation(RobotModel::position(qs)) <= 0.0;
  };
  double lo = 0.0, hi = dt_;
  for (int k = 1; k <= kCrossingBrackets; ++k) {
    const double s = dt_ * k / kCrossingBrackets;
    if (inside_at(s)) {
      hi = s;
      break;
    }
    lo = s;
  }
  if (lo >= hi) return previous_t_ + dt_;  // inside only within the tolerance, at the end
  for (int i = 0; i < kCrossingBisections && hi - lo > 1e-13 * dt_; ++i) {
    const double mid = 0.5 * (lo + hi);
    (inside_at(mid) ? hi : lo) = mid;
  }
  return previous_t_ + hi;
}

double BehaviorAutomaton::scan_rows(const PlanarRows& rows, const Vector2& x, double reach, int& count,
                                    PathConstraint*& constraints) const {
  // One vectorized pass per set gives the largest violation (for the
  // guards); only when some facet is within reach in one period, the only
  // ones the held motion can touch, a second pass gathers them for the
  // command. Most steps have none.
  if (rows.size() == 0) return -std::numeric_limits<double>::infinity();  // the whole plane
  const double least = rows.least_slack(x);
  if (least <= reach) gather_within_reach(rows, x, reach, count, constraints);
  return -least;
}

[[gnu::noinline]] void BehaviorAutomaton::gather_within_reach(const PlanarRows& rows, const Vector2& x, double reach,
                                                              int& count, PathConstraint*& constraints) const {
  if (constraints == nullptr) {
    constraints = constraint_scratch(static_cast<std::size_t>(soft_rows_.size() + hard_rows_.size()));
  }
  rows.for_each_within(x, reach, [&](int i, double slack) {
    // A facet already crossed by rounding may not grow further, yet motion
    // along it or inwards stays allowed (turning inwards makes the arc's
    // support 0), so the robot neither creeps out nor freezes on the border.
    constraints[count++] = {Vector2(rows.a0(i), rows.a1(i)), std::max(slack, 0.0)};
  });
}

Mode BehaviorAutomaton::guard_from(double violation, double tolerance, Mode from) const {
  if (from == Mode::kNotViable) return violation <= tolerance ? Mode::kViable : Mode::kNotViable;
  return violation > kExitToleranceFactor * tolerance ? Mode::kNotViable : Mode::kViable;
}

StepResult BehaviorAutomaton::step(double t, const StateVector& q) {
  if (q.size() != state_size_ || !state_in_domain(t, q)) [[unlikely]]
    throw_bad_state(*model_, behavior_.name, "step", t, q);
  if (has_previous_) {
    if (!one_period_after(previous_t_, t, dt_)) [[unlikely]]
      throw_off_schedule(behavior_.name, previous_t_, t, dt_);
  } else if (!was_reset_) [[unlikely]] {
    throw_not_reset(behavior_.name, t);
  }
  StepResult out;
  const Vector2 x = RobotModel::position(q);
  const Mode before = mode_;
  // Planar models keep the heading at q[2]; the model's heading_sincos()
  // calls below then find it in the thread's memo (a pure function of the
  // angle: the same bits either way).
  if (q.size() >= 3) heading_sincos_through(heading_memo_, q[2]);

  // The constraints: hard facets first, then soft ones, so that z1 (hard
  // only) and z0 (both) each read one contiguous range.
  const double tolerance = tolerance_at(x);
  const double reach = model_->max_speed() * dt_ + tolerance;
  int hard_count = 0;
  PathConstraint* constraints = nullptr;  // the thread's buffer, once a facet is within reach
  out.hard_violation = scan_rows(hard_rows_, x, reach, hard_count, constraints);
  int all_count = hard_count;
  out.soft_violation = scan_rows(soft_rows_, x, reach, all_count, constraints);
  const std::span<const PathConstraint> hard_constraints(constraints, static_cast<std::size_t>(hard_count));
  const std::span<const PathConstraint> all_constraints(constraints, static_cast<std::size_t>(all_count));

  // Guards: first the motion over the previous interval, judged against the
  // set that was in force then; then the jump of the set, if any.
  const PlanarRows& motion_rows = sets_jumped_ ? previous_soft_rows_ : soft_rows_;
  const Mode after_motion =
      sets_jumped_ ? guard(previous_soft_rows_, x, before) : guard_from(out.soft_violation, tolerance, before);
  const Mode after_jump = sets_jumped_ ? guard_from(out.soft_violation, tolerance, after_motion) : after_motion;
  // A profile that throws (a user's function, or the NaN it returned)
  // leaves the automaton as it was: what the step changed before it was
  // evaluated is put back (target_ is a cache of the set's centre, valid
  // either way).
  const bool jumped = sets_jumped_, target_was_valid = target_valid_;
  try {
    mode_ = after_jump;
    if (mode_ != before) {
      out.status |= mode_ == Mode::kViable ? StepStatus::kEnteredSet : StepStatus::kLeftSet;
      if (sets_jumped_ && after_jump != after_motion) {
        out.event_time = jump_time_;
      } else if (has_previous_ && mode_ == Mode::kViable) {
        out.event_time = locate_crossing(motion_rows);
      } else {
        out.event_time = t;
      }
      if (mode_ == Mode::kNotViable) target_valid_ = target_valid_ && soft_bounded_;
    }
    sets_jumped_ = false;

    if (!behavior_.window.contains(t)) {
      out.status |= StepStatus::kOutsideWindow;
      out.u = model_->stop_input(q);
    } else if (viable_set_empty_) {
      out.status |= StepStatus::kEmptySet;
      if (hard_set_empty_) {
        out.u = model_->stop_input(q);
      } else {
        out.u = model_->nearest_admissible_input(q, behavior_.profile.evaluate(t, q), dt_, hard_constraints).u;
        if (!command_finite(out.u)) [[unlikely]]
          throw_bad_command(behavior_, t, q, out.u);
      }
    } else if (mode_ == Mode::kViable) {
      const StateVector p = behavior_.profile.evaluate(t, q);
      // No facet within reach (most steps): the projection itself, which
      // nearest_admissible_input() would return too, without its set-up.
      assign_small(out.u, all_constraints.empty() ? model_->project_velocity(q, p)
                                                  : model_->nearest_admissible_input(q, p, dt_, all_constraints).u);
      if (!command_finite(out.u)) [[unlikely]]
        throw_bad_command(behavior_, t, q, out.u);
      // DESIGN point 5: at rest in z0 while the profile asks for motion. The
      // robot's own speed first: it is cheaper, and almost always decides.
      if (model_->speed(q, out.u) <= options_.rest_speed && p.norm() > options_.rest_speed) {
        rest_time_ += dt_;
        if (rest_time_ >= options_.stuck_time * (1.0 - 1e-12) && !stuck_reported_) {
          stuck_reported_ = true;
          out.status |= StepStatus::kStuck;
        }
      } else {
        rest_time_ = 0.0;
        stuck_reported_ = false;
      }
    } else {
      if (!target_valid_) compute_target(x);
      // Kept only once the command is known to be finite: a step that
      // throws leaves the memory as it was.
      StabilizerMemory memory = stabilizer_memory();
      const InputVector u_stab = model_->stabilizing_input(q, target_, set_velocity_, dt_, memory);
      out.u = hard_constraints.empty()
                  ? u_stab
                  : model_->nearest_admissible_input(q, model_->velocity(q, u_stab), dt_, hard_constraints).u;
      if (!command_finite(out.u)) [[unlikely]]
        throw_bad_command(behavior_, t, q, out.u);
      keep_stabilizer_memory(memory);
      rest_time_ = 0.0;
      stuck_reported_ = false;
    }
    if (mode_ == Mode::kViable) keep_stabilizer_memory({});
    out.mode = mode_;

    has_previous_ = true;
    previous_t_ = t;
    std::copy_n(q.data(), state_size_, previous_q_.data());
    std::copy_n(out.u.data(), out.u.size(), previous_u_.data());
    return out;
  } catch (...) {
    mode_ = before;
    sets_jumped_ = jumped;
    target_valid_ = target_was_valid;
    throw;
  }
}

}  // namespace viabot
