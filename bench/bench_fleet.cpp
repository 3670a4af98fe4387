// Fleets (issue 5): RVO2's Circle for unicycles, N robots 5 m apart on a
// circle heading for their antipodes (scenarios/bench/circle_N.yaml, built
// in code by make_circle_fleet, sim/circle_fleet.hpp), with robot avoidance through the
// neighbour lists. A robot-step is the robot's share of a whole step of the
// simulator (the supervisor's robot avoidance for every robot, every
// automaton's step and motion, the interval counters and the separation
// check).
//
//   viabot_bench --benchmark_filter=BM_FleetCircle
//
// BM_FleetCircleCrowd (below) times 200 steps of the crowd in the middle.
//
// Each iteration builds a fresh fleet (untimed) and runs it for 201 steps.
// ns_per_robot_step is over steps 1 … 200 (50 s; robots converging, the
// crowd in the middle comes later, after R/1 m/s ≈ 0.8·N s), read by the
// observer: the steps alone. ns_per_robot_step_whole_run is over the whole
// run() call, which also holds its set-up, step 0 and the end of the run
// (outside_steps_ms per run; at N = 1000 on one thread 2.8 ms, mostly the N
// goal_not_reached events of robots still on their way). Threads: the
// second argument.
//
// Memory per robot (counter bytes_per_robot): the heap bytes in use when the
// run has returned (the simulation keeps every buffer it grew: the history,
// the neighbour lists, the grid, the tasks' rows) minus those in use before
// the fleet was built, divided by N. glibc's mallinfo2() counts the bytes of
// every allocation, operator new and Eigen's malloc alike, in every arena,
// including the allocator's own chunk headers: a count, not a sample of
// resident pages, so it is the same on every run. Recorded output is none:
// the observer keeps nothing.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <numbers>

#include "bench_support.hpp"
#include "window_timer.hpp"
#include "viabot/sim/circle_fleet.hpp"
#include "viabot/sim/simulation.hpp"

namespace viabot {
namespace {

std::unique_ptr<Simulation> make_circle(int n, double duration) {
  CircleFleet fleet;
  fleet.robots = n;
  fleet.duration = duration;
  return std::make_unique<Simulation>(make_circle_fleet(fleet));
}

using bench::heap_bytes_in_use;
using bench::WindowTimer;

void BM_FleetCircle(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  constexpr std::int64_t kSteps = 200;  // 50 s of the Circle
  double window = 0.0, whole = 0.0;
  double bytes = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    const long before = heap_bytes_in_use();
    auto sim = make_circle(n, 1e5);
    sim->set_execution({threads, 1, false});
    WindowTimer timer;  // steps 1 … kSteps; step 0 and the end of the run outside
    timer.begin_ = 1;
    timer.end_ = 1 + kSteps;
    state.ResumeTiming();
    const auto start = std::chrono::steady_clock::now();
    sim->run(timer);
    whole += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    window += timer.seconds_;
    state.PauseTiming();
    bytes = static_cast<double>(heap_bytes_in_use() - before);
    sim.reset();
    state.ResumeTiming();
  }
  const double iterations = static_cast<double>(state.iterations());
  const double robot_steps = iterations * static_cast<double>(kSteps) * n;
  state.counters["ns_per_robot_step"] = 1e9 * window / robot_steps;
  // The whole run(): also its set-up, step 0 and the end of the run (the
  // summary, and a goal_not_reached event for each of the N robots, which
  // are all on their way after 50 s).
  state.counters["ns_per_robot_step_whole_run"] = 1e9 * whole / (iterations * static_cast<double>(kSteps + 1) * n);
  state.counters["outside_steps_ms"] = 1e3 * (whole - window) / iterations;
  state.counters["robot_steps"] = robot_steps;
  state.counters["bytes_per_robot"] = bytes / n;
  state.counters["threads"] = threads;
}

// The Circle's crowd: the robots reach the centre after about R/(1 m/s),
// R = N·spacing/2π the circle's radius, and then most of a whole run goes by
// there (rows within reach, sets rebuilt at every instant, the escape
// search). Times the 200 steps (50 s) from that instant on; the steps
// before it run untimed (the observer reads the clock at both ends of the
// window, and hands that to the benchmark as the iteration's time).
// ns_per_robot_step is over the window only. A fleet of 100 runs on one
// thread whatever T is (ExecutionOptions::min_robots_per_thread).
// bytes_per_robot is counted as BM_FleetCircle's, after the window: the
// crowd has grown the rows, profiles and neighbour lists that free flow
// leaves small, so this is the fleet's memory at its largest.

void BM_FleetCircleCrowd(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  constexpr std::int64_t kSteps = 200;
  const CircleFleet fleet;  // make_circle's parameters
  const double radius = n * fleet.spacing / (2.0 * std::numbers::pi);
  const auto begin = static_cast<std::int64_t>(radius / fleet.preferred_speed / fleet.dt);
  double seconds = 0.0;
  double bytes = 0.0;
  for (auto _ : state) {
    const long before = heap_bytes_in_use();
    auto sim = make_circle(n, 1e5);
    sim->set_execution({threads, 1, false});
    WindowTimer timer;
    timer.begin_ = begin;
    timer.end_ = begin + kSteps;
    sim->run(timer);
    bytes = static_cast<double>(heap_bytes_in_use() - before);
    seconds += timer.seconds_;
    state.SetIterationTime(timer.seconds_);  // the benchmark's own time column: the window
  }
  const double robot_steps = static_cast<double>(state.iterations()) * static_cast<double>(kSteps) * n;
  state.counters["ns_per_robot_step"] = 1e9 * seconds / robot_steps;
  state.counters["first_step"] = static_cast<double>(begin);
  state.counters["bytes_per_robot"] = bytes / n;
  state.counters["threads"] = threads;
}

}  // namespace
}  // namespace viabot

// One iteration, whatever VIABOT_BENCH_ITERATIONS says: the 1000-robot
// crowd comes after 3183 untimed steps, seconds of work per iteration, the
// 10000-robot one after 31831, minutes (the test suite's smoke run leaves
// both out, bench/CMakeLists.txt).
VIABOT_BENCHMARK(viabot::BM_FleetCircleCrowd)
    ->ArgsProduct({{100, 1000, 10000}, {1, 2}})
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

VIABOT_BENCHMARK(viabot::BM_FleetCircle)
    ->ArgsProduct({{100, 1000, 10000}, {1, 2}})
    ->Iterations(2)
    ->Unit(benchmark::kMillisecond)
    // Again after Iterations(2), which would otherwise override the fixed
    // count that scripts/callgrind_step.sh sets through the environment.
    ->Apply(::viabot::bench::apply_environment);
