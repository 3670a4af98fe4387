#include "viabot/behavior/behavior_automaton.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "support/random.hpp"
#include "viabot/core/error.hpp"
#include "viabot/models/unicycle.hpp"

namespace viabot {
namespace {

using testing::Random;

StateVector pose(double x, double y, double theta) {
  StateVector q(3);
  q << x, y, theta;
  return q;
}

Behavior behavior_in(Polytope set, VelocityProfile profile, std::string name = "b") {
  Behavior b;
  b.name = std::move(name);
  b.soft_set = std::move(set);
  b.profile = std::move(profile);
  return b;
}

VelocityProfile elliptic() { return VelocityProfile::sum({VelocityProfile::forward(), VelocityProfile::turn_left()}); }

// The largest amount by which the held motion from q under u leaves `set`
// beyond max(bᵢ, aᵢ·x(0)), checked two independent ways: analytically with
// the model's path_support, and on a sub-grid of exact positions.
struct Exit {
  double analytic = 0.0;
  double sampled = 0.0;
};
Exit exit_over_interval(const RobotModel& model, const Polytope& set, const StateVector& q, const InputVector& u,
                        double dt, int grid = 32) {
  Exit e;
  const Vector2 x0 = RobotModel::position(q);
  for (int i = 0; i < set.num_facets(); ++i) {
    const Vector2 a(set.A()(i, 0), set.A()(i, 1));
    const double start = a.dot(x0);
    const double bound = std::max(set.b()[i], start);
    e.analytic = std::max(e.analytic, start + model.path_support(q, u, dt, a) - bound);
  }
  for (int k = 1; k <= grid; ++k) {
    const Vector2 x = RobotModel::position(model.advance(q, u, dt * k / grid));
    for (int i = 0; i < set.num_facets(); ++i) {
      const double start = set.A()(i, 0) * x0.x() + set.A()(i, 1) * x0.y();
      const double bound = std::max(set.b()[i], start);
      e.sampled = std::max(e.sampled, set.A()(i, 0) * x.x() + set.A()(i, 1) * x.y() - bound);
    }
  }
  return e;
}

Polytope random_polygon(Random& rng, const Vector2& around, double size) {
  if (rng.coin()) {
    const int facets = rng.integer(3, 20);
    const double radius = size * rng.uniform(0.3, 1.0);
    const Vector2 center = around + rng.point(0.1 * size);
    return Polytope::regular_polygon(facets, radius, center, rng.uniform(0, 2 * std::numbers::pi));
  }
  std::vector<Vector2> pts;
  const int n = rng.integer(4, 12);
  for (int i = 0; i < n; ++i) pts.push_back(around + rng.point(size));
  return Polytope::convex_hull(pts);
}

VelocityProfile random_profile(Random& rng) {
  std::vector<VelocityProfile> parts;
  if (rng.coin(0.8)) parts.push_back(VelocityProfile::forward().scaled(rng.uniform(-0.5, 2.0)));
  if (rng.coin(0.6)) parts.push_back(VelocityProfile::turn_left().scaled(rng.uniform(-2.0, 2.0)));
  if (rng.coin(0.3)) {
    StateVector c(3);
    c << rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1);
    parts.push_back(VelocityProfile::constant(c));
  }
  if (parts.empty()) parts.push_back(VelocityProfile::forward());
  return VelocityProfile::sum(parts);
}

// A point inside `set`, drawn between its Chebyshev center and the border.
Vector2 random_interior_point(Random& rng, const Polytope& set) {
  const auto ball = set.chebyshev_ball();
  const Vector2 c = ball.center.head<2>();
  for (int attempt = 0; attempt < 100; ++attempt) {
    const Vector2 dir{std::cos(rng.uniform(0, 7)), std::sin(rng.uniform(0, 7))};
    // Walk towards the border: a fraction near 1 puts the start on it.
    double lo = 0, hi = 1e3;
    for (int i = 0; i < 80; ++i) {
      const double mid = 0.5 * (lo + hi);
      (set.max_violation(c + mid * dir) <= 0 ? lo : hi) = mid;
    }
    const double f = rng.coin(0.3) ? 1.0 : rng.unit();
    const Vector2 x = c + f * lo * dir;
    if (set.max_violation(x) <= 0) return x;
  }
  return c;
}

// Prop. 2 made sampled-data: a unicycle in C and in z0 at a sample stays in
// C at every instant of the following interval. Random polygons, starts
// (a third of them on the border), headings, profiles and dt in [1e-3, 0.2].
void check_sampled_data_viability(std::uint64_t seed, const Vector2& where, int trajectories, int steps,
                                  long& intervals) {
  Random rng(seed);
  for (int trial = 0; trial < trajectories; ++trial) {
    SCOPED_TRACE("seed " + std::to_string(seed) + " trajectory " + std::to_string(trial));
    const Unicycle model{rng.uniform(0.05, 2.0), rng.uniform(0.2, 4.0)};
    const double dt = rng.log_uniform(1e-3, 0.2);
    const Polytope set = random_polygon(rng, where, rng.uniform(0.2, 2.0));
    if (set.chebyshev_ball().radius < model.min_reachable_radius(dt)) continue;
    BehaviorAutomaton automaton(model, behavior_in(set, random_profile(rng)), dt);
    StateVector q(3);
    const Vector2 x0 = random_interior_point(rng, set);
    q << x0.x(), x0.y(), rng.uniform(-std::numbers::pi, std::numbers::pi);
    automaton.reset(0.0, q);
    ASSERT_EQ(automaton.mode(), Mode::kViable);
    for (int k = 0; k < steps; ++k) {
      const StepResult r = automaton.step(k * dt, q);
      ASSERT_EQ(r.mode, Mode::kViable) << "left z0 at step " << k;
      ASSERT_TRUE(model.input_set().contains(r.u, 1e-12));
      const Exit e = exit_over_interval(model, set, q, r.u, dt);
      ASSERT_LE(e.analytic, 1e-9) << "step " << k;
      ASSERT_LE(e.sampled, 1e-9) << "step " << k;
      q = model.advance(q, r.u, dt);
      ++intervals;
    }
    // Never more than rounding outside, at the end either.
    EXPECT_LE(set.max_violation(RobotModel::position(q)), 1e-9);
  }
}

// Two automata of one behavior, reset alike at t = 0: after a refusal the
// tested one must step as the fresh one does (a refusal changes nothing).
struct RingTwins {
  Unicycle model{0.2, 1.0};
  Behavior behavior;
  BehaviorAutomaton tested, fresh;
  StateVector q = pose(0.1, 0.2, 0.3);
  explicit RingTwins(VelocityProfile profile = elliptic())
      : behavior(behavior_in(Polytope::regular_polygon(8, 1.0), std::move(profile), "ring")),
        tested(model, behavior, 0.1),
        fresh(model, behavior, 0.1) {
    tested.reset(0.0, q);
    fresh.reset(0.0, q);
  }
  // Steps k = first … first + count − 1 of both, at t = 0.1·k, moving q.
  void expect_steps_alike(int first, int count) {
    for (int k = first; k < first + count; ++k) {
      const StepResult got = tested.step(0.1 * k, q), want = fresh.step(0.1 * k, q);
      ASSERT_EQ(got.u, want.u) << "step " << k;
      ASSERT_EQ(got.mode, want.mode) << "step " << k;
      ASSERT_EQ(got.status, want.status) << "step " << k;
      q = model.advance(q, got.u, 0.1);
    }
  }
};

// What a call throws as a BehaviorError, or "no error".
template <class Call>
std::string behavior_refusal(Call&& call) {
  try {
    call();
  } catch (const BehaviorError& e) {
    return e.what();
  }
  return "no error";
}

// A state with a NaN or an infinity, a time that is not finite, or a state
// of the wrong size is refused, not judged: a NaN position compares false
// with every facet and was called inside its set (mode z0, a command to
// hold). The refusal changes nothing: the next good step is the one a fresh
// automaton takes.
TEST(BehaviorAutomaton, AStateThatIsNotFiniteIsRefusedAndChangesNothing) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  RingTwins twins;
  StateVector too_long(4);
  too_long << 0.1, 0.2, 0.3, 0.0;
  const std::vector<std::pair<double, StateVector>> bad = {
      {0.0, pose(nan, 0.2, 0.3)}, {0.0, pose(0.1, inf, 0.3)}, {0.0, pose(0.1, 0.2, nan)},
      {nan, pose(0.1, 0.2, 0.3)}, {inf, pose(0.1, 0.2, 0.3)}, {0.0, too_long}};
  for (const auto& entry : bad) {
    const double t = entry.first;  // not a structured binding: clang 14 cannot capture one
    const StateVector& q = entry.second;
    for (const bool reset : {false, true}) {
      const std::string what = behavior_refusal([&] {
        if (reset) {
          twins.tested.reset(t, q);
        } else {
          twins.tested.step(t, q);
        }
      });
      EXPECT_EQ(what.rfind("behavior 'ring': ", 0), 0u) << what;
      EXPECT_NE(what.find("the state must be 3 finite numbers and the time finite"), std::string::npos) << what;
    }
  }
  twins.expect_steps_alike(0, 50);
}

// A position beyond the coordinate range is refused as a NaN is: the
// tolerances are scaled to coordinates within it, and a robot 1e12 m out
// left its set by 4e-5 m in z0. The edge itself, and the rounding of a
// motion that ends on it, are accepted. A step before any reset() is
// refused too (its guards had no initial mode to start from, and reported
// a robot that was never in its set as leaving it).
TEST(BehaviorAutomaton, APositionBeyondTheRangeOrAStepBeforeResetIsRefused) {
  RingTwins twins;
  for (const StateVector& q : {pose(1e6 + 1e-5, 0.0, 0.0), pose(0.0, -1e12, 0.0), pose(1e300, 1e300, 0.0)}) {
    for (const bool reset : {false, true}) {
      const std::string what = behavior_refusal([&] {
        if (reset) {
          twins.tested.reset(0.0, q);
        } else {
          twins.tested.step(0.0, q);
        }
      });
      EXPECT_EQ(what.rfind(reset ? "behavior 'ring': reset: the position must lie within [-1e6, 1e6] m in x and y"
                                 : "behavior 'ring': step: the position must lie within [-1e6, 1e6] m in x and y",
                           0),
                0u)
          << what;
    }
  }
  twins.expect_steps_alike(0, 20);
  BehaviorAutomaton edge(twins.model, twins.behavior, 0.1);
  EXPECT_NO_THROW(edge.reset(0.0, pose(1e6 + 5e-10, -1e6, 0.0)));
  EXPECT_NO_THROW(edge.step(0.0, pose(1e6 + 5e-10, -1e6, 0.0)));

  BehaviorAutomaton never_reset(twins.model, twins.behavior, 0.1), reset_first(twins.model, twins.behavior, 0.1);
  EXPECT_EQ(behavior_refusal([&] { never_reset.step(0.0, twins.q); }),
            "behavior 'ring': step: at t = 0 s, before any reset(t, q): reset() sets the initial mode from the "
            "robot's state, which the first step's guards start from");
  never_reset.reset(0.0, twins.q);
  reset_first.reset(0.0, twins.q);
  EXPECT_EQ(never_reset.step(0.0, twins.q).u, reset_first.step(0.0, twins.q).u);
}

// Terms that each are finite can add up to an infinity (weights near the
// largest double), whose projection is NaN: the step refuses to return that
// command, naming the profile's value, and changes nothing (it used to
// return u = (nan, nan) in mode viable).
TEST(BehaviorAutomaton, ACommandThatIsNotFiniteIsRefusedAndChangesNothing) {
  RingTwins twins;
  twins.expect_steps_alike(0, 5);
  // (inf, -inf, 0): v = p_x cos θ + p_y sin θ is inf − inf.
  const VelocityProfile huge = VelocityProfile::constant(pose(1e308, -1e308, 0.0));
  const VelocityProfile overflowing = VelocityProfile::sum({huge, huge.scaled(0.9)});
  twins.tested.update_profile(overflowing);
  const std::string what = behavior_refusal([&] { twins.tested.step(0.5, twins.q); });
  EXPECT_EQ(what.rfind("behavior 'ring': step at t = 0.5 s: the command is not finite (u = (", 0), 0u) << what;
  EXPECT_NE(what.find("); its profile gives (inf, -inf, 0) at q = ("), std::string::npos) << what;
  twins.tested.update_profile(twins.behavior.profile);
  twins.expect_steps_alike(5, 40);
}

// A user's profile that returns a NaN, an infinity or the wrong number of
// entries is refused by name (the NaN used to become the command), and a
// step whose profile throws leaves the automaton as it was: the set jump
// it was about to report is reported by the next step, as by a twin that
// never met the fault.
TEST(BehaviorAutomaton, AProfileThatFailsIsRefusedAndTheStepChangesNothing) {
  auto fault = std::make_shared<int>(0);  // 0: none; 1: a NaN; 2: two entries; 3: a throw of its own
  RingTwins twins(VelocityProfile::callable("wobble", [fault](double t, const StateVector& q) {
    if (*fault == 3) throw std::runtime_error("the user's own failure");
    StateVector p(*fault == 2 ? 2 : 3);
    p << 0.1 * std::cos(t), 0.1 * std::sin(t), 0.5;
    if (*fault == 2) p.conservativeResize(2);
    if (*fault == 1) p[1] = std::numeric_limits<double>::quiet_NaN();
    (void)q;
    return p;
  }));
  // The set jumps away (both leave it), then back: the step at t = 0.6 s
  // enters by the jump, in z0, where the profile is evaluated.
  twins.expect_steps_alike(0, 5);
  const Polytope away = Polytope::regular_polygon(8, 1.0, Vector2(5.0, 0.0));
  twins.tested.update_sets(away, Polytope(2), 0.5);
  twins.fresh.update_sets(away, Polytope(2), 0.5);
  twins.expect_steps_alike(5, 1);
  twins.tested.update_sets(twins.behavior.soft_set, Polytope(2), 0.6);
  twins.fresh.update_sets(twins.behavior.soft_set, Polytope(2), 0.6);
  for (const int kind : {1, 2, 3}) {
    *fault = kind;
    try {
      twins.tested.step(0.6, twins.q);
      ADD_FAILURE() << "no error for fault " << kind;
    } catch (const BehaviorError& e) {
      const std::string what = e.what();
      EXPECT_NE(kind, 3) << what;
      EXPECT_EQ(what.rfind("velocity profile 'wobble' returned (", 0), 0u) << what;
      EXPECT_NE(what.find(kind == 1 ? "; every entry must be finite" : "; it must return 3 numbers"),
                std::string::npos)
          << what;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(kind, 3) << e.what();
    }
  }
  *fault = 0;
  const StepResult got = twins.tested.step(0.6, twins.q), want = twins.fresh.step(0.6, twins.q);
  EXPECT_TRUE(want.has(StepStatus::kEnteredSet));
  EXPECT_EQ(want.event_time, 0.6);
  EXPECT_EQ(got.status, want.status);
  EXPECT_EQ(got.event_time, want.event_time);
  EXPECT_EQ(got.u, want.u);
  twins.q = twins.model.advance(twins.q, got.u, 0.1);
  twins.expect_steps_alike(7, 40);
}

// A step's command is held for dt, so steps come every dt: a step at the
// same time, earlier, or after a gap is refused (by name, with the times)
// and changes nothing; reset() starts the schedule again at any time. The
// schedule's tolerance covers the rounding of k·dt and of summed periods.
TEST(BehaviorAutomaton, StepsComeEveryControlPeriod) {
  RingTwins twins;
  twins.expect_steps_alike(0, 1);
  for (const double t : {0.0, -0.1, 0.05, 0.2, 0.1 + 1e-6, 1e7, 0.1 * (1 - 1e-8)}) {
    const std::string what = behavior_refusal([&] { twins.tested.step(t, twins.q); });
    EXPECT_EQ(what.rfind("behavior 'ring': step: the step at t = ", 0), 0u) << "t = " << t << ": " << what;
    EXPECT_NE(what.find(" s is not one control period after the previous one at t = 0 s (dt = 0.1 s)"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("reset(t, q)"), std::string::npos) << what;
  }
  twins.expect_steps_alike(1, 49);
  // After a gap, reset() and go on from there.
  twins.tested.reset(100.0, twins.q);
  EXPECT_NO_THROW(twins.tested.step(100.0, twins.q));
  EXPECT_NO_THROW(twins.tested.step(100.1, twins.q));
  // Times as a caller makes them: k·dt, or dt added up, far from t = 0 too.
  for (const double start : {0.0, 1e6}) {
    BehaviorAutomaton product(twins.model, twins.behavior, 0.01), sum(twins.model, twins.behavior, 0.01);
    product.reset(start, twins.q);
    sum.reset(start, twins.q);
    double t = start;
    for (int k = 0; k < 20000; ++k, t += 0.01) {
      ASSERT_NO_THROW(product.step(start + 0.01 * k, twins.q)) << "k = " << k;
      ASSERT_NO_THROW(sum.step(t, twins.q)) << "k = " << k;
    }
  }
}

// The supervisor's updates refuse what the constructor would: a set that
// is not planar (it used to stop the process on an internal assertion), a
// time or a set velocity that is not finite (a NaN jump time would have
// become an event's time), a window that is invalid or empty. Each refusal
// names the behavior and leaves the automaton as it was.
TEST(BehaviorAutomaton, AnUpdateItCannotUseIsRefusedAndChangesNothing) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  RingTwins twins;
  BehaviorAutomaton& automaton = twins.tested;
  const Polytope square = Polytope::box(Vector2(-2, -2), Vector2(2, 2));
  const Polytope cube = Polytope::box(Vector::Zero(3), Vector::Ones(3));
  EXPECT_EQ(behavior_refusal([&] { automaton.update_sets(cube, Polytope(2), 0.0); }),
            "behavior 'ring': update_sets: the sets must be planar (dimension 2), got dimensions 3 and 2");
  EXPECT_EQ(behavior_refusal([&] { automaton.update_sets(square, cube, 0.0); }),
            "behavior 'ring': update_sets: the sets must be planar (dimension 2), got dimensions 2 and 3");
  EXPECT_EQ(behavior_refusal([&] { automaton.update_sets(square, Polytope(2), nan); }),
            "behavior 'ring': update_sets: the time and the sets' velocity must be finite (got t = nan, velocity "
            "(0, 0))");
  EXPECT_EQ(behavior_refusal([&] { automaton.update_sets(square, Polytope(2), 0.0, Vector2(0.5, -inf)); }),
            "behavior 'ring': update_sets: the time and the sets' velocity must be finite (got t = 0, velocity "
            "(0.5, -inf))");
  EXPECT_EQ(behavior_refusal([&] { automaton.update_window({nan, 1.0}); }),
            "behavior 'ring': update_window: time window [nan, 1] is invalid; allowed: t0 finite or -inf, t1 finite "
            "or +inf");
  EXPECT_EQ(behavior_refusal([&] { automaton.update_window({2.0, 1.0}); }),
            "behavior 'ring': update_window: time window [2, 1] is empty; t0 <= t1 is required");
  EXPECT_EQ(automaton.behavior().soft_set, twins.behavior.soft_set);
  EXPECT_EQ(automaton.behavior().window, twins.behavior.window);
  twins.expect_steps_alike(0, 30);
  EXPECT_EQ(behavior_refusal([&] { automaton.update_window({3.0, inf}); }), "no error");
  EXPECT_EQ(behavior_refusal([&] { automaton.update_sets(square, Polytope(2), 3.0, Vector2(0.1, 0)); }), "no error");
}

TEST(SampledDataViability, RandomPolygonsNearTheOrigin) {
  long intervals = 0;
  check_sampled_data_viability(1001, Vector2(0, 0), 1400, 50, intervals);
  std::printf("sampled-data viability: %ld intervals checked near the origin\n", intervals);
  EXPECT_GT(intervals, 50000);
}

TEST(SampledDataViability, RandomPolygonsTenKilometresAway) {
  long intervals = 0;
  check_sampled_data_viability(1002, Vector2(1e4, -1e4), 500, 50, intervals);
  std::printf("sampled-data viability: %ld intervals checked at 1e4 m\n", intervals);
  EXPECT_GT(intervals, 15000);
}

TEST(Proposition1, FromAnInteriorStartWithNonZeroProfileTheRobotMoves) {
  Random rng(2002);
  int moved_cases = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    SCOPED_TRACE("seed 2002 trial " + std::to_string(trial));
    const Unicycle model{rng.uniform(0.05, 2.0), rng.uniform(0.2, 4.0)};
    const double dt = rng.log_uniform(1e-3, 0.2);
    const Polytope set = random_polygon(rng, Vector2::Zero(), 1.0);
    if (set.chebyshev_ball().radius < model.min_reachable_radius(dt)) continue;
    const auto ball = set.chebyshev_ball();
    StateVector q = pose(ball.center[0], ball.center[1], rng.uniform(-3, 3));
    BehaviorAutomaton automaton(model, behavior_in(set, random_profile(rng)), dt);
    automaton.reset(0, q);
    const StepResult r = automaton.step(0, q);
    // p ≠ 0 in the sense that matters: its projection onto F(q, U) is not
    // zero (a profile pointing backwards is not realizable by a unicycle).
    const StateVector p = automaton.behavior().profile.evaluate(0, q);
    const StateVector realizable = model.velocity(q, model.project_velocity(q, p));
    if (realizable.norm() < 1e-6) continue;
    ++moved_cases;
    EXPECT_GT(model.velocity(q, r.u).norm(), 0.0);
    // From the Chebyshev center, the command is the projection itself.
    EXPECT_EQ((model.velocity(q, r.u) - realizable).norm(), 0.0);
  }
  EXPECT_GT(moved_cases, 1500);
}

TEST(Proposition2, ZeroSolutionsStayInCOverLongRuns) {
  // The paper's first simulation, run for long: the robot never leaves.
  const Unicycle model(0.1, 1.0);
  const Polytope set = Polytope::regular_polygon(15, 0.3);
  BehaviorAutomaton automaton(model, behavior_in(set, elliptic()), 0.01);
  StateVector q = pose(0.0, 0.0, 0.0);
  automaton.reset(0, q);
  double worst = -1;
  for (int k = 0; k < 20000; ++k) {
    const StepResult r = automaton.step(k * 0.01, q);
    ASSERT_EQ(r.mode, Mode::kViable);
    worst = std::max(worst, exit_over_interval(model, set, q, r.u, 0.01, 8).sampled);
    q = model.advance(q, r.u, 0.01);
  }
  EXPECT_LE(worst, 1e-12);
}

TEST(Fig4, EntersThroughTheInactiveControllerThenNeverLeaves) {
  const Unicycle model(0.1, 1.0);
  const Polytope set = Polytope::regular_polygon(15, 0.3);
  BehaviorAutomaton automaton(model, behavior_in(set, elliptic(), "elliptic"), 0.01);
  StateVector q = pose(0.6, 0.4, 0.0);
  automaton.reset(0, q);
  ASSERT_EQ(automaton.mode(), Mode::kNotViable);
  double entered = -1;
  int on_border = 0, interior_after_border = 0;
  bool seen_border = false;
  for (int k = 0; k < 6000; ++k) {
    const double t = k * 0.01;
    const StepResult r = automaton.step(t, q);
    if (r.has(StepStatus::kEnteredSet)) {
      ASSERT_LT(entered, 0) << "entered twice";
      entered = r.event_time;
      EXPECT_GT(entered, t - 0.01);
      EXPECT_LE(entered, t);
    }
    if (entered >= 0) {
      ASSERT_EQ(r.mode, Mode::kViable) << "left the set at t = " << t;
      EXPECT_LE(exit_over_interval(model, set, q, r.u, 0.01, 8).sampled, 1e-12);
      if (r.soft_violation > -1e-9) {
        ++on_border;
        seen_border = true;
      } else if (seen_border && r.soft_violation < -1e-3) {
        ++interior_after_border;
      }
    }
    q = model.advance(q, r.u, 0.01);
  }
  EXPECT_GT(entered, 0);
  EXPECT_GT(on_border, 10) << "it should slide along the border";
  EXPECT_GT(interior_after_border, 10) << "and move back into the interior";
}

TEST(CrossingTime, StraightRunIntoTheSetIsDOverV) {
  // The set is straight ahead: the stabilizer drives in a straight line
  // (α = 0, ω = 0), and the crossing of x = 0 inside the interval [t_k,
  // t_k + dt] is t_k + d_k / v_k.
  const Unicycle model(0.5, 1.0);
  const Polytope set = Polytope::box(Vector2(0, -0.5), Vector2(1, 0.5));
  for (double start : {-0.3, -0.123456789, -1.7}) {
    for (double dt : {0.01, 0.05, 0.2}) {
      SCOPED_TRACE("start " + std::to_string(start) + " dt " + std::to_string(dt));
      BehaviorAutomaton automaton(model, behavior_in(set, VelocityProfile::forward()), dt);
      StateVector q = pose(start, 0.0, 0.0);
      automaton.reset(0, q);
      StateVector q_prev = q;
      InputVector u_prev;
      double t_prev = 0;
      bool found = false;
      for (int k = 0; k < 100000 && !found; ++k) {
        const double t = k * dt;
        const StepResult r = automaton.step(t, q);
        if (r.has(StepStatus::kEnteredSet)) {
          ASSERT_EQ(q_prev[1], 0.0);
          const double expected = t_prev + (0.0 - q_prev[0]) / u_prev[0];
          EXPECT_NEAR(r.event_time, expected, 1e-9);
          found = true;
        }
        q_prev = q;
        u_prev = r.u;
        t_prev = t;
        q = model.advance(q, r.u, dt);
      }
      EXPECT_TRUE(found);
    }
  }
}

TEST(InactiveLaw, ReachesAnyBoundedSetAtLeastTheMinimumRadius) {
  Random rng(3003);
  int reached = 0;
  for (int trial = 0; trial < 300; ++trial) {
    SCOPED_TRACE("seed 3003 trial " + std::to_string(trial));
    const Unicycle model{rng.uniform(0.1, 1.0), rng.uniform(0.5, 3.0)};
    const double dt = rng.log_uniform(1e-3, 0.1);
    const double r_min = model.min_reachable_radius(dt);
    const double radius = r_min * rng.log_uniform(1.0, 1e4);
    const int facets = rng.integer(3, 16);
    const Vector2 center = rng.point(2.0);
    const Polytope set =
        Polytope::regular_polygon(facets, radius / std::cos(std::numbers::pi / 3), center, rng.uniform(0, 6));
    if (set.chebyshev_ball().radius < r_min) continue;
    BehaviorAutomaton automaton(model, behavior_in(set, VelocityProfile::forward()), dt);
    const double x0 = rng.uniform(-3, 3), y0 = rng.uniform(-3, 3), theta0 = rng.uniform(-3, 3);
    StateVector q = pose(x0, y0, theta0);
    automaton.reset(0, q);
    bool in = automaton.mode() == Mode::kViable;
    const int max_steps = static_cast<int>(600.0 / dt);
    for (int k = 0; k < max_steps && !in; ++k) {
      const StepResult r = automaton.step(k * dt, q);
      in = r.mode == Mode::kViable;
      q = model.advance(q, r.u, dt);
    }
    EXPECT_TRUE(in);
    reached += in;
  }
  EXPECT_GT(reached, 250);
}

TEST(InactiveLaw, RefusesSetsThinnerThanTheMinimum) {
  const Unicycle model(0.1, 1.0);
  const double dt = 0.01;
  const double r_min = model.min_reachable_radius(dt);
  const Polytope thin = Polytope::box(Vector2(0, 0), Vector2(1, r_min));  // Chebyshev radius r_min / 2
  try {
    BehaviorAutomaton automaton(model, behavior_in(thin, VelocityProfile::forward(), "slit"), dt);
    FAIL();
  } catch (const BehaviorError& e) {
    EXPECT_NE(std::string(e.what()).find("behavior 'slit': its set is too thin to be reached"), std::string::npos)
        << e.what();
  }
  // A set of zero width: geometry represents it, a behavior refuses it.
  const Polytope segment = Polytope::box(Vector2(0, 0), Vector2(1, 0));
  EXPECT_FALSE(segment.is_empty());
  EXPECT_THROW(BehaviorAutomaton(model, behavior_in(segment, VelocityProfile::forward()), dt), BehaviorError);
}

TEST(HardSets, HoldInTheNotViableMode) {
  // The soft set lies beyond a wall; the hard set is the robot's side of the
  // wall. In z1 the stabilizer heads for the soft set, but never crosses.
  Random rng(4004);
  long checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    SCOPED_TRACE("seed 4004 trial " + std::to_string(trial));
    const Unicycle model{rng.uniform(0.1, 1.0), rng.uniform(0.5, 3.0)};
    const double dt = rng.log_uniform(1e-3, 0.05);
    const double angle = rng.uniform(-3, 3);
    const Vector2 n(std::cos(angle), std::sin(angle));
    const double wall = rng.uniform(-0.5, 0.5);
    const Eigen::Vector3d row(n.x(), n.y(), wall);  // hard: n·x <= wall
    // The soft set straddles the wall, so its safe part (the target's set)
    // lies right beside it, and the unicycle's arcs towards it graze the wall.
    Behavior b = behavior_in(Polytope::regular_polygon(8, 0.3, (wall + 0.05) * n), VelocityProfile::forward());
    b.hard_set = Polytope::from_halfplanes(std::span<const Eigen::Vector3d>(&row, 1));
    if (b.viable_set().is_empty() || b.soft_set.chebyshev_ball().radius < model.min_reachable_radius(dt)) continue;
    BehaviorAutomaton automaton(model, b, dt);
    StateVector q = pose(0, 0, rng.uniform(-3, 3));
    const double depth = rng.uniform(0.0, 0.1), along = rng.uniform(-1, 1);
    const Vector2 start = (wall - depth) * n + along * Vector2(-n.y(), n.x());
    q[0] = start.x();
    q[1] = start.y();
    automaton.reset(0, q);
    for (int k = 0; k < 400; ++k) {
      const StepResult r = automaton.step(k * dt, q);
      const Exit e = exit_over_interval(model, b.hard_set, q, r.u, dt);
      ASSERT_LE(e.sampled, 1e-9) << "step " << k << " mode " << to_string(r.mode);
      ASSERT_LE(e.analytic, 1e-9);
      q = model.advance(q, r.u, dt);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100000);
}

TEST(Degenerate, StartExactlyOnAVertex) {
  const Unicycle model(0.2, 1.0);
  const Polytope set = Polytope::regular_polygon(5, 0.5);
  const Vector2 vertex(0.5, 0.0);
  for (double heading : {0.0, 0.5, 1.0, 2.0, 3.14159, -1.0}) {
    BehaviorAutomaton automaton(model, behavior_in(set, elliptic()), 0.05);
    StateVector q = pose(vertex.x(), vertex.y(), heading);
    automaton.reset(0, q);
    EXPECT_EQ(automaton.mode(), Mode::kViable);
    for (int k = 0; k < 200; ++k) {
      const StepResult r = automaton.step(k * 0.05, q);
      ASSERT_EQ(r.mode, Mode::kViable);
      ASSERT_LE(exit_over_interval(model, set, q, r.u, 0.05).sampled, 1e-12);
      q = model.advance(q, r.u, 0.05);
    }
  }
}

TEST(Degenerate, TinyTurnRate) {
  // A profile with ω* = 1e-8: the arc is all but a segment.
  const Unicycle model(1.0, 1.0);
  const Polytope set = Polytope::box(Vector2(-1, -1), Vector2(1, 1));
  StateVector c(3);
  c << 0, 0, 1e-8;
  BehaviorAutomaton automaton(model, behavior_in(set, VelocityProfile::sum({VelocityProfile::forward(),
                                                                             VelocityProfile::constant(c)})),
                              0.01);
  StateVector q = pose(0.99, 0.0, 0.0);
  automaton.reset(0, q);
  for (int k = 0; k < 500; ++k) {
    const StepResult r = automaton.step(k * 0.01, q);
    ASSERT_LE(exit_over_interval(model, set, q, r.u, 0.01).sampled, 1e-12);
    q = model.advance(q, r.u, 0.01);
  }
}

TEST(Degenerate, ParallelFacetsStrip) {
  const Unicycle model(0.5, 2.0);
  const Eigen::Vector3d rows[] = {{0, 1, 0.1}, {0, -1, 0.1}, {0, 1, 0.1}};  // a strip, one row repeated
  const Polytope strip = Polytope::from_halfplanes(rows);
  BehaviorAutomaton automaton(model, behavior_in(strip, elliptic()), 0.02);
  StateVector q = pose(0, 0, 0.3);
  automaton.reset(0, q);
  for (int k = 0; k < 2000; ++k) {
    const StepResult r = automaton.step(k * 0.02, q);
    ASSERT_EQ(r.mode, Mode::kViable);
    ASSERT_LE(exit_over_interval(model, strip, q, r.u, 0.02).sampled, 1e-12);
    q = model.advance(q, r.u, 0.02);
  }
}

TEST(Degenerate, TangentHeadingOnTheBorderTurningOutward) {
  // On the top facet y = 1 heading along it (+x), with a profile that turns
  // left, i.e. outward (up): the arc would leave at once, so it must not be
  // taken.
  const Unicycle model(0.5, 2.0);
  const Polytope set = Polytope::box(Vector2(-5, -5), Vector2(5, 1));
  const auto outward = VelocityProfile::sum({VelocityProfile::forward(), VelocityProfile::turn_left()});
  BehaviorAutomaton automaton(model, behavior_in(set, outward), 0.1);
  StateVector q = pose(0, 1, 0);
  automaton.reset(0, q);
  const StepResult r = automaton.step(0, q);
  EXPECT_EQ(r.mode, Mode::kViable);
  EXPECT_LE(exit_over_interval(model, set, q, r.u, 0.1).analytic, 1e-15);
  const bool stopped_or_inward = r.u[0] == 0.0 || r.u[1] <= 0.0;
  EXPECT_TRUE(stopped_or_inward) << "v " << r.u[0] << " w " << r.u[1];
}

TEST(Degenerate, HeadingStraightOutWithPureForwardProfileStopsAndIsStuck) {
  // DESIGN point 5: only the trivial trajectory is viable.
  const Unicycle model(0.5, 2.0);
  const Polytope set = Polytope::box(Vector2(-1, -1), Vector2(1, 1));
  AutomatonOptions options;
  options.stuck_time = 0.5;
  BehaviorAutomaton automaton(model, behavior_in(set, VelocityProfile::forward()), 0.1, options);
  StateVector q = pose(1, 0, 0);
  automaton.reset(0, q);
  int stuck_reports = 0;
  double stuck_at = -1;
  for (int k = 0; k < 20; ++k) {
    const StepResult r = automaton.step(k * 0.1, q);
    EXPECT_EQ(r.u[0], 0.0);
    if (r.has(StepStatus::kStuck)) {
      ++stuck_reports;
      stuck_at = k * 0.1;
    }
    q = model.advance(q, r.u, 0.1);
  }
  EXPECT_EQ(stuck_reports, 1);
  EXPECT_NEAR(stuck_at, 0.4, 1e-12);  // the fifth step at rest completes 0.5 s
  EXPECT_TRUE(automaton.is_stuck());
  EXPECT_EQ(q[0], 1.0);
}

TEST(TimeWindow, OutsideItsWindowTheRobotStops) {
  const Unicycle model(0.5, 2.0);
  Behavior b = behavior_in(Polytope::box(Vector2(-1, -1), Vector2(1, 1)), VelocityProfile::forward());
  b.window = {1.0, 2.0};
  BehaviorAutomaton automaton(model, b, 0.1);
  StateVector q = pose(0, 0, 0);
  automaton.reset(0, q);
  const StepResult before = automaton.step(0.5, q);
  EXPECT_TRUE(before.has(StepStatus::kOutsideWindow));
  EXPECT_EQ(model.velocity(q, before.u).norm(), 0.0);
  automaton.reset(1.5, q);  // steps come every dt; these three are far apart
  const StepResult during = automaton.step(1.5, q);
  EXPECT_FALSE(during.has(StepStatus::kOutsideWindow));
  EXPECT_GT(during.u[0], 0.0);
  automaton.reset(2.5, q);
  EXPECT_TRUE(automaton.step(2.5, q).has(StepStatus::kOutsideWindow));
}

TEST(SetJump, ASwitchCausedByTheSetJumpingReportsTheJumpTime) {
  const Unicycle model(0.5, 2.0);
  BehaviorAutomaton automaton(model, behavior_in(Polytope::box(Vector2(-1, -1), Vector2(1, 1)), {}), 0.1);
  StateVector q = pose(0, 0, 0);
  automaton.reset(0, q);
  EXPECT_EQ(automaton.step(0.0, q).mode, Mode::kViable);
  automaton.update_sets(Polytope::box(Vector2(2, 2), Vector2(3, 3)), Polytope(2), 0.1);
  const StepResult r = automaton.step(0.1, q);
  EXPECT_TRUE(r.has(StepStatus::kLeftSet));
  EXPECT_EQ(r.mode, Mode::kNotViable);
  EXPECT_EQ(r.event_time, 0.1);
  automaton.update_sets(Polytope::box(Vector2(-1, -1), Vector2(1, 1)), Polytope(2), 0.2);
  const StepResult back = automaton.step(0.2, q);
  EXPECT_TRUE(back.has(StepStatus::kEnteredSet));
  EXPECT_EQ(back.event_time, 0.2);
}

// update_sets() with a witness point skips the emptiness LPs when the point
// lies in the sets; the statuses, and every later step, must be those of
// the update without it. Random hard sets around a point, from slack to
// touching (zero-width strips, where the LP and the witness meet) to
// empty, with the witness inside, on the border or outside.
TEST(SetJump, AWitnessChangesNoAnswer) {
  Random rng(20261217);
  const Unicycle model(0.5, 2.0);
  const Behavior b = behavior_in(Polytope::box(Vector2(-3, -3), Vector2(3, 3)), VelocityProfile::forward());
  int witnessed = 0;
  for (int c = 0; c < 3000; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Vector2 x = rng.point(2.0);
    std::vector<Eigen::Vector3d> rows;
    const int m = rng.integer(1, 6);
    for (int i = 0; i < m; ++i) {
      const double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
      const Vector2 n(std::cos(a), std::sin(a));
      // slack > 0: x inside; 0: on the border; < 0: x outside (maybe empty)
      const double slack = rng.coin(0.2) ? 0.0 : rng.uniform(-0.3, 1.0);
      rows.emplace_back(n.x(), n.y(), n.dot(x) + slack);
    }
    if (rng.coin(0.2)) {  // a strip of zero width through x
      rows.emplace_back(1.0, 0.0, x.x());
      rows.emplace_back(-1.0, 0.0, -x.x());
    }
    const Polytope hard = Polytope::from_halfplanes(rows);
    const Polytope soft = rng.coin(0.5) ? Polytope(2) : Polytope::box(Vector2(-3, -3), Vector2(3, 3));
    BehaviorAutomaton plain(model, b, 0.1), witnessed_by_x(model, b, 0.1);
    const StateVector q = pose(x.x(), x.y(), rng.uniform(-3, 3));
    plain.reset(0, q);
    witnessed_by_x.reset(0, q);
    const auto want = plain.update_sets(soft, hard, 0.1);
    const auto got = witnessed_by_x.update_sets(soft, hard, 0.1, Vector2::Zero(), &x);
    ASSERT_EQ(got, want);
    witnessed += hard.max_violation(x) <= 0.0;
    const StepResult p = plain.step(0.1, q), w = witnessed_by_x.step(0.1, q);
    ASSERT_EQ(p.u, w.u);
    ASSERT_EQ(p.mode, w.mode);
    ASSERT_EQ(p.status, w.status);
  }
  EXPECT_GT(witnessed, 500);  // the witness path was taken often
}

TEST(SetJump, SoftSetsProvedThickGiveTheLinearProgramsAnswers) {
  // update_sets() skips C_s's Chebyshev ball when the last target or the
  // witness lies at least r_min inside C_s. Along a walk of moving soft sets
  // (inradius from below r_min to well above it, so that the last target
  // is often deep inside the next set, and often inside a thin one), the
  // status and the target must be those the linear programs give.
  Random rng(20261218);
  const Unicycle model(0.5, 2.0);
  constexpr double kStep = 0.1;
  const double r_min = model.min_reachable_radius(kStep);
  BehaviorAutomaton automaton(model, behavior_in(Polytope::box(Vector2(-3, -3), Vector2(3, 3)), VelocityProfile::forward()),
                              kStep);
  Vector2 center = Vector2::Zero();
  int proved = 0, thin = 0;
  for (int c = 0; c < 3000; ++c) {
    SCOPED_TRACE("seed 20261218, case " + std::to_string(c));
    center += rng.coin(0.05) ? rng.point(3.0) : rng.point(0.3 * r_min);
    const double inradius = rng.log_uniform(0.5 * r_min, 6.0 * r_min);
    const int facets = rng.integer(3, 10);
    const double circumradius = inradius / std::cos(std::numbers::pi / facets);
    const Polytope soft = Polytope::regular_polygon(facets, circumradius, center, rng.uniform(0.0, 1.0));
    Polytope hard(2);
    if (rng.coin(0.3)) {
      const double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
      const Vector2 n(std::cos(a), std::sin(a));
      hard = Polytope::from_halfplanes(std::vector<Eigen::Vector3d>{{n.x(), n.y(), n.dot(center) + rng.uniform(-0.5, 1.0) * inradius}});
    }
    const Vector2 witness = rng.coin(0.5) ? Vector2(center + rng.point(inradius)) : rng.point(4.0);
    const bool give_witness = rng.coin(0.7);
    auto deep = [&](const Vector2& p) {  // update_sets' own test, its margin included
      return -soft.max_violation(p) >= r_min + 1e-6 * r_min + 1e-9 * std::max(soft.scale(), p.cwiseAbs().maxCoeff());
    };
    proved += deep(automaton.target()) || (give_witness && deep(witness));
    const std::uint32_t status =
        automaton.update_sets(soft, hard, 0.1 * c, Vector2::Zero(), give_witness ? &witness : nullptr);
    const Polytope::Ball ball = soft.chebyshev_ball();
    const bool want_thin = !soft.is_empty() && ball.radius < r_min;
    thin += want_thin;
    ASSERT_EQ((status & StepStatus::kThinSet) != 0, want_thin) << "inradius " << inradius << ", r_min " << r_min;
    const bool viable_empty = soft.intersect(hard).is_empty();
    ASSERT_EQ((status & StepStatus::kEmptySet) != 0, viable_empty);
    const Polytope c_set = viable_empty ? soft : soft.intersect(hard);
    const Vector2 want_target = c_set.chebyshev_ball().center.head<2>();
    ASSERT_EQ(automaton.target(), want_target);
  }
  EXPECT_GT(proved, 1000);  // the ball was skipped often
  EXPECT_GT(thin, 300);     // and thin sets came often
}

TEST(SetJump, AnUnboundedSetsTargetIsTheCentreOfItsBoxAboutTheProjection) {
  // For an unbounded C the z1 target is the Chebyshev centre of C within
  // the box of half-width max(10·r_min, dist(x, C)) about π(x, C), found
  // when the robot steps in z1 (in buffers kept per thread). Over random
  // half-planes, wedges and strips, each with or without a hard row, and
  // robots outside them, it must be that centre, to the last bit, as the
  // public operations build it. (A wedge that the hard row closes is
  // bounded: then the target is C's own centre.)
  Random rng(20261223);
  const Unicycle model(0.5, 2.0);
  constexpr double kStep = 0.1;
  const double r_min = model.min_reachable_radius(kStep);
  BehaviorAutomaton automaton(model, behavior_in(Polytope(2), VelocityProfile::forward()), kStep);
  int checked = 0, bounded = 0;
  for (int c = 0; c < 1500; ++c) {
    SCOPED_TRACE("seed 20261223, case " + std::to_string(c));
    const Vector2 center = rng.point(20.0);
    std::vector<Eigen::Vector3d> rows;
    const int count = rng.integer(1, 2);
    const double a0 = rng.uniform(-std::numbers::pi, std::numbers::pi);
    for (int j = 0; j < count; ++j) {
      // A strip (opposite normals) one time in three, else a half-plane or a wedge.
      const double a = j == 0 ? a0 : (rng.coin(1.0 / 3.0) ? a0 + std::numbers::pi : a0 + rng.uniform(-2.0, 2.0));
      const Vector2 n(std::cos(a), std::sin(a));
      rows.emplace_back(n.x(), n.y(), n.dot(center) + rng.uniform(0.5, 3.0));
    }
    const Polytope soft = Polytope::from_halfplanes(rows);
    Polytope hard(2);
    if (rng.coin(0.4)) {
      const double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
      const Vector2 n(std::cos(a), std::sin(a));
      hard = Polytope::from_halfplanes(std::vector<Eigen::Vector3d>{{n.x(), n.y(), n.dot(center) + rng.uniform(1.0, 5.0)}});
    }
    const Vector2 x = center + rng.point(15.0);
    if (soft.max_violation(x) <= 0.1) continue;  // the robot must be in z1
    const StateVector q = pose(x.x(), x.y(), rng.uniform(-3, 3));
    automaton.update_sets(soft, hard, 0.1 * c);
    automaton.reset(0.1 * c, q);
    const StepResult r = automaton.step(0.1 * c, q);
    ASSERT_EQ(r.mode, Mode::kNotViable);
    const bool viable_empty = soft.intersect(hard).is_empty();
    const Polytope c_set = viable_empty ? soft : soft.intersect(hard);
    if (c_set.is_bounded()) {  // a wedge closed by the hard row: C's own centre
      ASSERT_EQ(automaton.target(), Vector2(c_set.chebyshev_ball().center.head<2>()));
      ++bounded;
      continue;
    }
    const Vector p = c_set.project(x);
    const double half = std::max(10.0 * r_min, (p - x).norm());
    const Vector2 lo(std::min(p[0] - half, p[0]), std::min(p[1] - half, p[1]));
    const Vector2 hi(std::max(p[0] + half, p[0]), std::max(p[1] + half, p[1]));
    const Polytope local = c_set.intersect(Polytope::box(lo, hi));
    const Vector2 want = local.chebyshev_ball().center.head<2>();
    ASSERT_EQ(automaton.target(), want);
    ++checked;
  }
  // Both paths met often, whatever the draw: over the seed offsets 0 … 50
  // (scripts/soak.sh), 783–871 unbounded sets checked and 13–30 bounded.
  EXPECT_GT(checked, 600);
  EXPECT_GT(bounded, 5);
}

TEST(RunTimeEmptySet, IsAStatusWithTheDocumentedFallback) {
  const Unicycle model(0.5, 2.0);
  BehaviorAutomaton automaton(model, behavior_in(Polytope::box(Vector2(-1, -1), Vector2(1, 1)),
                                                 VelocityProfile::forward()),
                              0.1);
  StateVector q = pose(0, 0, 0);
  automaton.reset(0, q);
  const Eigen::Vector3d wall(1, 0, 0.2);  // hard: x <= 0.2
  const auto status = automaton.update_sets(Polytope::box(Vector2(2, 2), Vector2(3, 3)),
                                            Polytope::from_halfplanes(std::span<const Eigen::Vector3d>(&wall, 1)), 0.0);
  EXPECT_TRUE(status & StepStatus::kEmptySet);
  for (int k = 0; k < 50; ++k) {
    const StepResult r = automaton.step(k * 0.1, q);
    EXPECT_TRUE(r.has(StepStatus::kEmptySet));
    q = model.advance(q, r.u, 0.1);
    ASSERT_LE(q[0], 0.2 + 1e-12);  // stays inside the hard set
  }
  EXPECT_GT(q[0], 0.19);  // and still followed its profile up to the wall
}

TEST(Automaton, RefusesBadArguments) {
  const Unicycle model(0.5, 2.0);
  const Behavior b = behavior_in(Polytope::box(Vector2(-1, -1), Vector2(1, 1)), {}, "box");
  try {
    BehaviorAutomaton(model, b, 0.0);
    FAIL();
  } catch (const BehaviorError& e) {
    EXPECT_STREQ(e.what(), "behavior 'box': control period dt must be a finite number > 0 s (got 0)");
  }
  // A period in which the robot could leave the coordinate range (found by
  // fuzz_automaton_step: dt = 1e160 s).
  try {
    BehaviorAutomaton(model, b, 1e160);
    FAIL();
  } catch (const BehaviorError& e) {
    EXPECT_STREQ(e.what(),
                 "behavior 'box': control period dt = 1e+160 s lets the unicycle move up to 5e+159 m in one "
                 "period, beyond the coordinate range of 1e+06 m (max speed 0.5 m/s: dt must be at most 2e+06 s)");
  }
  EXPECT_NO_THROW(BehaviorAutomaton(model, behavior_in(Polytope(2), {}, "plane"), 2e6));
  AutomatonOptions bad;
  bad.stuck_time = -1;
  EXPECT_THROW(BehaviorAutomaton(model, b, 0.1, bad), BehaviorError);
  Behavior empty = b;
  empty.hard_set = Polytope::box(Vector2(5, 5), Vector2(6, 6));
  EXPECT_THROW(BehaviorAutomaton(model, empty, 0.1), BehaviorError);
}

}  // namespace
}  // namespace viabot
