#include "viabot/models/unicycle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "models/model_test_util.hpp"
#include "models/stabilizer_sim.hpp"
#include "viabot/core/error.hpp"

namespace viabot {
namespace {

using test::input;
using test::pose;
using test::Rng;
constexpr double kPi = std::numbers::pi;

TEST(Unicycle, InterfaceBasics) {
  const Unicycle m(0.1, 1.0);
  EXPECT_EQ(m.type_name(), "unicycle");
  EXPECT_EQ(m.state_size(), 3);
  EXPECT_EQ(m.input_size(), 2);
  EXPECT_EQ(m.max_speed(), 0.1);
  EXPECT_EQ(m.omega_bound(), 0.5);  // Eq. (12): ½ w_max
  const StateVector q = pose(1, 2, 0.3);
  EXPECT_EQ(m.velocity(q, m.stop_input(q)).norm(), 0.0);
  const StateVector f = m.velocity(q, input(0.1, 0.2));
  EXPECT_DOUBLE_EQ(f[0], 0.1 * std::cos(0.3));
  EXPECT_DOUBLE_EQ(f[1], 0.1 * std::sin(0.3));
  EXPECT_EQ(f[2], 0.2);
  // U is the box [0, v_max] × [−W, W].
  const Polytope& U = m.input_set();
  EXPECT_TRUE(U.contains(Vector2(0.0, -0.5), 1e-15));
  EXPECT_TRUE(U.contains(Vector2(0.1, 0.5), 1e-15));
  EXPECT_FALSE(U.contains(Vector2(0.1, 0.51), 1e-9));
  EXPECT_FALSE(U.contains(Vector2(-0.01, 0.0), 1e-9));
}

TEST(Unicycle, StraightSegmentClosedForm) {
  const Unicycle m(1.0, 2.0);
  const StateVector q1 = m.advance(pose(1, -2, 0.7), input(0.8, 0.0), 0.25);
  EXPECT_NEAR(q1[0], 1 + 0.2 * std::cos(0.7), 1e-15);
  EXPECT_NEAR(q1[1], -2 + 0.2 * std::sin(0.7), 1e-15);
  EXPECT_EQ(q1[2], 0.7);
}

TEST(Unicycle, CircularArcClosedForm) {
  // Center c = pos + (v/ω)(−sin θ, cos θ); after dt the robot is on the circle
  // of radius v/ω about c at heading θ + ω dt.
  const Unicycle m(1.0, 2.0, 1.0);
  Rng rng(1);
  for (int i = 0; i < 1000; ++i) {
    SCOPED_TRACE(i);
    const double th = rng.angle(), v = rng.uniform(0.01, 1), w = rng.uniform(-2, 2), dt = rng.uniform(0.01, 3);
    const double x0 = rng.uniform(-5, 5), y0 = rng.uniform(-5, 5);
    const StateVector q = pose(x0, y0, th);
    const StateVector q1 = m.advance(q, input(v, w), dt);
    const double R = v / w;
    const Vector2 c(q[0] - R * std::sin(th), q[1] + R * std::cos(th));
    const Vector2 expect = c + R * Vector2(std::sin(th + w * dt), -std::cos(th + w * dt));
    EXPECT_NEAR(q1[0], expect.x(), 1e-12 * (1 + std::abs(R)));
    EXPECT_NEAR(q1[1], expect.y(), 1e-12 * (1 + std::abs(R)));
    EXPECT_NEAR((Vector2(q1[0], q1[1]) - c).norm(), std::abs(R), 1e-12 * (1 + std::abs(R)));
    EXPECT_NEAR(std::remainder(q1[2] - (th + w * dt), 2 * kPi), 0.0, 1e-14);
  }
}

TEST(Unicycle, TinyTurnRateMatchesStraightLimit) {
  const Unicycle m(1.0, 2.0);
  const double w = 1e-8, dt = 0.2, v = 0.7, th = 0.4;
  const StateVector q1 = m.advance(pose(0, 0, th), input(v, w), dt);
  // First-order bend: displacement = v dt (cos, sin)(θ + ω dt/2) to O(ω² dt³).
  EXPECT_NEAR(q1[0], v * dt * std::cos(th + w * dt / 2), 1e-17);
  EXPECT_NEAR(q1[1], v * dt * std::sin(th + w * dt / 2), 1e-17);
  const Vector2 n(std::cos(0.1), std::sin(0.1));
  const double ps = m.path_support(pose(0, 0, th), input(v, w), dt, n);
  EXPECT_NEAR(ps, n.dot(Vector2(q1[0], q1[1])), 1e-15 * v * dt);
}

TEST(Unicycle, HeadingWrapsAtPi) {
  const Unicycle m(1.0, 2.0);
  const StateVector a = m.advance(pose(0, 0, kPi - 0.01), input(0.0, 0.5), 0.1);  // crosses +π
  EXPECT_NEAR(a[2], -kPi + 0.04, 1e-14);
  const StateVector b = m.advance(pose(0, 0, -kPi + 0.01), input(0.0, -0.5), 0.1);
  EXPECT_NEAR(b[2], kPi - 0.04, 1e-14);
  const StateVector c = m.advance(pose(0, 0, kPi), input(0.0, 0.0), 0.1);
  EXPECT_EQ(c[2], kPi);  // (−π, π]: π stays π
  const StateVector d = m.advance(pose(0, 0, 0.0), input(0.0, 0.5), 2 * kPi);  // π exactly after a half turn
  EXPECT_GT(d[2], -kPi);
  EXPECT_LE(d[2], kPi);
}

TEST(Unicycle, ProjectionOntoBoxIsClamp) {
  const Unicycle m(0.3, 2.0);
  const StateVector q = pose(0, 0, 0.5);
  Rng rng(2);
  for (int i = 0; i < 1000; ++i) {
    const double px = rng.uniform(-1, 1), py = rng.uniform(-1, 1), ptheta = rng.uniform(-3, 3);
    StateVector p = pose(px, py, ptheta);
    const InputVector u = m.project_velocity(q, p);
    EXPECT_EQ(u[0], std::clamp(p[0] * std::cos(0.5) + p[1] * std::sin(0.5), 0.0, 0.3));
    EXPECT_EQ(u[1], std::clamp(p[2], -1.0, 1.0));
  }
}

TEST(Unicycle, DegenerateBorderCases) {
  const Unicycle m(1.0, 2.0);
  const double dt = 0.1;
  const StateVector q = pose(0, 0, kPi / 2);  // heading +y, exactly tangent to the facet n = (1, 0)
  const PathConstraint border{Vector2(1.0, 0.0), 0.0};
  // Profile: full speed while turning right (outward, towards +x).
  const AdmissibleInput r = m.nearest_admissible_input(q, pose(0, 1, -1.0), dt, {&border, 1});
  EXPECT_TRUE(r.u[0] == 0.0 || r.u[1] >= 0.0) << r.u.transpose();
  EXPECT_LE(m.path_support(q, r.u, dt, border.normal), 0.0);
  EXPECT_FALSE(r.is_projection);
  // Heading straight out with a pure forward profile: v = 0.
  const StateVector out = pose(0, 0, 0.0);
  const AdmissibleInput s = m.nearest_admissible_input(out, pose(1, 0, 0), dt, {&border, 1});
  EXPECT_EQ(s.u[0], 0.0);
  EXPECT_EQ(s.u[1], 0.0);
  // A small growth lets the forward profile through at reduced speed: v·dt ≤ g.
  const PathConstraint near{Vector2(1.0, 0.0), 0.01};
  const AdmissibleInput t = m.nearest_admissible_input(out, pose(1, 0, 0), dt, {&near, 1});
  EXPECT_NEAR(t.u[0], 0.1, 1e-12);
  EXPECT_LE(t.u[0] * dt, 0.01);
  // ω = 1e-8 in the profile, heading tangent: straight along the border is allowed
  // when the bend is inward, refused (v·M ≤ 0) when it is outward.
  const AdmissibleInput in = m.nearest_admissible_input(q, pose(0, 1, 1e-8), dt, {&border, 1});
  EXPECT_LE(m.path_support(q, in.u, dt, border.normal), 0.0);
  EXPECT_GT(in.u[0], 0.9);
}

TEST(Unicycle, ParameterErrors) {
  auto message = [](const Unicycle::Parameters& p) -> std::string {
    try {
      Unicycle m(p);
    } catch (const ModelError& e) {
      return e.what();
    }
    return "no error";
  };
  Unicycle::Parameters p;
  p.v_max = -1;
  EXPECT_EQ(message(p), "unicycle: parameter v_max = -1 is not allowed; it must be a speed in (0, 1e6] [m/s]");
  p = {};
  p.w_max = 0;
  EXPECT_EQ(message(p), "unicycle: parameter w_max = 0 is not allowed; it must be a finite turn rate > 0 [rad/s]");
  p = {};
  p.w_scale = 1.5;
  EXPECT_EQ(message(p), "unicycle: parameter w_scale = 1.5 is not allowed; it must be in (0, 1]");
  p = {};
  p.align_off = 4;
  EXPECT_EQ(message(p), "unicycle: parameter align_off = 4 is not allowed; it must be an angle in (0, pi) [rad]");
  p = {};
  p.align_on = 1.2;
  EXPECT_EQ(message(p), "unicycle: parameter align_on = 1.2 is not allowed; it must be an angle in (0, align_off) [rad]");
  p = {};
  p.v_max = std::nan("");
  EXPECT_EQ(message(p), "unicycle: parameter v_max = nan is not allowed; it must be a speed in (0, 1e6] [m/s]");
  EXPECT_THROW(Unicycle(1.0, 1.0, 0.0), ModelError);
  // Each factor allowed, their product not (found by fuzz_automaton_step).
  p = {};
  p.w_max = 1e-200;
  p.w_scale = 1e-200;
  EXPECT_EQ(message(p), "unicycle: parameter w_scale*w_max = 0 is not allowed; it must be a bound on |omega| in "
                        "(0, 1e6] [rad/s] (a positive product that did not underflow)");
  // U's bounds are offsets of its facets, within the coordinate range: a
  // speed of 2e6 m/s was refused as a polytope's row.
  p = {};
  p.v_max = 2e6;
  EXPECT_EQ(message(p), "unicycle: parameter v_max = 2000000 is not allowed; it must be a speed in (0, 1e6] [m/s]");
  p = {};
  p.w_max = 1e7;  // w_scale 0.5
  EXPECT_EQ(message(p), "unicycle: parameter w_scale*w_max = 5000000 is not allowed; it must be a bound on |omega| "
                        "in (0, 1e6] [rad/s] (a positive product that did not underflow)");
  p = {};
  p.v_max = 1e6;
  p.w_max = 1e6;
  EXPECT_EQ(message(p), "no error");
}

TEST(Unicycle, StabilizerReachesStaticTargets) {
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    SCOPED_TRACE(i);
    const Unicycle m{rng.uniform(0.05, 1.0), rng.uniform(0.5, 20.0)};
    const double dt = std::exp(rng.uniform(std::log(1e-3), std::log(0.2)));
    const Vector2 target{rng.uniform(-2, 2), rng.uniform(-2, 2)};
    const double x0 = rng.uniform(-2, 2), y0 = rng.uniform(-2, 2), theta0 = rng.angle();
    const StateVector q0 = pose(x0, y0, theta0);
    const double radius = m.min_reachable_radius(dt);
    const auto r = test::run_stabilizer(m, q0, target, Vector2::Zero(), radius, dt, 400.0,
                                        [&](const InputVector& u) { return m.contains_input(u); });
    EXPECT_TRUE(r.reached) << "dt " << dt << " v_max " << m.v_max();
    EXPECT_TRUE(r.inputs_in_set);
  }
}

TEST(Unicycle, StabilizerCatchesMovingTargets) {
  // Feed-forward: a target moving at up to 0.8 v_max is reached.
  Rng rng(4);
  for (int i = 0; i < 200; ++i) {
    SCOPED_TRACE(i);
    const Unicycle m{rng.uniform(0.05, 1.0), rng.uniform(0.5, 20.0)};
    const double dt = std::exp(rng.uniform(std::log(1e-3), std::log(0.1)));
    const double speed = rng.uniform(0.1, 0.8) * m.v_max();
    const Vector2 c = speed * rng.unit_vector();
    const Vector2 target{rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const double x0 = rng.uniform(-1, 1), y0 = rng.uniform(-1, 1), theta0 = rng.angle();
    const StateVector q0 = pose(x0, y0, theta0);
    const double radius = m.min_reachable_radius(dt);
    const auto r = test::run_stabilizer(m, q0, target, c, radius, dt, 600.0,
                                        [&](const InputVector& u) { return m.contains_input(u); });
    EXPECT_TRUE(r.reached) << "dt " << dt << " v_max " << m.v_max() << " c " << c.transpose();
    EXPECT_TRUE(r.inputs_in_set);
  }
}

TEST(Unicycle, StabilizerHysteresis) {
  const Unicycle m(1.0, 2.0);
  StabilizerMemory mem;
  const StateVector q = pose(0, 0, 0);
  // Target at 0.6 rad: not aligned, rotate in place.
  InputVector u = m.stabilizing_input(q, Vector2(std::cos(0.6), std::sin(0.6)), Vector2::Zero(), mem);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_GT(u[1], 0.0);
  EXPECT_FALSE(mem.driving);
  // Aligned within align_on: drive.
  u = m.stabilizing_input(q, Vector2(std::cos(0.01), std::sin(0.01)), Vector2::Zero(), mem);
  EXPECT_GT(u[0], 0.0);
  EXPECT_TRUE(mem.driving);
  // 0.6 rad is inside the band: keep driving, correcting the heading.
  u = m.stabilizing_input(q, Vector2(std::cos(0.6), std::sin(0.6)), Vector2::Zero(), mem);
  EXPECT_GT(u[0], 0.0);
  EXPECT_GT(u[1], 0.0);
  EXPECT_TRUE(mem.driving);
  // Beyond align_off: stop and rotate.
  u = m.stabilizing_input(q, Vector2(std::cos(1.0), std::sin(1.0)), Vector2::Zero(), mem);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_FALSE(mem.driving);
  EXPECT_EQ(u[1], 1.0);  // w_max·tanh(1) = 1.52, clamped to W = 1
}

}  // namespace
}  // namespace viabot
