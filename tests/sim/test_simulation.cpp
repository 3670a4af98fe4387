// The simulator on fleets: robot avoidance in RVO2's Circle for unicycles
// (issue 5), thread-count bit-identity, recording options that leave the
// counters alone, and deadlock events.
#include "viabot/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fleet_scenes.hpp"
#include "support/test_seed.hpp"
#include "support/uniform_draws.hpp"
#include "viabot/core/error.hpp"
#include "viabot/models/unicycle.hpp"
#include "viabot/sim/avoid_robots_task.hpp"
#include "viabot/sim/circle_fleet.hpp"

namespace viabot {
namespace {

constexpr double kRadius = 1.5;

// RVO2's Circle (circle_fleet.hpp): n robots 5 m apart, preferred speed
// 1 m/s, v_max 2 m/s, range 15 m, dt 0.25 s.
Simulation make_circle(int n, double duration, double pass_gain = AvoidRobotsTask::kDefaultPassGain) {
  CircleFleet fleet;
  fleet.robots = n;
  fleet.safety_radius = kRadius;
  fleet.duration = duration;
  fleet.pass_gain = pass_gain;
  return make_circle_fleet(fleet);
}

// Writes every call, numbers at full precision, so that two runs can be
// compared byte for byte.
class TextObserver final : public RunObserver {
 public:
  // prepare_every > 0: the observer prepares its samples and sets on the
  // worker threads (RunObserver::prepares()), the same lines, except those
  // of robots whose index is a multiple of prepare_every, which it declines
  // and so gets through on_sample() / on_set(): both paths in one run.
  explicit TextObserver(int prepare_every = 0) : prepare_every_(prepare_every) { out_.precision(17); }

  void on_sample(double t, int robot, const StateVector& q, const InputVector& u, Mode mode,
                 const std::string& behavior) override {
    out_ << sample_line(t, robot, q, u, mode, behavior);
    ++samples_;
  }
  void on_event(double t, int robot, std::string_view kind, const std::string& detail) override {
    out_ << "e " << t << ' ' << robot << ' ' << kind << ' ' << detail << '\n';
    if (kind == "deadlock") ++deadlocks_;
  }
  void on_set(double t, int robot, const std::string& behavior, std::string_view role, const Polytope& set) override {
    out_ << set_line(t, robot, behavior, role, set);
  }

  bool prepares() const override { return prepare_every_ > 0; }
  bool prepare_sample(double t, int robot, const StateVector& q, const InputVector& u, Mode mode,
                      const std::string& behavior, std::string& text) const override {
    if (robot % prepare_every_ == 0) return false;
    text += sample_line(t, robot, q, u, mode, behavior);
    return true;
  }
  bool prepare_set(double t, int robot, const std::string& behavior, std::string_view role, const Polytope& set,
                   std::string& text) const override {
    if (robot % prepare_every_ == 0) return false;
    text += set_line(t, robot, behavior, role, set);
    return true;
  }
  void on_prepared_sample(std::string_view text) override {
    out_ << text;
    ++samples_;
    ++prepared_;
  }
  void on_prepared_set(std::string_view text) override {
    out_ << text;
    ++prepared_;
  }

  std::string text() const { return out_.str(); }
  int samples() const { return samples_; }
  int deadlocks() const { return deadlocks_; }
  int prepared() const { return prepared_; }

 private:
  static std::string sample_line(double t, int robot, const StateVector& q, const InputVector& u, Mode mode,
                                 const std::string& behavior) {
    std::ostringstream o;
    o.precision(17);
    o << "s " << t << ' ' << robot << ' ' << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << u[0] << ' ' << u[1] << ' '
      << to_string(mode) << ' ' << behavior << '\n';
    return o.str();
  }
  static std::string set_line(double t, int robot, const std::string& behavior, std::string_view role,
                              const Polytope& set) {
    std::ostringstream o;
    o.precision(17);
    o << "c " << t << ' ' << robot << ' ' << behavior << ' ' << role << ' ' << set.to_string() << '\n';
    return o.str();
  }

  int prepare_every_;
  std::ostringstream out_;
  int samples_ = 0;
  int deadlocks_ = 0;
  int prepared_ = 0;
};

std::string stats_text(const RunStats& s) {
  std::ostringstream o;
  o.precision(17);
  o << s.steps << ' ' << s.min_robot_separation << ' ' << s.robots_at_goal << '\n';
  for (const auto& r : s.robots) {
    o << r.name << ' ' << r.samples << ' ' << r.samples_viable << ' ' << r.hard_violations << ' ' << r.max_hard_exit
      << ' ' << r.viability_violations << ' ' << r.min_robot_distance << ' ' << r.path_length << ' '
      << r.deadlock_events << ' ' << (r.time_to_goal ? *r.time_to_goal : -1.0) << '\n';
  }
  return o.str();
}

TEST(SimulationFleet, Circle100KeepsSeparationAndNamesDeadlocks) {
  // Three times the straight-line time 2R/1 m/s, as issue 5 asks.
  const int n = 100;
  const double straight = 2 * 5.0 * n / (2 * std::numbers::pi);
  Simulation sim = make_circle(n, std::ceil(3 * straight));
  TextObserver obs;
  const RunStats stats = sim.run(obs);
  ASSERT_TRUE(stats.completed);
  EXPECT_GE(stats.min_robot_separation, 2 * kRadius);  // to the last bit (the rows' rounding margin)
  std::int64_t hard = 0;
  for (const auto& r : stats.robots) hard += r.hard_violations;
  EXPECT_EQ(hard, 0);
  EXPECT_EQ(stats.robots_with_goal, n);
  // Issue 5 asks for 95 of 100. The escape-cone rule with the right-hand
  // bias, side commitment and priority yield brings all 100 (docs/fleet.md;
  // neighbouring gains give 97–100, some weak ones far fewer), many of them
  // after a stall long enough for a deadlock event. Pinned at the target.
  EXPECT_GE(stats.robots_at_goal, 95) << "robots at their antipodes";
  for (const auto& r : stats.robots) {
    if (!r.time_to_goal) {
      EXPECT_GE(r.deadlock_events, 1) << r.name << " missed its goal without a deadlock event";
    }
  }
}

TEST(SimulationFleet, CircleFleetBuilder) {
  CircleFleet fleet;
  fleet.robots = 4;
  Simulation sim = make_circle_fleet(fleet);
  ASSERT_EQ(sim.robot_count(), 4);
  // Three times the straight-line time 2R / 1 m/s, R = 4·5 m / 2π (19.1 s),
  // rounded up to whole samples of 0.25 s.
  EXPECT_EQ(sim.options().duration, 19.25);
  fleet.robots = 0;
  try {
    make_circle_fleet(fleet);
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robots must be at least 1 (got 0)"), std::string::npos) << e.what();
  }
}

TEST(SimulationFleet, Circle1000FewStepsNoCollision) {
  Simulation sim = make_circle(1000, 2.5);
  RunObserver quiet;
  const RunStats stats = sim.run(quiet);
  EXPECT_GE(stats.min_robot_separation, 2 * kRadius);  // to the last bit (the rows' rounding margin)
  EXPECT_LE(stats.min_robot_separation, 5.0 + 1e-9);  // the neighbours on the circle are seen
}

TEST(SimulationFleet, OutputIsBitIdenticalForAnyThreadCount) {
  std::string reference, reference_stats;
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    Simulation sim = make_circle(80, 30.0);
    sim.set_execution({threads, 1, true, 1});  // every thread started, however few robots
    TextObserver obs;
    const RunStats stats = sim.run(obs);
    if (threads == 1) {
      reference = obs.text();
      reference_stats = stats_text(stats);
      EXPECT_EQ(obs.samples(), 80 * 121);
    } else {
      EXPECT_TRUE(obs.text() == reference) << "observer calls differ";
      EXPECT_EQ(stats_text(stats), reference_stats);
    }
  }
}

// Every observer call, as text, and the counters of `sim` run on `threads`
// threads, each of them started however few robots there are.
std::string run_as_text(Simulation sim, int threads) {
  sim.set_execution({threads, 1, true, 1});
  TextObserver obs;
  const RunStats stats = sim.run(obs);
  return obs.text() + stats_text(stats);
}

// An observer that prepares its records on the worker threads gets the same
// bytes in the same order as one that does not, on any number of threads:
// the prepared records and the declined ones (every third robot's) are
// interleaved as they were made, with the events between them.
TEST(SimulationFleet, PreparedRecordsArriveAsTheOthersForAnyThreadCount) {
  const std::string reference = run_as_text(make_circle(80, 10.0), 1);
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    Simulation sim = make_circle(80, 10.0);
    sim.set_execution({threads, 1, true, 1});
    TextObserver obs(3);
    const RunStats stats = sim.run(obs);
    EXPECT_TRUE(obs.text() + stats_text(stats) == reference) << "observer calls differ";
    if (threads == 1) {
      EXPECT_EQ(obs.prepared(), 0) << "one thread hands every record straight over";
    } else {
      EXPECT_GT(obs.prepared(), 80 * 41 / 2) << "most records prepared";
    }
  }
}

TEST(SimulationFleet, GridPathIsBitIdenticalForAnyThreadCount) {
  // Over 64 robots the neighbours come from the grid.
  const std::string reference = run_as_text(make_circle(200, 5.0), 1);
  for (int threads : {2, 3}) EXPECT_TRUE(run_as_text(make_circle(200, 5.0), threads) == reference) << threads;
}

// Formations on several threads: 24 squads (72 robots, five blocks), whose
// moving slots and corridors send every update through the general
// composition, the in-place intersections and the Chebyshev LP, all in
// buffers kept per thread. Whichever thread steps a robot, and whatever
// those buffers held before, every observer call and every counter is the
// same to the last bit.
TEST(SimulationFleet, FormationsAreBitIdenticalForAnyThreadCount) {
  const std::string reference = run_as_text(test::make_squads(24, 20.0), 1);
  EXPECT_GE(std::count(reference.begin(), reference.end(), '\n'), 72 * 401);  // a line per robot and sample, and more
  for (int threads : {2, 3}) EXPECT_TRUE(run_as_text(test::make_squads(24, 20.0), threads) == reference) << threads;
}

// A task that contributes nothing. Beside robot avoidance it sends a robot
// through the general composition instead of robot avoidance's own path
// (which builds the rows and the profile in place), and the two must give
// the same result to the last bit.
class NothingTask final : public SupervisorTask {
 public:
  std::string_view kind() const override { return "nothing"; }
  TaskOutput update(const SupervisorView&) override { return {}; }
};

// n robots on a circle swapping to their antipodes round a robot that stays
// put at the centre (a post they press against, get stuck at and are given
// the remedy's octagon for); every third one's profile has a constant drift
// of its own besides its go-to, so that robot avoidance's constant sorts
// among the base's terms.
Simulation make_swap_round_a_post(std::uint64_t seed, bool general, bool remedy = true) {
  std::mt19937_64 rng(viabot::test_support::test_seed(seed));
  SimulationOptions options;
  options.dt = 0.1;
  options.duration = 40.0;
  options.remedy.enabled = remedy;
  Simulation sim(World{}, options);
  const auto model = std::make_shared<Unicycle>(1.0, 2.0);
  const int n = 3 + static_cast<int>(test_support::unit_from(rng) * 8);
  const double ring = 3.0 + 5.0 * test_support::unit_from(rng);
  const double radius = 0.3 + 0.3 * test_support::unit_from(rng);
  const double pass_gain = test_support::unit_from(rng) < 0.5 ? 0.0 : 4.0;
  for (int i = 0; i <= n; ++i) {
    RobotSetup setup;
    setup.name = std::string(1, 'r').append(std::to_string(i));
    setup.model = model;
    setup.start = StateVector(3);
    setup.behavior.name = "swap";
    if (i == n) {
      setup.start << 0.0, 0.0, 0.0;  // the post: no profile
    } else {
      const double a = 2 * std::numbers::pi * i / n + 0.2 * test_support::unit_from(rng);
      const Vector2 x = ring * Vector2(std::cos(a), std::sin(a));
      setup.start << x.x(), x.y(), a + std::numbers::pi;
      VelocityProfile go = VelocityProfile::go_to(-x, 0.5 + 0.5 * test_support::unit_from(rng), 1.0, 1.0);
      if (i % 3 == 0) {
        StateVector drift(3);
        drift << 0.2 * (test_support::unit_from(rng) - 0.5), 0.2 * (test_support::unit_from(rng) - 0.5), 0.0;
        go = VelocityProfile::sum({go, VelocityProfile::constant(drift)});
      }
      setup.behavior.profile = go;
    }
    setup.tasks.push_back(std::make_unique<AvoidRobotsTask>(radius, 2 * radius + 3.0, pass_gain));
    if (general) setup.tasks.push_back(std::make_unique<NothingTask>());
    sim.add_robot(std::move(setup));
  }
  return sim;
}

// Without remedies the own path keeps a robot's base profile only in its
// automaton (base, or base + the avoidance constant, which is rewritten,
// moved among the drift's constants and removed in place); with them, apart.
TEST(SimulationFleet, RobotAvoidancesOwnPathIsTheGeneralComposition) {
  int remedies = 0, drifted_with_rows = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const bool remedy = seed <= 30;
    SCOPED_TRACE("seed " + std::to_string(seed) + (remedy ? ", remedies" : ", no remedies"));
    Simulation own = make_swap_round_a_post(seed, false, remedy), general = make_swap_round_a_post(seed, true, remedy);
    TextObserver a, b;
    const RunStats sa = own.run(a), sb = general.run(b);
    ASSERT_EQ(a.text(), b.text());
    ASSERT_EQ(stats_text(sa), stats_text(sb));
    for (const RobotStats& r : sa.robots) remedies += r.remedies;
    drifted_with_rows += sa.robots[0].min_robot_distance < 5.0;
  }
  EXPECT_GT(remedies, 0) << "the remedy (the general path inside robot avoidance's own) ran";
  EXPECT_GT(drifted_with_rows, 0);
}

TEST(SimulationFleet, RecordingOptionsKeepTheSummary) {
  std::string reference;
  for (const ExecutionOptions& e : {ExecutionOptions{1, 1, true}, ExecutionOptions{1, 7, true},
                                    ExecutionOptions{2, 3, true, 1}, ExecutionOptions{1, 1, false}}) {
    SCOPED_TRACE("record_every " + std::to_string(e.record_every) + " trajectory " +
                 std::to_string(e.record_trajectory));
    Simulation sim = make_circle(70, 20.0);
    sim.set_execution(e);
    TextObserver obs;
    const std::string text = stats_text(sim.run(obs));
    const int samples_per_robot = e.record_trajectory ? static_cast<int>(80 / e.record_every) + 1 +
                                                            (80 % e.record_every != 0 ? 1 : 0)
                                                      : 0;
    EXPECT_EQ(obs.samples(), 70 * samples_per_robot);
    if (reference.empty()) {
      reference = text;
    } else {
      EXPECT_EQ(text, reference);
    }
  }
}

TEST(SimulationFleet, DeadlockEventNamesTheRobot) {
  // Without the pass-on-the-right term two robots head-on block each other
  // on their rows: both are named in deadlock events.
  SimulationOptions options;
  options.dt = 0.25;
  options.duration = 60;
  options.deadlock.time = 10;
  Simulation sim(World{}, options);
  auto model = std::make_shared<Unicycle>(2.0, 2.0);
  for (int i = 0; i < 2; ++i) {
    RobotSetup setup;
    setup.name = i == 0 ? "west" : "east";
    setup.model = model;
    setup.start = StateVector(3);
    setup.start << (i == 0 ? -10.0 : 10.0), 0.0, (i == 0 ? 0.0 : std::numbers::pi);
    setup.behavior.name = "cross";
    setup.behavior.profile = VelocityProfile::go_to(Vector2(i == 0 ? 10.0 : -10.0, 0.0), 1.0);
    setup.tasks.push_back(std::make_unique<AvoidRobotsTask>(kRadius, 15.0, 0.0));
    sim.add_robot(std::move(setup));
  }
  TextObserver obs;
  const RunStats stats = sim.run(obs);
  EXPECT_EQ(stats.robots_at_goal, 0);
  EXPECT_GE(stats.min_robot_separation, 2 * kRadius);  // to the last bit (the rows' rounding margin)
  EXPECT_EQ(obs.deadlocks(), 2);
  EXPECT_NE(obs.text().find("robot 'west' has not come closer to its goal (10, 0)"), std::string::npos);
  EXPECT_NE(obs.text().find("robot 'east' has not come closer to its goal (-10, 0)"), std::string::npos);
  EXPECT_NE(obs.text().find("goal_not_reached"), std::string::npos);
}

// The separation counter against an independent brute force: every pair
// closer than the cutoff at a sample, at the sample and at the four
// sub-sampled instants of the held inputs (rebuilt here from the recorded
// q and u with advance()), minimum per robot, to the bit. Robots without
// avoidance cross one another, so the distances span contact to the cutoff;
// 40 and 120 robots take the all-pairs and the grid paths.
TEST(SimulationFleet, SeparationCounterMatchesBruteForce) {
  // The separation of an interval is measured in the next step's first
  // phase, or after the loop for the last one: runs that end, that an
  // observer stops, that supervise every third step, on one thread and on
  // three.
  struct Case {
    int n;
    double supervisor_period;
    int stop_after;  // progress calls before the observer stops the run; 0: never
    int threads;
  };
  for (const Case c : {Case{40, 0.0, 0, 1}, Case{120, 0.0, 0, 1}, Case{120, 0.75, 0, 3}, Case{120, 0.0, 17, 3},
                       Case{40, 0.75, 23, 2}}) {
    const int n = c.n;
    SCOPED_TRACE("robots " + std::to_string(n) + ", supervisor period " + std::to_string(c.supervisor_period) +
                 ", stopped after " + std::to_string(c.stop_after) + ", threads " + std::to_string(c.threads));
    std::mt19937_64 rng(viabot::test_support::test_seed(20261217 + n));
    auto uniform = [&](double lo, double hi) { return test_support::uniform_from(rng, lo, hi); };
    SimulationOptions options;
    options.dt = 0.25;
    options.duration = 10.0;
    options.supervisor_period = c.supervisor_period;
    Simulation sim(World{}, options);
    sim.set_execution({c.threads, 1, true, 1});
    const auto model = std::make_shared<Unicycle>(2.0, 2.0);
    for (int i = 0; i < n; ++i) {
      RobotSetup setup;
      setup.name = "r" + std::to_string(i);
      setup.model = model;
      setup.start = StateVector(3);
      setup.start << uniform(-30, 30), uniform(-30, 30), uniform(-3, 3);
      setup.behavior.name = "cross";
      const Vector2 goal{uniform(-30, 30), uniform(-30, 30)};
      setup.behavior.profile = VelocityProfile::go_to(goal, uniform(0.2, 2.0));
      sim.add_robot(std::move(setup));
    }
    struct Sample {
      StateVector q;
      InputVector u;
    };
    class Recorder final : public RunObserver {
     public:
      void on_sample(double, int robot, const StateVector& q, const InputVector& u, Mode, const std::string&) override {
        if (robot == 0) rows.emplace_back();
        rows.back().push_back({q, u});
      }
      bool on_progress(double) override { return stop_after == 0 || ++calls < stop_after; }
      std::vector<std::vector<Sample>> rows;  // [sample][robot]
      int stop_after = 0, calls = 0;
    } recorder;
    recorder.stop_after = c.stop_after;
    const RunStats stats = sim.run(recorder);
    // A stopped run's last sample starts an interval that was stepped.
    if (c.stop_after > 0) {
      ASSERT_EQ(recorder.rows.size(), static_cast<std::size_t>(c.stop_after));
    }
    const double cutoff = sim.separation_cutoff();
    std::vector<double> want(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
    int near_pairs = 0;
    for (std::size_t k = 0; k < recorder.rows.size(); ++k) {
      const auto& row = recorder.rows[k];
      const bool interval = k + 1 < recorder.rows.size() || c.stop_after > 0;
      std::vector<std::array<Vector2, 5>> path(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) {
        const Sample& s = row[static_cast<std::size_t>(i)];
        for (int m = 0; m < 5; ++m) {
          path[static_cast<std::size_t>(i)][static_cast<std::size_t>(m)] =
              interval && m > 0 ? RobotModel::position(model->advance(s.q, s.u, options.dt * m / 4))
                                : RobotModel::position(s.q);
        }
      }
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const auto& pi = path[static_cast<std::size_t>(i)];
          const auto& pj = path[static_cast<std::size_t>(j)];
          if (i == j || (n > 64 && (pi[0] - pj[0]).squaredNorm() > cutoff * cutoff)) continue;
          double d2 = std::numeric_limits<double>::infinity();
          for (int m = 0; m < 5; ++m) d2 = std::min(d2, (pi[static_cast<std::size_t>(m)] - pj[static_cast<std::size_t>(m)]).squaredNorm());
          want[static_cast<std::size_t>(i)] = std::min(want[static_cast<std::size_t>(i)], std::sqrt(d2));
          near_pairs += d2 < 4.0;
        }
      }
    }
    double overall = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(stats.robots[static_cast<std::size_t>(i)].min_robot_distance, want[static_cast<std::size_t>(i)]) << "robot " << i;
      overall = std::min(overall, want[static_cast<std::size_t>(i)]);
    }
    EXPECT_EQ(stats.min_robot_separation, overall);
    if (c.stop_after == 0) {
      EXPECT_GT(near_pairs, 10);  // pairs did come within 2 m
    }
  }
}

// The avoidance's guarantee in floating point, not only in real numbers:
// the minimum distance the counters measure (at the samples and between
// them) is ≥ 2r to the last bit. Crowds that must squeeze past each other
// (Circles, every robot heading for its antipode) far from the origin,
// where one ulp of a coordinate is up to 1.5e-11 m, with random radii,
// spacings, speeds and time steps, on the full scan (≤ 64 robots) and on
// the neighbour lists (more).
TEST(SimulationFleet, SeparationHoldsToTheLastBitFarFromTheOrigin) {
  std::mt19937_64 rng(viabot::test_support::test_seed(20261218));
  auto uniform = [&](double lo, double hi) { return test_support::uniform_from(rng, lo, hi); };
  int touching = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const int n = trial % 6 == 5 ? 70 + static_cast<int>(rng() % 30) : 6 + static_cast<int>(rng() % 30);
    const double r = uniform(0.3, 2.0), v_max = uniform(0.5, 3.0), dt = uniform(0.05, 0.4);
    const double spacing = 2 * r + uniform(0.5, 3.0);
    const double radius = spacing * n / (2 * std::numbers::pi);
    const double range = 2 * r + 2 * v_max * dt + uniform(1.0, 8.0);
    const Vector2 centre{uniform(-1e5, 1e5), uniform(-1e5, 1e5)};
    SCOPED_TRACE("trial " + std::to_string(trial) + ": " + std::to_string(n) + " robots, r " + std::to_string(r) +
                 ", centre (" + std::to_string(centre.x()) + ", " + std::to_string(centre.y()) + ")");
    SimulationOptions options;
    options.dt = dt;
    options.duration = std::ceil(1.5 * 2 * radius / (0.5 * v_max) / dt) * dt;
    Simulation sim(World{}, options);
    const auto model = std::make_shared<Unicycle>(v_max, v_max);
    for (int i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * i / n;
      const Vector2 x = centre + radius * Vector2(std::cos(a), std::sin(a));
      RobotSetup setup;
      setup.name = std::string(1, 'r').append(std::to_string(i));
      setup.model = model;
      setup.start.resize(3);
      setup.start << x.x(), x.y(), a + std::numbers::pi + uniform(-0.3, 0.3);
      setup.behavior.name = "circle";
      setup.behavior.profile = VelocityProfile::go_to(2 * centre - x, 0.5 * v_max, 1.0, 1.0);
      setup.tasks.push_back(std::make_unique<AvoidRobotsTask>(r, range));
      sim.add_robot(std::move(setup));
    }
    RunObserver quiet;
    const RunStats stats = sim.run(quiet);
    ASSERT_TRUE(stats.completed);
    EXPECT_GE(stats.min_robot_separation, 2 * r);
    for (const auto& robot : stats.robots) {
      EXPECT_GE(robot.min_robot_distance, 2 * r) << robot.name;
      EXPECT_EQ(robot.hard_violations, 0) << robot.name;
    }
    touching += stats.min_robot_separation < 2 * r * (1 + 1e-6);
  }
  EXPECT_GE(touching, 12);  // the crowds did press robots against each other
}

TEST(SimulationFleet, RefusesBadExecutionOptions) {
  Simulation sim = make_circle(3, 1.0);
  try {
    sim.set_execution({0, 1, true});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("threads must be an integer in [1, 1024] (got 0)"), std::string::npos);
  }
  try {
    sim.set_execution({1, 0, true});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("record_every must be an integer >= 1 (got 0)"), std::string::npos);
  }
  try {
    sim.set_execution({2, 1, true, 0});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("min_robots_per_thread must be an integer >= 1 (got 0)"), std::string::npos);
  }
  // More samples than the counter and k·dt keep exact (at 1e19 the count
  // overflowed: a "completed" run of -9.2e18 steps); 1e15 itself is allowed.
  SimulationOptions options;
  options.dt = 1.0;
  options.duration = 1e19;
  try {
    Simulation too_long(World{}, options);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "simulation: duration / dt = 1e+19 samples (duration 1e+19 s, dt 1 s); allowed: at most 1e15");
  }
  options.duration = 1e15;
  EXPECT_NO_THROW(Simulation(World{}, options));
}

// What the loader refuses in a scenario file, the Simulation refuses from
// code: obstacles whose centre is not finite or beyond the coordinate
// range, or whose safety distance is negative or not finite, a polygon
// obstacle without a bounded shape, and a start beyond the range (a NaN
// obstacle used to reach a robot's avoidance task as a geometry error about
// a row). The range's own edge is accepted.
TEST(SimulationFleet, RefusesAWorldOrAStartOutsideTheCoordinateRange) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  SimulationOptions options;
  options.dt = 0.1;
  options.duration = 1.0;
  const auto refusal = [&](const World& world) -> std::string {
    try {
      Simulation sim(world, options);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  const auto with_disk = [](Vector2 c, double d) {
    World w;
    w.point_obstacles.push_back({Vector2(0, 0), 0.1});
    w.point_obstacles.push_back({c, d});
    return w;
  };
  EXPECT_EQ(refusal(with_disk(Vector2(nan, 0), 0.1)),
            "point obstacle 1: centre (nan, 0) must be finite, each coordinate within [-1e6, 1e6] m (kMaxCoordinate)");
  EXPECT_EQ(refusal(with_disk(Vector2(0, 1000000.5), 0.1)),
            "point obstacle 1: centre (0, 1000000.5) must be finite, each coordinate within [-1e6, 1e6] m "
            "(kMaxCoordinate)");
  EXPECT_EQ(refusal(with_disk(Vector2(0, -inf), 0.1)).substr(0, 29), "point obstacle 1: centre (0, ");
  EXPECT_EQ(refusal(with_disk(Vector2(1, 1), -0.5)),
            "point obstacle 1: safety distance must be a finite number >= 0 m (got -0.5)");
  EXPECT_EQ(refusal(with_disk(Vector2(1, 1), nan)),
            "point obstacle 1: safety distance must be a finite number >= 0 m (got nan)");
  EXPECT_EQ(refusal(with_disk(Vector2(1e6, -1e6), 0.0)), "no error");
  World polygon;
  polygon.polygon_obstacles.push_back(ConvexObstacle::from_points({Vector2(0, 0), Vector2(1, 0), Vector2(0, 1)}, 0.1));
  EXPECT_EQ(refusal(polygon), "no error");
  polygon.polygon_obstacles.push_back(ConvexObstacle{});  // the whole plane
  EXPECT_EQ(refusal(polygon),
            "polygon obstacle 1: its shape must be a bounded, non-empty polygon (ConvexObstacle::from_points)");
  polygon.polygon_obstacles.back() = polygon.polygon_obstacles.front();
  polygon.polygon_obstacles.back().safety_distance = inf;  // from_points() refuses it too
  EXPECT_EQ(refusal(polygon), "polygon obstacle 1: safety distance must be a finite number >= 0 m (got inf)");

  Simulation sim(World{}, options);
  const auto model = std::make_shared<Unicycle>(0.5, 1.0);
  const auto add = [&](const std::string& name, double x, double y) -> std::string {
    RobotSetup setup;
    setup.name = name;
    setup.model = model;
    setup.start = StateVector(3);
    setup.start << x, y, 0.0;
    try {
      sim.add_robot(std::move(setup));
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(add("east", 1e6, 0), "no error");
  EXPECT_EQ(add("south", 0, -1e6), "no error");
  EXPECT_EQ(add("beyond", 1000000.5, 0),
            "robot 'beyond': start position (1000000.5, 0) must lie within [-1e6, 1e6] m in x and y "
            "(kMaxCoordinate), as scenario files must");
  EXPECT_EQ(add("far", 0, -2e7).substr(0, 38), "robot 'far': start position (0, -2e+07");
  EXPECT_EQ(sim.robot_count(), 2);
}

// A task that refuses the instants from `from` on, as a task whose set
// would be built beyond the coordinate range does.
class RefusingTask final : public SupervisorTask {
 public:
  explicit RefusingTask(double from) : from_(from) {}
  std::string_view kind() const override { return "refusing"; }
  TaskOutput update(const SupervisorView& view) override {
    if (view.time() > from_) throw GeometryError("refused");
    return {};
  }

 private:
  double from_;
};

// 200 robots r0 … r199, 3 m apart, drifting east through a user's profile
// for 1 s at dt = 0.1 s, on `threads` threads (every one started). The
// profiles of the robots `faulty` names return a NaN from t = 0.3 s on; the
// robot `refusing` names (if any) has a RefusingTask that refuses the same
// instants.
Simulation drifting_fleet(int threads, const std::vector<int>& faulty, int refusing = -1) {
  SimulationOptions options;
  options.dt = 0.1;
  options.duration = 1.0;
  Simulation sim(World{}, options);
  const auto model = std::make_shared<Unicycle>(0.5, 1.0);
  for (int i = 0; i < 200; ++i) {
    RobotSetup setup;
    setup.name = std::to_string(i).insert(0, 1, 'r');  // "r" + …: GCC 12 warns falsely (-Wrestrict)
    setup.model = model;
    setup.start = StateVector(3);
    setup.start << 3.0 * i, 0.0, 0.0;
    const bool fails = std::find(faulty.begin(), faulty.end(), i) != faulty.end();
    setup.behavior.name = "drive";
    setup.behavior.profile = VelocityProfile::callable("drift", [fails](double t, const StateVector&) {
      StateVector p(3);
      p << 0.1, (fails && t > 0.25) ? std::numeric_limits<double>::quiet_NaN() : 0.0, 0.0;
      return p;
    });
    if (i == refusing) setup.tasks.push_back(std::make_unique<RefusingTask>(0.25));
    sim.add_robot(std::move(setup));
  }
  sim.set_execution({threads, 1, true, 1});
  return sim;
}

// An error inside a run says which robot, when and in which phase, the
// same on any number of threads (the lowest failing block's robot): here a
// user's profile of robot r100 that returns a NaN from t = 0.3 s on, and
// r140's that fails too, later in the same instant's order.
TEST(SimulationFleet, AnErrorInsideARunNamesTheRobotAndTheInstant) {
  for (const int threads : {1, 2, 3}) {
    Simulation sim = drifting_fleet(threads, {100, 140});
    RunObserver ignore;
    try {
      sim.run(ignore);
      ADD_FAILURE() << "no error on " << threads << " threads";
    } catch (const BehaviorError& e) {
      EXPECT_EQ(std::string(e.what()),
                "robot 'r100' at t = 0.3 s (step): velocity profile 'drift' returned (0.1, nan, 0) at t = 0.3 s; "
                "every entry must be finite")
          << threads << " threads";
    }
  }
}

// The error that escapes is the one of the phase that comes first, on any
// number of threads: a supervisor's error at an instant wins over any
// step's error at that instant, even a lower robot's (here r150's task
// refuses t = 0.3 s, where r20's profile returns a NaN). A schedule that
// lets blocks step while others still supervise (docs/fleet.md, the
// twenty-first session) must keep it.
TEST(SimulationFleet, ASupervisorsErrorWinsOverAStepsAtTheSameInstantOnAnyThreadCount) {
  for (const int threads : {1, 2, 3}) {
    Simulation sim = drifting_fleet(threads, {20}, 150);
    RunObserver ignore;
    try {
      sim.run(ignore);
      ADD_FAILURE() << "no error on " << threads << " threads";
    } catch (const GeometryError& e) {
      EXPECT_EQ(std::string(e.what()), "robot 'r150' at t = 0.3 s (supervisor): refused") << threads << " threads";
    } catch (const BehaviorError& e) {
      ADD_FAILURE() << threads << " threads: the step's error escaped: " << e.what();
    }
  }
}

// A robot that drives out of the coordinate range stops the run at its next
// step (BehaviorAutomaton::step refuses the state) with an error naming it,
// the instant and where it went, on any number of threads, as a robot with
// a task does when its set would be built out there: here robots without
// sets, which nothing else would stop. Driving up to the
// range's edge is not an error (test_cli_limits.sh ends a run on it, past
// it by rounding).
TEST(SimulationFleet, ARobotThatDrivesOutOfTheCoordinateRangeStopsTheRun) {
  const auto fleet = [](int threads, bool with_r70) {
    SimulationOptions options;
    options.dt = 0.1;
    options.duration = 2.0;
    auto sim = std::make_unique<Simulation>(World{}, options);
    const auto model = std::make_shared<Unicycle>(0.5, 1.0);
    for (int i = 0; i < 100; ++i) {
      if (i == 70 && !with_r70) continue;
      RobotSetup setup;
      setup.name = std::to_string(i).insert(0, 1, 'r');  // "r" + …: GCC 12 warns falsely (-Wrestrict)
      setup.model = model;
      setup.start = StateVector(3);
      // r70 crosses x = 1e6 in its sixth step; r30 ends 0.1 m short of it.
      const double gap = i == 70 ? 0.27 : i == 30 ? 0.6 : 10.0;
      setup.start << kMaxCoordinate - gap, 5.0 * i, 0.0;
      setup.behavior.name = "drive";
      const double speed = i == 30 ? 0.25 : 0.5;
      setup.behavior.profile = VelocityProfile::callable("east", [speed](double, const StateVector&) {
        StateVector p(3);
        p << speed, 0.0, 0.0;
        return p;
      });
      sim->add_robot(std::move(setup));
    }
    sim->set_execution({threads, 1, true, 1});
    return sim;
  };
  for (const int threads : {1, 2}) {
    RunObserver ignore;
    try {
      fleet(threads, true)->run(ignore);
      ADD_FAILURE() << "no error on " << threads << " threads";
    } catch (const BehaviorError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("robot 'r70' at t = 0.6 s (step): behavior 'drive': step: the position must lie within "
                           "[-1e6, 1e6] m in x and y",
                           0),
                0u)
          << threads << " threads: " << what;
      EXPECT_NE(what.find("(got q = (1000000.03"), std::string::npos) << what;
    }
    const RunStats stats = fleet(threads, false)->run(ignore);
    EXPECT_EQ(stats.robots.size(), 99u);
    EXPECT_NEAR(stats.robots[30].path_length, 0.5, 1e-9);
  }
}

}  // namespace
}  // namespace viabot
