// The supervisor's tasks (obstacle avoidance, formation, patrol,
// interception), the world, and the path-clearance helper, checked against
// closed forms and brute force.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <numbers>

#include "support/random.hpp"
#include "viabot/core/error.hpp"
#include "viabot/models/unicycle.hpp"
#include "viabot/sim/follow_task.hpp"
#include "viabot/sim/intercept_task.hpp"
#include "viabot/sim/obstacle_avoidance_task.hpp"
#include "viabot/sim/path_clearance.hpp"
#include "viabot/sim/patrol_task.hpp"

namespace viabot {
namespace {

using testing::Random;

StateVector pose(double x, double y, double theta) {
  StateVector q(3);
  q << x, y, theta;
  return q;
}

// A minimal supervisor view over a fixed list of snapshots.
class FixedView final : public SupervisorView {
 public:
  FixedView(std::vector<RobotSnapshot> robots, int self, double t = 0.0) : robots_(std::move(robots)), self_(self), t_(t) {}
  double time() const override { return t_; }
  int self() const override { return self_; }
  const World& world() const override { return world_; }
  std::span<const RobotSnapshot> robots() const override { return robots_; }
  const RobotSnapshot& delayed(int j, double) const override { return robots_[static_cast<std::size_t>(j)]; }
  std::uint64_t seed() const override { return 5; }
  void event(std::string_view kind, std::string detail) const override { events.emplace_back(kind, detail); }
  World world_;
  mutable std::vector<std::pair<std::string, std::string>> events;

 private:
  std::vector<RobotSnapshot> robots_;
  int self_;
  double t_;
};

RobotSnapshot snapshot(const StateVector& q, double v = 0.0, double w = 0.0) {
  RobotSnapshot s;
  s.q = q;
  s.u = arc_input(v, w);
  s.velocity = planar_state(v * std::cos(q[2]), v * std::sin(q[2]), w);
  return s;
}

TEST(ObstacleAvoidance, ContainsAClearRobotAndExcludesEverySafetyRegionNearIt) {
  Random rng(61);
  long checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    SCOPED_TRACE("seed 61 trial " + std::to_string(trial));
    std::vector<DiskObstacle> points;
    for (int k = rng.integer(1, 5); k > 0; --k) points.push_back({rng.point(2.0), rng.uniform(0.01, 0.3)});
    std::vector<ConvexObstacle> polygons;
    if (rng.coin()) {
      std::vector<Vector2> pts;
      const Vector2 c = rng.point(2.0);
      for (int k = 0; k < 5; ++k) pts.push_back(c + rng.point(0.4));
      polygons.push_back(ConvexObstacle::from_points(pts, rng.uniform(0.0, 0.2)));
    }
    const double width = rng.uniform(0.05, 1.0);
    const ObstacleAvoidanceTask task(points, polygons, width);
    const Vector2 x = rng.point(2.5);
    bool clear = true;
    for (const auto& p : points) clear = clear && (x - p.center).norm() >= p.safety_distance;
    for (const auto& o : polygons) clear = clear && distance_to(o, x) >= o.safety_distance;
    if (!clear) continue;
    const Polytope set = task.avoidance_set(x);
    EXPECT_LE(set.max_violation(x), 1e-12) << "the set contains the robot when it is clear";
    // Points of every counted safety region violate the set.
    for (int k = 0; k < 50; ++k) {
      for (const auto& p : points) {
        if ((x - p.center).norm() >= p.safety_distance + width) continue;
        const double a = rng.uniform(0, 2 * std::numbers::pi);
        const Vector2 y = p.center + rng.unit() * p.safety_distance * 0.999 * Vector2(std::cos(a), std::sin(a));
        EXPECT_GT(set.max_violation(y), 0.0);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

TEST(ObstacleAvoidance, FarFromEveryObstacleItIsTheWholePlane) {
  const ObstacleAvoidanceTask task({{Vector2(0, 0), 0.05}}, {}, 0.1);
  EXPECT_TRUE(task.avoidance_set(Vector2(0.16, 0)).is_whole_space());
  const Polytope near = task.avoidance_set(Vector2(0.14, 0));
  ASSERT_EQ(near.num_facets(), 1);
  // The tangent half-plane facing the robot: x <= −0.05 mirrored: −x·… i.e. n = (−1, 0).
  EXPECT_DOUBLE_EQ(near.A()(0, 0), -1.0);
  EXPECT_DOUBLE_EQ(near.b()[0], -0.05);
  EXPECT_THROW(ObstacleAvoidanceTask({}, {}, 0.0), InputError);
}

TEST(Formation, PlaceInFrameRotatesAndTranslates) {
  Random rng(62);
  const Polytope slot = Polytope::regular_polygon(6, 0.1, Vector2(0.02, -0.01), 0.3);
  for (int trial = 0; trial < 500; ++trial) {
    const Vector2 at = rng.point(5);
    const double theta = rng.uniform(-3, 3);
    const Polytope placed = place_in_frame(slot, at, theta);
    const Eigen::Rotation2Dd r(theta);
    const auto before = slot.vertices_2d();
    const auto after = placed.vertices_2d();
    ASSERT_EQ(before.size(), after.size());
    for (const auto& v : before) EXPECT_LE(placed.distance(at + r * v), 1e-12);
  }
}

TEST(Formation, SlotProfileIsTheMotionOfAPointFixedInTheLeadersFrame) {
  // DESIGN point 8: ṡlot = v_L·h + ω_L × (slot − x_L). Compare with the
  // exact motion of the slot under the leader's held arc.
  const Unicycle leader_model(0.5, 2.0);
  Random rng(63);
  for (int trial = 0; trial < 300; ++trial) {
    const double qx = rng.uniform(-1, 1), qy = rng.uniform(-1, 1), qtheta = rng.uniform(-3, 3);
    const StateVector q = pose(qx, qy, qtheta);
    const double v = rng.uniform(0, 0.5), w = rng.uniform(-1, 1);
    const Vector2 offset = rng.point(0.5);
    FollowTask task(0, offset, Polytope::regular_polygon(8, 0.05), 0.0, 1.0);
    const FixedView view({snapshot(q, v, w), snapshot(pose(5, 5, 0))}, 1);
    const TaskOutput out = task.update(view);
    InputVector u(2);
    u << v, w;
    const double h = 1e-6;
    auto slot_at = [&](const StateVector& s) -> Vector2 {
      return Vector2(s[0], s[1]) + Eigen::Rotation2Dd(s[2]) * offset;
    };
    const Vector2 numeric = (slot_at(leader_model.advance(q, u, h)) - slot_at(q)) / h;
    EXPECT_LE((out.set_velocity - numeric).norm(), 1e-5);
    // The set sits at the slot, turned with the leader.
    const auto ball = out.soft.chebyshev_ball();
    EXPECT_LE((ball.center.head<2>() - slot_at(q)).norm(), 1e-9)
        << "q " << q.transpose() << " center " << ball.center.transpose() << " slot " << slot_at(q).transpose();
  }
}

TEST(Patrol, ConsecutiveCorridorsOverlapAroundTheWaypointAndHandOverInside) {
  PatrolRoute route;
  route.waypoints = {Vector2(0, 0), Vector2(2, 0), Vector2(2, 1)};
  route.closed = true;
  route.width = 0.4;
  route.speed = 0.3;
  route.tolerance = 0.1;
  PatrolTask task(route);
  ASSERT_EQ(task.leg_count(), 3);
  for (int leg = 0; leg < 3; ++leg) {
    const Vector2 w = route.waypoints[static_cast<std::size_t>(task.leg_target(leg))];
    const Polytope c = task.corridor(leg), next = task.corridor(leg + 1);
    // Both contain the disk of radius W/2 around the waypoint.
    for (int k = 0; k < 32; ++k) {
      const double a = 2 * std::numbers::pi * k / 32;
      const Vector2 y = w + 0.2 * Vector2(std::cos(a), std::sin(a));
      EXPECT_LE(c.max_violation(y), 1e-12);
      EXPECT_LE(next.max_violation(y), 1e-12);
    }
  }
  // Handover: within tolerance of waypoint 1, the task moves to leg 1.
  const FixedView near({snapshot(pose(1.95, 0.02, 0))}, 0);
  EXPECT_EQ(task.update(near).label, "patrol[1]");
  ASSERT_EQ(near.events.size(), 1u);
  EXPECT_EQ(near.events[0].first, "waypoint");
  EXPECT_EQ(near.events[0].second, "1");
}

TEST(Patrol, OpenRoutesGoThereAndBack) {
  PatrolRoute route;
  route.waypoints = {Vector2(0, 0), Vector2(1, 0), Vector2(1, 1)};
  route.closed = false;
  route.width = 0.2;
  route.speed = 0.1;
  PatrolTask task(route);
  ASSERT_EQ(task.leg_count(), 4);
  const int targets[] = {1, 2, 1, 0};
  for (int leg = 0; leg < 4; ++leg) EXPECT_EQ(task.leg_target(leg), targets[leg]);
  route.tolerance = 0.15;  // > W/2
  EXPECT_THROW(PatrolTask{route}, InputError);
}

// The tasks refuse, when they are made, what their profiles would refuse
// at the first supervisor instant of a run (there the message named
// neither the robot nor the task): a waypoint or slot that is not finite or
// lies beyond the range, a heading gain that is not finite or not positive.
TEST(Tasks, ParametersTheirProfilesWouldRefuseAreRefusedWhenTheTaskIsMade) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const auto refusal = [](auto&& make) -> std::string {
    try {
      make();
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  PatrolRoute route;
  route.waypoints = {Vector2(0, 0), Vector2(1, 0), Vector2(1, 1)};
  route.width = 0.2;
  route.speed = 0.1;
  EXPECT_EQ(refusal([&] { PatrolTask{route}; }), "no error");
  route.waypoints[1] = Vector2(nan, 0);
  EXPECT_EQ(refusal([&] { PatrolTask{route}; }),
            "patrol: waypoint 1 (nan, 0) must be finite, each coordinate within [-1e6, 1e6] m (kMaxCoordinate)");
  route.waypoints[1] = Vector2(1, 1000000.5);
  EXPECT_EQ(refusal([&] { PatrolTask{route}; }),
            "patrol: waypoint 1 (1, 1000000.5) must be finite, each coordinate within [-1e6, 1e6] m "
            "(kMaxCoordinate)");
  route.waypoints[1] = Vector2(1, 0);
  for (const double gain : {nan, inf, 0.0, -1.0}) {
    route.heading_gain = gain;
    EXPECT_EQ(refusal([&] { PatrolTask{route}; }).substr(0, 52), "patrol: heading_gain must be a finite number > 0 1/s")
        << gain;
  }
  const Polytope slot = Polytope::box(Vector2(-0.1, -0.1), Vector2(0.1, 0.1));
  EXPECT_EQ(refusal([&] { FollowTask(0, Vector2(0.5, 0), slot, 0.0, 0.0); }), "no error");
  EXPECT_EQ(refusal([&] { FollowTask(0, Vector2(0.5, 0), slot, 0.0, -0.5); }),
            "follow: heading_gain must be a finite number >= 0 1/s (got -0.5)");
  EXPECT_EQ(refusal([&] { FollowTask(0, Vector2(0.5, 0), slot, 0.0, nan); }),
            "follow: heading_gain must be a finite number >= 0 1/s (got nan)");
  SensingModel sensing;
  EXPECT_EQ(refusal([&] { InterceptTask(0, Vector2(0.3, 0), 0.05, 8, sensing, 0.0); }), "no error");
  EXPECT_EQ(refusal([&] { InterceptTask(0, Vector2(inf, 0), 0.05, 8, sensing); }),
            "intercept: the slot offset must be finite");
  EXPECT_EQ(refusal([&] { InterceptTask(0, Vector2(0.3, 0), 0.05, 8, sensing, inf); }),
            "intercept: heading_gain must be a finite number >= 0 1/s (got inf)");
}

TEST(Interception, EstimatesAreACounterBasedFunctionOfSeedIntruderAndTime) {
  const IntruderPath path = IntruderPath::from_waypoints({Vector2(0, 0), Vector2(1, 0)}, 0.1, true);
  SensingModel sensing;
  sensing.period = 0.2;
  sensing.noise = 0.05;
  const auto a = estimate_intruder(path, sensing, 9, 0, 1.3);
  const auto b = estimate_intruder(path, sensing, 9, 0, 1.39);  // same sensing instant
  EXPECT_EQ(a.position, b.position);
  EXPECT_DOUBLE_EQ(a.sensed_at, 1.2);
  EXPECT_NE(estimate_intruder(path, sensing, 10, 0, 1.3).position, a.position);
  // The noise has the stated standard deviation (a loose statistical check).
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double t = k * 0.2;
    const double e = (estimate_intruder(path, sensing, 1, 0, t).position - path.position(t)).x();
    sum += e;
    sum2 += e * e;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.002);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.05, 0.002);
}

TEST(Interception, TheSetIsThePolygonAboutEstimatePlusSlotInflatedByTheUncertainty) {
  FixedView view({snapshot(pose(0, 0, 0))}, 0, 2.0);
  view.world_.intruders.push_back({"x", IntruderPath::from_waypoints({Vector2(3, 1)}, 1.0, false)});
  SensingModel sensing;
  sensing.uncertainty_radius = 0.06;
  InterceptTask task(0, Vector2(0.3, 0), 0.05, 8, sensing);
  const TaskOutput out = task.update(view);
  const auto ball = out.soft.chebyshev_ball();
  EXPECT_NEAR(ball.center[0], 3.3, 1e-12);
  EXPECT_NEAR(ball.center[1], 1.0, 1e-12);
  EXPECT_NEAR(ball.radius, 0.11, 1e-12);  // radius + uncertainty, the inscribed circle
}

TEST(World, IntruderPathsInterpolateAndLoop) {
  const IntruderPath loop = IntruderPath::from_waypoints({Vector2(0, 0), Vector2(1, 0)}, 0.5, true);
  EXPECT_EQ(loop.position(1.0), Vector2(0.5, 0));
  EXPECT_EQ(loop.position(2.0), Vector2(1, 0));
  EXPECT_EQ(loop.position(3.0), Vector2(0.5, 0));
  EXPECT_EQ(loop.position(4.0), Vector2(0, 0));
  const IntruderPath samples = IntruderPath::from_samples({0, 1, 3}, {Vector2(0, 0), Vector2(1, 0), Vector2(1, 2)});
  EXPECT_EQ(samples.position(2.0), Vector2(1, 1));
  EXPECT_EQ(samples.position(9.0), Vector2(1, 2));
  EXPECT_THROW(IntruderPath::from_samples({0, 0}, {Vector2(0, 0), Vector2(1, 0)}), InputError);
}

TEST(PathClearance, MinimumDistanceAlongAnArcMatchesBruteForce) {
  const Unicycle model(1.0, 2.0);
  Random rng(64);
  for (int trial = 0; trial < 400; ++trial) {
    SCOPED_TRACE("seed 64 trial " + std::to_string(trial));
    const double qx = rng.uniform(-1, 1), qy = rng.uniform(-1, 1), qtheta = rng.uniform(-3, 3);
    const StateVector q = pose(qx, qy, qtheta);
    InputVector u(2);
    u << rng.uniform(0, 1), rng.uniform(-1, 1);
    const double dt = rng.log_uniform(1e-3, 1.0);
    const Vector2 p = rng.point(1.5);
    double brute = 1e300;
    for (int k = 0; k <= 10000; ++k) {
      const StateVector s = model.advance(q, u, dt * k / 10000);
      brute = std::min(brute, (Vector2(s[0], s[1]) - p).norm());
    }
    const double d = min_distance_along_arc(q, u, dt, model, p);
    EXPECT_LE(d, brute + 1e-12);
    EXPECT_GE(d, brute - 1e-4 * dt - 1e-12);  // the brute force's own grid error: v·dt/10⁴
  }
}

}  // namespace
}  // namespace viabot
