#include "viabot/models/car_like.hpp"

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

TEST(CarLike, InputSetIsATriangle) {
  const CarLike m(0.5, 0.25);
  EXPECT_EQ(m.type_name(), "car");
  EXPECT_EQ(m.omega_bound(), 2.0);
  const Polytope& U = m.input_set();
  EXPECT_EQ(U.num_facets(), 3);
  const std::vector<Vector2> vs = U.vertices_2d();
  ASSERT_EQ(vs.size(), 3u);
  int found = 0;
  for (const Vector2& x : vs) {
    if ((x - Vector2(0, 0)).norm() < 1e-12) ++found;
    if ((x - Vector2(0.5, 2.0)).norm() < 1e-12) ++found;
    if ((x - Vector2(0.5, -2.0)).norm() < 1e-12) ++found;
  }
  EXPECT_EQ(found, 3);
  EXPECT_TRUE(m.contains_input(input(0, 0)));
  EXPECT_TRUE(m.contains_input(input(0.25, 1.0)));
  EXPECT_FALSE(m.contains_input(input(0.25, 1.01)));  // not a box: turning needs speed
  EXPECT_FALSE(m.contains_input(input(0.0, 0.1)));
  // Projection onto the slanted edge: (0, 1) → nearest point of v = r|ω|.
  const Vector2 x = m.project_input(0.0, 1.0);
  EXPECT_NEAR(x.x(), 0.25 * x.y(), 1e-15);
  EXPECT_NEAR(x.y(), 1.0 / (1 + 0.0625), 1e-12);
  EXPECT_TRUE(m.contains_input(input(x.x(), x.y())));
}

TEST(CarLike, CommandsAlwaysLieInTriangle) {
  Rng rng(5);
  for (int i = 0; i < 5000; ++i) {
    SCOPED_TRACE(i);
    const CarLike m{rng.uniform(0.05, 2), rng.uniform(0.05, 1)};
    const double qx = rng.uniform(-1, 1), qy = rng.uniform(-1, 1), qtheta = rng.angle();
    const StateVector q = pose(qx, qy, qtheta);
    const double px = rng.uniform(-3, 3), py = rng.uniform(-3, 3), ptheta = rng.uniform(-30, 30);
    const StateVector p = pose(px, py, ptheta);
    EXPECT_TRUE(m.contains_input(m.project_velocity(q, p)));
    const PathConstraint pc{rng.unit_vector(), rng.uniform(0, 0.01)};
    EXPECT_TRUE(m.contains_input(m.nearest_admissible_input(q, p, 0.05, {&pc, 1}).u));
    StabilizerMemory mem;
    const Vector2 target{rng.uniform(-1, 1), rng.uniform(-1, 1)};
    EXPECT_TRUE(m.contains_input(m.stabilizing_input(q, target, rng.unit_vector(), 0.05, mem)));
  }
}

TEST(CarLike, StopIsAdmissibleAndTurningNeedsSpeed) {
  const CarLike m(1.0, 0.5);
  // Heading straight out of a zero-growth border: the only admissible speeds
  // are 0, and then ω must be 0 too.
  const PathConstraint border{Vector2(1.0, 0.0), 0.0};
  const AdmissibleInput r = m.nearest_admissible_input(pose(0, 0, 0), pose(1, 0, 1.0), 0.1, {&border, 1});
  EXPECT_EQ(r.u[0], 0.0);
  EXPECT_EQ(r.u[1], 0.0);
}

TEST(CarLike, ParameterErrors) {
  auto message = [](double v, double r) -> std::string {
    try {
      CarLike m(v, r);
    } catch (const ModelError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(message(0.0, 1.0), "car: parameter v_max = 0 is not allowed; it must be a speed in (0, 1e6] [m/s]");
  EXPECT_EQ(message(1.0, -2.0), "car: parameter r_min = -2 is not allowed; it must be a finite turning radius > 0 [m]");
  EXPECT_EQ(message(1.0, INFINITY), "car: parameter r_min = inf is not allowed; it must be a finite turning radius > 0 [m]");
  EXPECT_EQ(message(1e300, 1e-300),
            "car: parameter v_max = 1.0000000000000001e+300 is not allowed; it must be a speed in (0, 1e6] [m/s]");
  EXPECT_EQ(message(1000, 1e-306), "car: parameter v_max/r_min = inf is not allowed; it must be a bound on |omega| "
                                   "in (0, 1e6] [rad/s] (a quotient that did not over- or underflow)");
  EXPECT_EQ(message(1000, 1e-3), "no error");  // 1e6 rad/s, the bound itself
}

TEST(CarLike, StabilizerReachesStaticTargets) {
  Rng rng(6);
  for (int i = 0; i < 200; ++i) {
    SCOPED_TRACE(i);
    const CarLike m{rng.uniform(0.05, 1.0), rng.uniform(0.05, 1.0)};
    const double dt = std::exp(rng.uniform(std::log(1e-3), std::log(0.2)));
    const Vector2 target{rng.uniform(-2, 2), rng.uniform(-2, 2)};
    const double x0 = rng.uniform(-2, 2), y0 = rng.uniform(-2, 2), theta0 = rng.angle();
    const StateVector q0 = pose(x0, y0, theta0);
    const auto r = test::run_stabilizer(m, q0, target, Vector2::Zero(), m.min_reachable_radius(dt), dt, 600.0,
                                        [&](const InputVector& u) { return m.contains_input(u); });
    EXPECT_TRUE(r.reached) << "dt " << dt << " v_max " << m.v_max() << " r " << m.turn_radius();
    EXPECT_TRUE(r.inputs_in_set);
  }
}

TEST(CarLike, StabilizerCatchesMovingTargets) {
  // Known limitation (car_like.hpp): pursuit of a moving target can cycle
  // (catch up with a small lateral offset, overtake, loop at r_min). The
  // test pins the rate at which it does not: at least 97% of 200 random
  // runs reach the disk within 600 s.
  Rng rng(7);
  int reached = 0;
  for (int i = 0; i < 200; ++i) {
    SCOPED_TRACE(i);
    const CarLike m{rng.uniform(0.05, 1.0), rng.uniform(0.05, 1.0)};
    const double dt = std::exp(rng.uniform(std::log(1e-3), std::log(0.1)));
    const double speed = rng.uniform(0.1, 0.8) * m.v_max();
    const Vector2 c = speed * rng.unit_vector();
    const Vector2 target{rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const double x0 = rng.uniform(-1, 1), y0 = rng.uniform(-1, 1), theta0 = rng.angle();
    const StateVector q0 = pose(x0, y0, theta0);
    const auto r = test::run_stabilizer(m, q0, target, c, m.min_reachable_radius(dt), dt, 600.0,
                                        [&](const InputVector& u) { return m.contains_input(u); });
    if (r.reached) ++reached;
    EXPECT_TRUE(r.inputs_in_set);
  }
  EXPECT_GE(reached, 194);
  std::printf("[ stats    ] car reached a moving target in %d of 200 runs\n", reached);
}

}  // namespace
}  // namespace viabot
