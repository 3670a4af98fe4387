// A fleet step allocates nothing once its buffers have grown (DESIGN.md's
// per-step promise, for the simulator's steps, supervisor instants
// included): the supervisor rebuilds each robot's sets at every sample,
// with a row count that changes from one sample to the next as robots come
// within reach and leave it, and the rows, the tasks' outputs, the
// automaton's sets and its per-step rows keep their buffers. Events are output and their
// text is allocated: steps that report one are not counted. Counted with
// tests/support/counting_allocator.hpp on one thread (its counters are the
// calling thread's, and one thread steps every block itself), and once on
// two, where the calling thread's share and the work between a step's two
// phases are counted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "fleet_scenes.hpp"
#include "support/counting_allocator.hpp"
#include "viabot/models/unicycle.hpp"
#include "viabot/sim/avoid_robots_task.hpp"
#include "viabot/sim/circle_fleet.hpp"
#include "viabot/sim/simulation.hpp"

namespace viabot {
namespace {

// The allocations of each step, and whether it reported an event.
class StepAllocations final : public RunObserver {
 public:
  struct Step {
    std::size_t allocations = 0;
    bool event = false;
  };

  explicit StepAllocations(std::size_t steps) { steps_.reserve(steps + 2); }
  void on_event(double, int, std::string_view, const std::string&) override { event_ = true; }
  bool on_progress(double) override {
    const std::size_t now = counter_.allocations();
    steps_.push_back({now - mark_, event_});
    event_ = false;
    mark_ = counter_.allocations();  // after push_back, which the reserve keeps from allocating
    return true;
  }
  const std::vector<Step>& steps() const { return steps_; }
  // The allocations of the steps in [from, to) that reported no event.
  std::size_t quiet_allocations(std::size_t from, std::size_t to) const {
    std::size_t n = 0;
    for (std::size_t k = from; k < to && k < steps_.size(); ++k) n += steps_[k].event ? 0 : steps_[k].allocations;
    return n;
  }

 private:
  testing::AllocationCounter counter_;
  std::vector<Step> steps_;
  std::size_t mark_ = 0;
  bool event_ = false;
};

// Runs `sim` (dt 0.05 s) on `threads` threads (every one started, however
// few robots), unrecorded, counting each step's allocations on the calling
// thread: those of the quiet steps before `warm` seconds (the buffers
// growing) and after.
struct CountedRun {
  RunStats stats;
  std::size_t while_growing = 0, after = 0;
};

CountedRun run_counted(Simulation& sim, double duration, double warm, int threads = 1) {
  sim.set_execution({threads, 1, false, 1});
  StepAllocations observer(static_cast<std::size_t>(std::llround(duration / 0.05)));
  CountedRun out;
  out.stats = sim.run(observer);
  const std::size_t warm_steps = static_cast<std::size_t>(std::llround(warm / 0.05));
  out.while_growing = observer.quiet_allocations(1, warm_steps);
  out.after = observer.quiet_allocations(warm_steps, observer.steps().size());
  return out;
}

// A task of the test's own that writes into its output in place, as the
// built-in ones do: a soft half-plane x ≤ 3 + 0.2·sin t that moves at every
// instant (and holds the circles), a small constant drift and a label.
class SwayingWall final : public SupervisorTask {
 public:
  std::string_view kind() const override { return "swaying_wall"; }
  TaskOutput update(const SupervisorView& view) override {
    TaskOutput out;
    update_into(view, out);
    return out;
  }
  void update_into(const SupervisorView& view, TaskOutput& out) override {
    const Eigen::Vector3d row(1.0, 0.0, 3.0 + 0.2 * std::sin(view.time()));
    out.soft.assign_halfplanes(std::span<const Eigen::Vector3d>(&row, 1));
    out.hard.assign_halfplanes({});
    StateVector drift(3);
    drift << 0.01, 0.0, 0.0;
    out.profile.assign_constant(drift);
    out.set_velocity = Vector2(0.2 * std::cos(view.time()), 0.0);
    out.label = "wall";
  }
};

// Two unicycles driving circles of 1 m (go forward + turn left, Eq. (17))
// whose centres are 1.2 m apart: they meet at every lap, so each one's
// avoidance row comes into reach and leaves it again for as long as the run
// lasts. With one other robot a robot has at most one row, so its buffers
// have all grown at the first meeting.
Simulation make_circling_pair(double duration, bool with_wall = false) {
  SimulationOptions options;
  options.dt = 0.05;
  options.duration = duration;
  Simulation sim(World{}, options);
  const auto model = std::make_shared<Unicycle>(2.0, 2.0);
  for (int i = 0; i < 2; ++i) {
    const Vector2 centre(i == 0 ? -0.6 : 0.6, 0.0);
    RobotSetup setup;
    setup.name = std::string(1, 'c').append(std::to_string(i));
    setup.model = model;
    setup.start = StateVector(3);
    // On its own circle, heading along it (counter-clockwise), at the far
    // side from the other.
    const double phase = i == 0 ? std::numbers::pi : 0.0;
    setup.start << centre.x() + std::cos(phase), centre.y() + std::sin(phase), phase + std::numbers::pi / 2;
    setup.behavior.name = "circling";
    setup.behavior.profile = VelocityProfile::sum({VelocityProfile::forward(), VelocityProfile::turn_left()});
    setup.tasks.push_back(std::make_unique<AvoidRobotsTask>(0.25, 2.5));
    if (with_wall) setup.tasks.push_back(std::make_unique<SwayingWall>());
    sim.add_robot(std::move(setup));
  }
  return sim;
}

// The distance between the pair at every sample after `from` [s].
class PairDistance final : public RunObserver {
 public:
  explicit PairDistance(double from) : from_(from) {}
  void on_sample(double t, int robot, const StateVector& q, const InputVector&, Mode, const std::string&) override {
    if (robot == 0) {
      first_ = Vector2(q[0], q[1]);
    } else if (t >= from_) {
      closest_ = std::min(closest_, (Vector2(q[0], q[1]) - first_).norm());
    }
  }
  double closest_ = std::numeric_limits<double>::infinity();

 private:
  double from_;
  Vector2 first_ = Vector2::Zero();
};

TEST(FleetAllocations, RobotsMeetingLapAfterLapAllocateNothingAfterTheFirstMeeting) {
  ASSERT_TRUE(testing::counting_allocator_linked());
  constexpr double kDuration = 120.0;  // about 19 laps
  constexpr double kWarm = 20.0;       // three laps
  Simulation sim = make_circling_pair(kDuration);
  const CountedRun run = run_counted(sim, kDuration, kWarm);
  const RunStats& stats = run.stats;
  ASSERT_TRUE(stats.completed);
  EXPECT_GE(stats.min_robot_separation, 0.5);
  for (const RobotStats& r : stats.robots) EXPECT_EQ(r.hard_violations, 0) << r.name;
  EXPECT_GT(run.while_growing, 0u) << "the buffers grew at first (the count sees them)";
  EXPECT_EQ(run.after, 0u);

  // The same run, recorded (which changes no number): after the warm-up
  // they still come within 0.7 m, where the row is in reach (its slack
  // (d − 2r)/2 below v_max·dt = 0.1 m).
  Simulation recorded = make_circling_pair(kDuration);
  PairDistance distance(kWarm);
  recorded.run(distance);
  EXPECT_LT(distance.closest_, 0.7);
}

// The general composition (two tasks: sets met, profiles summed with the
// base, a label): the pair circling and meeting as above, each robot also
// kept by a swaying wall. After the warm-up nothing is allocated: each task
// writes into its own TaskOutput in the block's scratch, the sum is built in
// the robot's own profile buffer, and the sets are copied into buffers that
// keep their capacity. (A bounded soft set that moves, which costs the
// automaton a linear program at every update: FormationSquad below.)
TEST(FleetAllocations, ComposedTasksAllocateNothingOnceGrown) {
  ASSERT_TRUE(testing::counting_allocator_linked());
  constexpr double kDuration = 120.0;
  constexpr double kWarm = 20.0;
  Simulation sim = make_circling_pair(kDuration, /*with_wall=*/true);
  const CountedRun run = run_counted(sim, kDuration, kWarm);
  const RunStats& stats = run.stats;
  ASSERT_TRUE(stats.completed);
  for (const RobotStats& r : stats.robots) {
    EXPECT_EQ(r.hard_violations, 0) << r.name;
    EXPECT_EQ(r.samples_viable, r.samples) << r.name << " stays inside its wall";
  }
  EXPECT_GT(run.while_growing, 0u);
  EXPECT_EQ(run.after, 0u);
}

// The same on two threads, where the blocks' reports are buffered and
// handed over after each phase: a parallel step allocates nothing either.
TEST(FleetAllocations, TwoThreadsAllocateNothingOnceGrown) {
  ASSERT_TRUE(testing::counting_allocator_linked());
  constexpr double kDuration = 120.0;
  constexpr double kWarm = 20.0;
  Simulation sim = make_circling_pair(kDuration, /*with_wall=*/true);
  const CountedRun run = run_counted(sim, kDuration, kWarm, 2);
  ASSERT_TRUE(run.stats.completed);
  EXPECT_GT(run.while_growing, 0u);
  EXPECT_EQ(run.after, 0u);
}

// RVO2's Circle of 100: the crowd in the middle changes each robot's rows
// at almost every sample for minutes. Before the buffers kept their
// capacity, its steps without events allocated 361,595 times (four or more
// per supervisor update with a row in reach, and the emptiness LP in
// contact); now only growth remains, each buffer at most doubling up to its
// largest row count: 1,331 times, about 13 per robot over the whole run.
TEST(FleetAllocations, CircleCrowdAllocatesOnlyToGrowItsBuffers) {
  ASSERT_TRUE(testing::counting_allocator_linked());
  CircleFleet fleet;
  fleet.robots = 100;
  Simulation sim = make_circle_fleet(fleet);
  sim.set_execution({1, 1, false});
  const std::size_t steps = static_cast<std::size_t>(sim.options().steps());
  StepAllocations observer(steps);
  const RunStats stats = sim.run(observer);
  ASSERT_TRUE(stats.completed);
  EXPECT_EQ(stats.robots_at_goal, 100);
  const std::size_t quiet = observer.quiet_allocations(1, observer.steps().size());
  EXPECT_LE(quiet, 20u * 100u) << "allocations in steps that reported no event";
}

// The run completed, no robot left its hard set, and each one spent more
// than half of its samples inside its soft set (its slot, its corridor).
void expect_safe_and_mostly_inside(const RunStats& stats) {
  ASSERT_TRUE(stats.completed);
  for (const RobotStats& r : stats.robots) {
    EXPECT_EQ(r.hard_violations, 0) << r.name;
    EXPECT_GT(r.samples_viable, r.samples / 2) << r.name;
  }
}

// One squad (fleet_scenes.hpp): before the linear programs and the
// intersections worked in buffers that keep their capacity, it made about
// 20 allocations per robot-step (95,526 in the quiet steps of its second
// lap).
TEST(FleetAllocations, FormationSquadAllocatesNothingOnceGrown) {
  ASSERT_TRUE(testing::counting_allocator_linked());
  constexpr double kDuration = 160.0;  // two rounds of the 32 m square at 0.5 m/s
  constexpr double kWarm = 80.0;       // the first round: every leg's corridor seen
  Simulation sim = test::make_squads(1, kDuration);
  const CountedRun run = run_counted(sim, kDuration, kWarm);
  const RunStats& stats = run.stats;
  expect_safe_and_mostly_inside(stats);
  EXPECT_GT(run.while_growing, 0u);
  EXPECT_EQ(run.after, 0u);
}

// Interceptors and a post to avoid (fleet_scenes.hpp).
TEST(FleetAllocations, InterceptorsAllocateNothingOnceGrown) {
  ASSERT_TRUE(testing::counting_allocator_linked());
  constexpr double kDuration = 150.0;
  constexpr double kWarm = 60.0;  // more than a lap
  Simulation sim = test::make_interceptors(kDuration);
  const CountedRun run = run_counted(sim, kDuration, kWarm);
  const RunStats& stats = run.stats;
  expect_safe_and_mostly_inside(stats);
  double closest_to_post = std::numeric_limits<double>::infinity();
  for (const RobotStats& r : stats.robots) {
    for (const ObstacleClearance& c : r.clearances) closest_to_post = std::min(closest_to_post, c.min_distance);
  }
  EXPECT_LT(closest_to_post, 1.1) << "the post's row came within reach";
  EXPECT_GE(closest_to_post, 0.1);
  ASSERT_EQ(stats.intruders.size(), 1u);
  EXPECT_TRUE(stats.intruders[0].time_reached.has_value());
  EXPECT_GT(stats.intruders[0].time_surrounded, kDuration / 2);  // the hull counter ran
  EXPECT_GT(run.while_growing, 0u);
  EXPECT_EQ(run.after, 0u);
}

}  // namespace
}  // namespace viabot
