// Liveness of robot avoidance in small encounters, through the simulator:
// crossings at every angle, head-on pairs, rings that swap. Safety (no pair
// closer than 2r, no hard violation) is a guarantee and is asserted exactly;
// the times are the heuristic profile's, and the bounds are regression
// bounds a little above what the rule gives (docs/fleet.md has the figures).
// Robots as in the docs' small cases: dt 0.1 s, safety radius 0.5 m, range
// 4 m, goto at 1 m/s slowing within 0.5 m, unicycles with v_max 2 m/s and
// ω_max 2 rad/s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "support/test_seed.hpp"
#include "support/uniform_draws.hpp"
#include "viabot/models/unicycle.hpp"
#include "viabot/sim/avoid_robots_task.hpp"
#include "viabot/sim/simulation.hpp"

namespace viabot {
namespace {

constexpr double kRadius = 0.5;
constexpr double kSpeed = 1.0;

struct Trip {
  Vector2 start;
  Vector2 goal;
};

// The time each robot first comes within the goal tolerance of its goal
// (+∞ when it never does), after checking the run's safety.
std::vector<double> times_to_goal(const std::vector<Trip>& trips, double duration) {
  SimulationOptions options;
  options.dt = 0.1;
  options.duration = duration;
  Simulation sim(World{}, options);
  const auto model = std::make_shared<Unicycle>(2.0, 2.0);
  for (std::size_t i = 0; i < trips.size(); ++i) {
    const Vector2 way = trips[i].goal - trips[i].start;
    RobotSetup setup;
    setup.name = std::string(1, 'r').append(std::to_string(i));
    setup.model = model;
    setup.start = StateVector(3);
    setup.start << trips[i].start.x(), trips[i].start.y(), std::atan2(way.y(), way.x());
    setup.behavior.name = setup.name;
    setup.behavior.profile = VelocityProfile::go_to(trips[i].goal, kSpeed, 1.0, 0.5);
    setup.tasks.push_back(std::make_unique<AvoidRobotsTask>(kRadius, 4.0));
    sim.add_robot(std::move(setup));
  }
  RunObserver quiet;
  const RunStats stats = sim.run(quiet);
  EXPECT_TRUE(stats.completed);
  EXPECT_GE(stats.min_robot_separation, 2 * kRadius);
  std::vector<double> times;
  for (const RobotStats& r : stats.robots) {
    EXPECT_EQ(r.hard_violations, 0) << r.name;
    times.push_back(r.time_to_goal.value_or(std::numeric_limits<double>::infinity()));
  }
  return times;
}

// Two robots, each `distance` from the crossing point, the second one's
// path at `angle` from the first's (counter-clockwise; the second comes
// from the first's right for angle in (0, π)).
std::vector<Trip> crossing(double angle, double distance, double distance_b) {
  const Vector2 u(std::cos(angle), std::sin(angle));
  return {{Vector2(-distance, 0.0), Vector2(distance, 0.0)}, {-distance_b * u, distance_b * u}};
}

// Before the give-way rule, the pair ran side by side away from both goals
// for a while: 19–31 s for these 10 m trips (1.9–3.1 times alone), at
// 90° 21.9 s on average. Now 10.7–12.3 s.
TEST(AvoidRobotsEncounters, CrossingsAtEveryAngleTakeLittleLongerThanATripAlone) {
  for (const double degrees : {30.0, 45.0, 60.0, 90.0, 120.0, 135.0, 150.0, 170.0}) {
    for (const double sign : {1.0, -1.0}) {
      const double angle = sign * degrees * std::numbers::pi / 180.0;
      const std::vector<double> t = times_to_goal(crossing(angle, 5.0, 5.0), 60.0);
      for (const double ti : t) EXPECT_LE(ti, 13.5) << "crossing at " << sign * degrees << "°";
    }
  }
}

// Random crossings: any angle between 20° and 160° either way, either
// robot up to 3 m farther from the crossing point, so that they meet at
// every phase of their trips. A trip alone takes its straight-line time
// plus about 1.5 s of slowing near the goal. Before the give-way rule, of
// these 40 cases 18 had a robot over 1.5 times that and 4 over twice it
// (the worst 3.3 times), and the median case's slower robot took 1.44
// times; now one case is over 1.5 times (1.8: the robot from the right was
// behind the other's beam when they met, so neither gave way) and the
// median is 1.0. Those are this seed's 40 cases. Over the seed offsets
// 0 … 40 (scripts/soak.sh; 1640 crossings) the median case took 0.98–1.05
// times its trip alone, 25 crossings (1.5%) took over 1.5 times, at most 3
// of a draw of 40, and 3 (0.2%) over twice, the worst 2.23 times: the
// bounds below hold for every draw, and the liveness is a heuristic's, not
// a guarantee (safety is: the rows).
TEST(AvoidRobotsEncounters, RandomCrossingsArriveWithinTwoAndAHalfTimesTheTripAlone) {
  std::mt19937_64 rng(viabot::test_support::test_seed(20261218));
  std::vector<double> worst;  // per case, the slower robot's time over its trip alone
  for (int k = 0; k < 40; ++k) {
    const double degrees = test_support::uniform_from(rng, 20.0, 160.0);
    const double angle = (k % 2 == 0 ? 1.0 : -1.0) * degrees * std::numbers::pi / 180.0;
    const double da = 4.0 + test_support::uniform_from(rng, 0.0, 3.0);
    const double db = 4.0 + test_support::uniform_from(rng, 0.0, 3.0);
    const std::vector<double> t = times_to_goal(crossing(angle, da, db), 80.0);
    const double ratio = std::max(t[0] / (2 * da / kSpeed + 1.5), t[1] / (2 * db / kSpeed + 1.5));
    EXPECT_LE(ratio, 2.5) << "case " << k << ": " << angle << " rad, " << da << " m and " << db << " m";
    worst.push_back(ratio);
  }
  EXPECT_LE(std::count_if(worst.begin(), worst.end(), [](double r) { return r > 1.5; }), 4);
  std::nth_element(worst.begin(), worst.begin() + 20, worst.end());
  EXPECT_LE(worst[20], 1.1);
}

// Head-on pairs swerve to their right (12 s for 10 m, 10 s alone) and
// rings of robots swapping places turn into a roundabout; the rule for
// crossings must leave them as they were or better.
TEST(AvoidRobotsEncounters, HeadOnPairsAndRingsSwap) {
  for (const double offset : {0.0, 0.1, 0.5, -0.3}) {
    const std::vector<double> t =
        times_to_goal({{Vector2(-5, 0), Vector2(5, 0)}, {Vector2(5, offset), Vector2(-5, offset)}}, 60.0);
    for (const double ti : t) EXPECT_LE(ti, 14.0) << "head-on, offset " << offset;
  }
  struct Ring {
    int robots;
    double radius;
    double bound;  // [s]; measured 13.4, 14.6, 16.7, 26.0, 36.4
  };
  for (const Ring ring : {Ring{4, 5.0, 15.0}, Ring{6, 5.0, 16.5}, Ring{8, 5.0, 19.0}, Ring{12, 6.0, 30.0},
                          Ring{20, 10.0, 42.0}}) {
    std::vector<Trip> trips;
    for (int i = 0; i < ring.robots; ++i) {
      const double a = 2 * std::numbers::pi * i / ring.robots;
      const Vector2 x(ring.radius * std::cos(a), ring.radius * std::sin(a));
      trips.push_back({x, -x});
    }
    const std::vector<double> t = times_to_goal(trips, 120.0);
    for (const double ti : t) EXPECT_LE(ti, ring.bound) << "ring of " << ring.robots;
  }
}

}  // namespace
}  // namespace viabot
