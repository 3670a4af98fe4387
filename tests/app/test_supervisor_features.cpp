// Supervisor features end to end, from scenario text: the paper's remedy for
// the trivial trajectory, a delayed formation link, polygon obstacles,
// interception of a moving intruder, and robot avoidance's liveness gains.
#include <gtest/gtest.h>

#include "viabot/app/scenario_builder.hpp"
#include "viabot/io/scenario.hpp"

namespace viabot {
namespace {

struct Collected final : RunObserver {
  void on_sample(double t, int robot, const StateVector& q, const InputVector&, Mode mode,
                 const std::string&) override {
    if (robot == 0) {
      positions.emplace_back(q[0], q[1]);
      times.push_back(t);
      modes.push_back(mode);
    }
  }
  void on_event(double t, int robot, std::string_view kind, const std::string& detail) override {
    events.push_back({t, robot, std::string(kind), detail});
  }
  struct Event {
    double t;
    int robot;
    std::string kind, detail;
  };
  int count(const std::string& kind) const {
    int n = 0;
    for (const auto& e : events) n += e.kind == kind;
    return n;
  }
  std::vector<Vector2> positions;
  std::vector<double> times;
  std::vector<Mode> modes;
  std::vector<Event> events;
};

RunStats run_text(const std::string& yaml, Collected& out) {
  const auto spec = io::parse_scenario(yaml, "test.yaml");
  BuiltScenario built = build_scenario(spec);
  return built.simulation.run(out);
}

// Robots with the same model parameters share one model (they are
// immutable); different parameters or types get their own.
TEST(ScenarioBuilder, RobotsWithTheSameModelShareIt) {
  const auto spec = io::parse_scenario(R"(
dt: 0.1
duration: 1
behaviors:
  stay: {profile: zero}
robots:
  - {name: a, model: {type: unicycle, v_max: 0.5, w_max: 1.0}, start: [0, 0, 0], behavior: stay}
  - {name: b, model: {type: unicycle, v_max: 0.5, w_max: 1.0}, start: [5, 0, 0], behavior: stay}
  - {name: c, model: {type: unicycle, v_max: 0.6, w_max: 1.0}, start: [10, 0, 0], behavior: stay}
  - {name: d, model: {type: car, v_max: 0.5, r_min: 1.0}, start: [15, 0, 0], behavior: stay}
  - {name: e, model: {type: car, v_max: 0.5, r_min: 1.0}, start: [20, 0, 0], behavior: stay}
)",
                                       "models.yaml");
  const BuiltScenario built = build_scenario(spec);
  const Simulation& sim = built.simulation;
  EXPECT_EQ(&sim.robot_model(0), &sim.robot_model(1));
  EXPECT_NE(&sim.robot_model(0), &sim.robot_model(2));
  EXPECT_NE(&sim.robot_model(0), &sim.robot_model(3));
  EXPECT_EQ(&sim.robot_model(3), &sim.robot_model(4));
  EXPECT_EQ(sim.robot_model(3).type_name(), "car");
}

// The drawing box is the scene grown by its larger side, within the
// coordinate range: a scene reaching towards ±kMaxCoordinate gets a box
// that a set may have (Polytope::box refuses anything beyond), and a scene
// well inside it gets the plain grown box.
TEST(ScenarioBuilder, TheDrawingBoxStaysWithinTheCoordinateRange) {
  const char* kTemplate = R"(
dt: 0.1
duration: 1
robots:
  - {name: a, model: {type: unicycle, v_max: 0.5, w_max: 1.0}, start: [X0, 0, 0], behavior: {profile: forward}}
  - {name: b, model: {type: unicycle, v_max: 0.5, w_max: 1.0}, start: [X1, 2, 0], behavior: {profile: forward}}
)";
  const auto box_of = [&](const std::string& x0, const std::string& x1) {
    std::string text = kTemplate;
    text.replace(text.find("X0"), 2, x0);
    text.replace(text.find("X1"), 2, x1);
    return build_scenario(io::parse_scenario(text, "edge.yaml")).drawing_box;
  };
  const Box2 inside = box_of("-1", "3");  // 4 m by 2 m, grown by 4 m
  EXPECT_EQ(inside, (Box2{-5.0, -4.0, 7.0, 6.0}));
  const Box2 edge = box_of("999999.5", "999000");  // 999.5 m wide, at the range's east edge
  EXPECT_EQ(edge, (Box2{999000.0 - 999.5, -999.5, 1e6, 2.0 + 999.5}));
  const Box2 whole = box_of("-1e6", "1e6");
  EXPECT_EQ(whole, (Box2{-1e6, -1e6, 1e6, 1e6}));
  for (const Box2& b : {inside, edge, whole}) {
    EXPECT_NO_THROW(Polytope::box(Vector2(b.x_min, b.y_min), Vector2(b.x_max, b.y_max)));
  }
}

// A robot on the border of a box, heading straight out, with a pure forward
// profile: only the trivial trajectory is viable (DESIGN point 5).
const char* kStuck = R"(
dt: 0.05
duration: 6
remedy: {enabled: REMEDY, stuck_time: 0.5}
sets:
  room: {box: {min: [-1, -1], max: [1, 1]}}
behaviors:
  ahead: {set: room, profile: forward}
robots:
  - name: r
    model: {type: unicycle, v_max: 0.5, w_max: 1.0}
    start: [1, 0, 0]
    behavior: ahead
)";

std::string with_remedy(bool on) {
  std::string s = kStuck;
  s.replace(s.find("REMEDY"), 6, on ? "true" : "false");
  return s;
}

TEST(Remedy, WithoutItTheStuckRobotIsReportedAndStaysPut) {
  Collected c;
  const RunStats stats = run_text(with_remedy(false), c);
  EXPECT_EQ(c.count("stuck"), 1);
  EXPECT_EQ(c.count("remedy"), 0);
  EXPECT_EQ(stats.robots[0].stuck_events, 1);
  EXPECT_EQ(c.positions.back(), Vector2(1, 0));
}

TEST(Remedy, TheNewSetContainsTheRobotInItsInteriorAndLetsItMove) {
  Collected c;
  const RunStats stats = run_text(with_remedy(true), c);
  ASSERT_GE(c.count("remedy"), 1);
  EXPECT_EQ(stats.robots[0].remedies, c.count("remedy"));
  // After the remedy the robot leaves the trivial trajectory: it moves
  // forward, into C' (beyond the old border), and C is restored later.
  double farthest = 0;
  for (const auto& x : c.positions) farthest = std::max(farthest, x.x());
  EXPECT_GT(farthest, 1.05);
  EXPECT_GE(c.count("remedy_end"), 1);
  EXPECT_EQ(stats.robots[0].viability_violations, 0);
  EXPECT_EQ(stats.robots[0].hard_violations, 0);
}

TEST(Formation, ADelayedLinkMakesTheSlotLagTheLeader) {
  const char* yaml = R"(
dt: 0.01
duration: 20
behaviors:
  go: {profile: forward}
  slot: {follow: {leader: lead, offset: [-0.3, 0], delay: DELAY, set: {polygon: {facets: 8, radius: 0.05}}}}
robots:
  - name: lead
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: go
  - name: f
    model: {type: unicycle, v_max: 0.3, w_max: 2.0}
    start: [-0.3, 0, 0]
    behavior: slot
)";
  auto distance_behind = [&](const std::string& delay) {
    std::string text = yaml;
    text.replace(text.find("DELAY"), 5, delay);
    struct Last final : RunObserver {
      void on_sample(double, int robot, const StateVector& q, const InputVector&, Mode, const std::string&) override {
        x[robot] = q[0];
      }
      double x[2] = {0, 0};
    } last;
    const auto spec = io::parse_scenario(text, "delay.yaml");
    BuiltScenario built = build_scenario(spec);
    built.simulation.run(last);
    return last.x[0] - last.x[1];
  };
  const double no_delay = distance_behind("0");
  const double delayed = distance_behind("2.0");
  EXPECT_NEAR(no_delay, 0.3, 0.05);
  // The slot is where the leader was 2 s ago, 0.2 m further back.
  EXPECT_NEAR(delayed - no_delay, 0.2, 0.05);
}

TEST(ObstacleAvoidance, PolygonObstaclesAreNeverEntered) {
  const char* yaml = R"(
dt: 0.02
duration: 30
behaviors:
  go: {profile: {goto: {point: [4, 0.05], speed: 0.3}}}
  wall:
    obstacle_avoidance:
      polygons: [[[1.8, -0.5], [2.2, -0.5], [2.2, 0.5], [1.8, 0.5]]]
      safety_distance: 0.1
      width: 0.3
  careful: {compose: [go, wall]}
robots:
  - name: r
    model: {type: unicycle, v_max: 0.5, w_max: 2.0}
    start: [0, 0, 0]
    behavior: careful
)";
  Collected c;
  const RunStats stats = run_text(yaml, c);
  ASSERT_EQ(stats.robots[0].clearances.size(), 1u);
  EXPECT_GE(stats.robots[0].clearances[0].min_clearance, -1e-9);
  EXPECT_LT(stats.robots[0].clearances[0].min_clearance, 0.01);  // it did reach the wall
  EXPECT_EQ(stats.robots[0].hard_violations, 0);
}

TEST(Interception, AMovingIntruderIsTrackedIntoItsSet) {
  const char* yaml = R"(
dt: 0.02
duration: 30
sensing: {period: 0.1, noise: 0.0, uncertainty_radius: 0.0}
intruders:
  - name: x
    waypoints: [[1, 0], [2, 0]]
    speed: 0.05
behaviors:
  chase: {intercept: {intruder: x, radius: 0.1}}
robots:
  - name: r
    model: {type: unicycle, v_max: 0.4, w_max: 2.0}
    start: [0, 0, 0]
    behavior: chase
)";
  Collected c;
  const RunStats stats = run_text(yaml, c);
  ASSERT_EQ(stats.intruders.size(), 1u);
  ASSERT_TRUE(stats.intruders[0].time_reached.has_value());
  EXPECT_LT(*stats.intruders[0].time_reached, 10.0);
  // In its set at the end: within radius of the intruder, which is at (2, 0)
  // by then (1 m at 0.05 m/s takes 20 s).
  EXPECT_LE((c.positions.back() - Vector2(2, 0)).norm(), 0.11);
}

// Two robots head-on, each bound for the other's start. The position rows
// alone stop them face to face (the gap closes to 2r, and neither may
// cross its half); the liveness terms turn them past each other. With the
// three gains at 0 in the scenario the task gives no profile: the gains
// reach it.
std::string head_on(const std::string& gains) {
  return R"(
dt: 0.1
duration: 40
behaviors:
  east: {profile: {goto: {point: [10, 0], speed: 1.0}}}
  west: {profile: {goto: {point: [0, 0], speed: 1.0}}}
  clear: {avoid_robots: {radius: 0.5, range: 4)" + gains + R"(}}
  go_east: {compose: [east, clear]}
  go_west: {compose: [west, clear]}
robots:
  - {name: a, model: {type: unicycle, v_max: 1.5, w_max: 2.0}, start: [0, 0, 0], behavior: go_east}
  - {name: b, model: {type: unicycle, v_max: 1.5, w_max: 2.0}, start: [10, 0, 3.141592653589793], behavior: go_west}
)";
}

TEST(RobotAvoidance, TheScenarioGainsReachTheTask) {
  Collected passing, frozen;
  const RunStats with_gains = run_text(head_on(""), passing);
  const RunStats without = run_text(head_on(", pass_gain: 0, yield_gain: 0, slide_speed: 0"), frozen);
  EXPECT_EQ(with_gains.robots_at_goal, 2);
  EXPECT_EQ(without.robots_at_goal, 0);
  EXPECT_GE(frozen.count("deadlock"), 2);
  for (const RunStats* s : {&with_gains, &without}) {
    EXPECT_GE(s->min_robot_separation, 1.0);
    for (const auto& r : s->robots) EXPECT_EQ(r.hard_violations, 0);
  }
  // Face to face: the gap is gone, to the rows' rounding margin.
  EXPECT_LT(without.min_robot_separation, 1.0 + 1e-6);
}

}  // namespace
}  // namespace viabot
