// The ready scenarios of scenarios/, run whole, checked on robust quantities
// (violations, clearances, times, fractions), not on bytes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "viabot/app/run_scenario.hpp"
#include "viabot/app/scenario_builder.hpp"
#include "viabot/io/scenario.hpp"
#include "viabot/sim/patrol_task.hpp"

namespace viabot {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(VIABOT_SOURCE_DIR) / "scenarios";

struct Sample {
  double t;
  Vector2 x;
  double theta, v, w;
  Mode mode;
  std::string behavior;
};
struct Event {
  double t;
  int robot;
  std::string kind, detail;
};

class Recorder final : public RunObserver {
 public:
  void on_sample(double t, int robot, const StateVector& q, const InputVector& u, Mode mode,
                 const std::string& behavior) override {
    samples[robot].push_back({t, Vector2(q[0], q[1]), q[2], u[0], u[1], mode, behavior});
  }
  void on_event(double t, int robot, std::string_view kind, const std::string& detail) override {
    events.push_back({t, robot, std::string(kind), detail});
  }
  void on_set(double t, int robot, const std::string&, std::string_view role, const Polytope& set) override {
    if (role == "soft") soft_sets[robot].push_back({t, set});
  }
  std::map<int, std::vector<Sample>> samples;
  std::vector<Event> events;
  std::map<int, std::vector<std::pair<double, Polytope>>> soft_sets;
  std::vector<Event> of_kind(int robot, const std::string& kind) const {
    std::vector<Event> out;
    for (const auto& e : events) {
      if (e.robot == robot && e.kind == kind) out.push_back(e);
    }
    return out;
  }
};

struct ScenarioRun {
  io::ScenarioSpec spec;
  Recorder recorded;
  RunStats stats;
  int index(const std::string& name) const {
    for (std::size_t i = 0; i < spec.robots.size(); ++i) {
      if (spec.robots[i].name == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no robot " << name;
    return 0;
  }
  const RobotStats& robot(const std::string& name) const { return stats.robots[static_cast<std::size_t>(index(name))]; }
};

ScenarioRun run(const std::string& relative) {
  ScenarioRun r;
  r.spec = io::load_scenario_file(kScenarios / relative);
  BuiltScenario built = build_scenario(r.spec);
  r.stats = built.simulation.run(r.recorded);
  EXPECT_TRUE(r.stats.completed);
  return r;
}

void expect_no_violations(const ScenarioRun& r) {
  for (const auto& s : r.stats.robots) {
    EXPECT_EQ(s.viability_violations, 0) << s.name;
    EXPECT_EQ(s.hard_violations, 0) << s.name;
    EXPECT_EQ(s.input_violations, 0) << s.name;
    EXPECT_LE(s.max_viability_exit, 1e-9) << s.name;
  }
}

// Fraction of the samples of robot i with t in [from, to] that are viable.
double fraction_viable(const ScenarioRun& r, int i, double from, double to) {
  int n = 0, in = 0;
  for (const auto& s : r.recorded.samples.at(i)) {
    if (s.t < from || s.t > to) continue;
    ++n;
    in += s.mode == Mode::kViable;
  }
  return n ? static_cast<double>(in) / n : 0.0;
}

TEST(ReadyScenarios, Fig4EntersThroughTheInactiveControllerSlidesAndNeverLeaves) {
  const ScenarioRun r = run("paper/fig4_elliptic.yaml");
  expect_no_violations(r);
  const auto& samples = r.recorded.samples.at(0);
  ASSERT_EQ(samples.front().mode, Mode::kNotViable);  // starts outside: z1
  const auto enter = r.recorded.of_kind(0, "enter");
  ASSERT_EQ(enter.size(), 1u);
  ASSERT_TRUE(r.robot("robot").time_to_enter.has_value());
  EXPECT_DOUBLE_EQ(*r.robot("robot").time_to_enter, enter[0].t);
  EXPECT_TRUE(r.recorded.of_kind(0, "leave").empty());
  const Polytope arena = Polytope::regular_polygon(15, 0.3);
  int border = 0, interior_after_border = 0, elliptic = 0, after = 0;
  for (const auto& s : samples) {
    if (s.t < enter[0].t) {
      EXPECT_EQ(s.mode, Mode::kNotViable);
      continue;
    }
    ++after;
    ASSERT_EQ(s.mode, Mode::kViable) << "t = " << s.t;
    const double gap = -arena.max_violation(s.x);
    if (gap < 1e-9) ++border;
    if (border > 0 && gap > 0.01) ++interior_after_border;
    // The elliptic motion itself: the projection of p = (cos θ, sin θ, 1)
    // onto U = [0, 0.1] × [−0.5, 0.5] is (0.1, 0.5).
    if (s.v == 0.1 && s.w == 0.5) ++elliptic;
  }
  EXPECT_GT(border, 20) << "it slides along the border";
  EXPECT_GT(interior_after_border, 100) << "and goes back into the interior";
  EXPECT_GT(elliptic, after / 2) << "inside, it mostly follows the elliptic profile unchanged";
}

TEST(ReadyScenarios, Fig5NeverCloserThanTheSafetyDistanceAndGoesOnWhenClear) {
  const ScenarioRun r = run("paper/fig5_obstacle.yaml");
  expect_no_violations(r);
  const auto& robot = r.robot("robot");
  ASSERT_EQ(robot.clearances.size(), 1u);
  EXPECT_GE(robot.clearances[0].min_clearance, -1e-9);        // never inside the safety disk
  EXPECT_LT(robot.clearances[0].min_clearance, 1e-3);         // and it did meet it
  // Once clear of the obstacle, the elliptic motion goes on: in the last
  // half of the run the command is the unconstrained (0.1, 0.5) most of the time.
  const auto& samples = r.recorded.samples.at(0);
  int late = 0, elliptic = 0;
  for (const auto& s : samples) {
    if (s.t < 30) continue;
    ++late;
    elliptic += s.v == 0.1 && s.w == 0.5;
  }
  EXPECT_GT(elliptic, late * 8 / 10);
}

TEST(ReadyScenarios, Fig6FollowersReachTheirSetsAndStay) {
  const ScenarioRun r = run("paper/fig6_formation.yaml");
  expect_no_violations(r);
  const double half = r.spec.duration / 2;
  for (const char* name : {"f1", "f2"}) {
    SCOPED_TRACE(name);
    const int i = r.index(name);
    EXPECT_EQ(r.recorded.samples.at(i).front().mode, Mode::kNotViable);
    EXPECT_TRUE(r.robot(name).time_to_enter.has_value());
    EXPECT_GE(fraction_viable(r, i, half, r.spec.duration), 0.95);
  }
}

TEST(ReadyScenarios, PatrolVisitsEveryWaypointInOrderLapAfterLapInsideTheCorridors) {
  const ScenarioRun r = run("surveillance/patrol.yaml");
  expect_no_violations(r);
  const auto& patrol = std::get<io::PatrolBehavior>(r.spec.robots[0].behavior.kind);
  PatrolRoute route{patrol.waypoints, patrol.closed, patrol.width, patrol.speed, patrol.tolerance};
  const PatrolTask task(route);
  const auto visits = r.recorded.of_kind(0, "waypoint");
  const int n = static_cast<int>(patrol.waypoints.size());
  ASSERT_GE(static_cast<int>(visits.size()), 2 * n) << "at least two laps";
  const auto& samples = r.recorded.samples.at(0);
  for (std::size_t k = 0; k < visits.size(); ++k) {
    const int expected = (static_cast<int>(k) + 1) % n;  // leg k runs to waypoint k+1
    EXPECT_EQ(visits[k].detail, std::to_string(expected)) << "visit " << k;
    // Visited within tolerance: the sample at the handover is that close.
    for (const auto& s : samples) {
      if (s.t == visits[k].t) {
        EXPECT_LE((s.x - patrol.waypoints[static_cast<std::size_t>(expected)]).norm(), patrol.tolerance + 1e-12);
      }
    }
  }
  // Once it has entered the route, it never leaves the union of the corridors.
  const double entered = *r.robot("guard").time_to_enter;
  for (const auto& s : samples) {
    if (s.t < entered) continue;
    double best = 1e300;
    for (int leg = 0; leg < task.leg_count(); ++leg) best = std::min(best, task.corridor(leg).max_violation(s.x));
    ASSERT_LE(best, 1e-9) << "t = " << s.t;
  }
}

TEST(ReadyScenarios, InterceptionReachesTheRegionInTimeAndKeepsTheIntruderSurrounded) {
  const ScenarioRun r = run("surveillance/intercept.yaml");
  expect_no_violations(r);
  ASSERT_EQ(r.stats.intruders.size(), 1u);
  const auto& i = r.stats.intruders[0];
  ASSERT_TRUE(i.time_reached.has_value());
  // A bound from the speeds and the distance: every interceptor can turn
  // round (π / (w_scale·w_max)) and close the initial distance to its slot
  // at the speed it has over the intruder's.
  double bound = 0;
  const auto& intruder = r.spec.intruders[0];
  for (const auto& robot : r.spec.robots) {
    const auto& m = std::get<io::UnicycleModelSpec>(robot.model);
    const double distance = (Vector2(robot.start[0], robot.start[1]) - intruder.waypoints[0]).norm() + 0.35;
    bound = std::max(bound, std::numbers::pi / (m.w_scale * m.w_max) + distance / (m.v_max - intruder.speed));
  }
  EXPECT_LE(*i.time_reached, bound);
  EXPECT_GE(i.fraction_surrounded_after_reached, 0.9);
}

TEST(ReadyScenarios, FormationPatrolKeepsClearOfObstaclesAndInFormation) {
  const ScenarioRun r = run("surveillance/formation_patrol.yaml");
  expect_no_violations(r);
  for (const auto& s : r.stats.robots) {
    for (const auto& c : s.clearances) EXPECT_GE(c.min_clearance, -1e-9) << s.name << " " << c.obstacle;
  }
  EXPECT_GE(r.recorded.of_kind(r.index("leader"), "waypoint").size(), 4u) << "a full lap";
  const double half = r.spec.duration / 2;
  for (const char* name : {"left", "right"}) {
    EXPECT_GE(fraction_viable(r, r.index(name), half, r.spec.duration), 0.8) << name;
  }
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Twice, the second time through run_scenario's overload that releases the
// spec before the run.
TEST(ReadyScenarios, TheSameScenarioGivesByteIdenticalOutputsTwice) {
  const auto base = std::filesystem::temp_directory_path() / ("viabot_determinism_" + std::to_string(::getpid()));
  std::filesystem::remove_all(base);
  for (const char* scenario : {"paper/fig4_elliptic.yaml", "paper/fig5_obstacle.yaml", "paper/fig6_formation.yaml",
                               "surveillance/patrol.yaml", "surveillance/intercept.yaml",
                               "surveillance/formation_patrol.yaml"}) {
    SCOPED_TRACE(scenario);
    const auto spec = io::load_scenario_file(kScenarios / scenario);
    std::string first[4];
    for (int k = 0; k < 2; ++k) {
      RunRequest request;
      request.out = base / std::to_string(k);
      if (k == 0) {
        run_scenario(spec, request);
      } else {
        // The second run releases its spec once the simulation is built:
        // the same bytes, so nothing built kept a reference into it.
        io::ScenarioSpec released = spec;
        run_scenario(std::move(released), request);
        EXPECT_TRUE(released.robots.empty() && released.behaviors.empty());  // NOLINT(bugprone-use-after-move)
      }
      int f = 0;
      for (const char* file : {"trajectory.csv", "events.csv", "sets.json", "summary.json"}) {
        const std::string bytes = slurp(request.out / file);
        ASSERT_FALSE(bytes.empty()) << file;
        if (k == 0) first[f] = bytes;
        else EXPECT_TRUE(bytes == first[f]) << file << " differs between two runs";
        ++f;
      }
    }
  }
  std::filesystem::remove_all(base);
}

// The loader's output estimate (max_output_bytes) counts the trajectory rows
// the run will write: every K-th sample and the last, or none. Checked
// against the rows a run really writes, for sample counts that K divides
// and does not, K = 1 to beyond the run, and no trajectory: the limit of
// exactly 160 bytes per written row loads, one byte less is refused.
TEST(ReadyScenarios, TheOutputEstimateCountsTheRowsThatWillBeWritten) {
  const auto base = std::filesystem::temp_directory_path() / ("viabot_rows_" + std::to_string(::getpid()));
  std::filesystem::remove_all(base);
  for (const int steps : {1, 7, 10, 12}) {
    const std::string text = "dt: 0.25\nduration: " + std::to_string(0.25 * steps) +
                             "\nrobots:\n"
                             "  - {name: a, model: {type: unicycle, v_max: 1, w_max: 1}, start: [0, 0, 0], "
                             "behavior: {profile: forward}}\n"
                             "  - {name: b, model: {type: unicycle, v_max: 1, w_max: 1}, start: [0, 5, 0], "
                             "behavior: {profile: forward}}\n";
    for (const std::int64_t every : {1, 2, 3, 5, 10, 20}) {
      for (const bool trajectory : {true, false}) {
        SCOPED_TRACE(std::to_string(steps) + " steps, every " + std::to_string(every) +
                     (trajectory ? "" : ", no trajectory"));
        io::LoadOptions options;
        options.record_every = every;
        options.trajectory = trajectory;
        RunRequest request;
        request.out = base / "run";
        request.force = true;
        request.record_every = every;
        request.trajectory = trajectory;
        run_scenario(io::parse_scenario(text, "rows.yaml", options), request);
        std::ifstream csv(request.out / "trajectory.csv");
        std::int64_t rows = -1;  // the header
        for (std::string line; std::getline(csv, line);) ++rows;
        ASSERT_GE(rows, 0);
        EXPECT_EQ(rows == 0, !trajectory);
        options.max_output_bytes = std::max<std::int64_t>(1, rows * io::Limits::kEstimatedBytesPerSample);
        EXPECT_NO_THROW((void)io::parse_scenario(text, "rows.yaml", options));
        if (rows > 0) {
          options.max_output_bytes = rows * io::Limits::kEstimatedBytesPerSample - 1;
          EXPECT_THROW((void)io::parse_scenario(text, "rows.yaml", options), io::ScenarioError);
        }
      }
    }
  }
  std::filesystem::remove_all(base);
}

// Two facing rows of 100 robots, 4 m apart along each row, 24 m between the
// rows, each robot heading for the far side: they meet after about 10 s, and
// from about 5 s on every robot's avoidance rows change at most instants,
// so that sets.json holds a set per robot and instant or so.
std::string facing_rows_scenario() {
  std::ostringstream y;
  y.precision(17);
  y << "dt: 0.25\nduration: 20\nseed: 1\nbehaviors:\n  clear: {avoid_robots: {radius: 1.5, range: 15}}\n";
  for (int i = 0; i < 200; ++i) {
    const double x = 4.0 * (i % 100) + (i < 100 ? 0.0 : 2.0);
    y << "  go" << i << ": {compose: [to" << i << ", clear]}\n  to" << i << ": {profile: {goto: {point: [" << x
      << ", " << (i < 100 ? 30.0 : -6.0) << "], speed: 1, slow_radius: 1}}}\n";
  }
  y << "robots:\n";
  for (int i = 0; i < 200; ++i) {
    const double x = 4.0 * (i % 100) + (i < 100 ? 0.0 : 2.0);
    y << "  - {name: r" << i << ", model: {type: unicycle, v_max: 2, w_max: 2}, start: [" << x << ", "
      << (i < 100 ? 0.0 : 24.0) << ", " << (i < 100 ? 1.0 : -1.0) * std::numbers::pi / 2 << "], behavior: go" << i
      << "}\n";
  }
  return y.str();
}

// The output folder is the same to the byte on any number of threads: with
// several, the rows and sets are formatted on the worker threads
// (RunObserver::prepares()) and written block after block.
TEST(ReadyScenarios, OutputFolderIsTheSameForAnyThreadCount) {
  const auto base = std::filesystem::temp_directory_path() / ("viabot_threads_" + std::to_string(::getpid()));
  std::filesystem::remove_all(base);
  const io::ScenarioSpec spec = io::parse_scenario(facing_rows_scenario(), "facing_rows.yaml");
  std::map<std::string, std::string> reference;
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    RunRequest request;
    request.out = base / ("t" + std::to_string(threads));
    request.threads = threads;
    const RunResult result = run_scenario(spec, request);
    ASSERT_TRUE(result.stats.completed);
    EXPECT_GE(result.stats.min_robot_separation, 3.0);
    for (const char* name : {"trajectory.csv", "sets.json", "events.csv"}) {
      const std::string text = slurp(request.out / name);
      if (threads == 1) {
        reference[name] = text;
      } else {
        EXPECT_TRUE(text == reference[name]) << name << " differs from one thread's";
      }
    }
  }
  // A row per robot and sample; several sets per robot, most of them after t = 0.
  EXPECT_EQ(std::count(reference["trajectory.csv"].begin(), reference["trajectory.csv"].end(), '\n'), 1 + 200 * 81);
  EXPECT_GT(std::count(reference["sets.json"].begin(), reference["sets.json"].end(), '\n'), 200 * 20);
  std::filesystem::remove_all(base);
}

}  // namespace
}  // namespace viabot
