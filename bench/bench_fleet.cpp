// Fleets (issue 5): RVO2's Circle for unicycles, N robots 5 m apart on a
// circle heading for their antipodes (scenarios/bench/circle_N.yaml, built
// here in code with the same numbers), with robot avoidance through the
// neighbour grid. Each iteration is one whole step of the simulator (the
// supervisor's robot avoidance for every robot, every automaton's step and
// motion, the interval counters and the grid separation check), so the
// counter ns_per_robot_step = time / (iterations · N).
//
//   viabot_bench --benchmark_filter=BM_FleetCircle
//
// Each iteration builds a fresh fleet (untimed) and times its first 200
// steps, 50 s (robots converging; the crowd in the middle comes later,
// after R/1 m/s ≈ 0.8·N s). Threads: the second argument. Memory per robot: the
// resident-set growth while the fleet is built, divided by N (counter
// bytes_per_robot; recorded output is none: the observer is empty).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <unistd.h>

#include "bench_support.hpp"
#include "viabot/models/unicycle.hpp"
#include "viabot/sim/avoid_robots_task.hpp"
#include "viabot/sim/simulation.hpp"

namespace viabot {
namespace {

long resident_bytes() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return resident * sysconf(_SC_PAGESIZE);
}

// Stops the run after `limit_` steps (the observer's progress callback).
class Stepper final : public RunObserver {
 public:
  bool on_progress(double) override { return ++done_ < limit_; }
  std::int64_t limit_ = 0, done_ = 0;
};

std::unique_ptr<Simulation> make_circle(int n, double duration) {
  SimulationOptions options;
  options.dt = 0.25;
  options.duration = duration;
  auto sim = std::make_unique<Simulation>(World{}, options);
  const double r = 5.0 * n / (2 * std::numbers::pi);
  auto model = std::make_shared<Unicycle>(2.0, 2.0);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    const Vector2 x(r * std::cos(a), r * std::sin(a));
    RobotSetup setup;
    // Constructed, not assigned from "r" + …: GCC 12's -Wrestrict misfires
    // on the inlined assignment (GCC bug 105329).
    setup.name = std::string(1, 'r').append(std::to_string(i));
    setup.model = model;
    setup.start = StateVector(3);
    setup.start << x.x(), x.y(), a + std::numbers::pi;
    setup.behavior.name = "circle";
    setup.behavior.profile = VelocityProfile::go_to(-x, 1.0, 1.0, 1.0);
    setup.tasks.push_back(std::make_unique<AvoidRobotsTask>(1.5, 15.0));
    sim->add_robot(std::move(setup));
  }
  return sim;
}

void BM_FleetCircle(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  constexpr std::int64_t kSteps = 200;  // 50 s of the Circle
  double seconds = 0.0;
  double bytes = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    const long before = resident_bytes();
    auto sim = make_circle(n, 1e5);
    bytes = static_cast<double>(resident_bytes() - before);
    sim->set_execution({threads, 1, false});
    Stepper stepper;
    stepper.limit_ = kSteps;
    state.ResumeTiming();
    const auto start = std::chrono::steady_clock::now();
    sim->run(stepper);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.PauseTiming();
    sim.reset();
    state.ResumeTiming();
  }
  const double robot_steps = static_cast<double>(state.iterations()) * static_cast<double>(kSteps) * n;
  state.counters["ns_per_robot_step"] = 1e9 * seconds / robot_steps;
  state.counters["robot_steps"] = robot_steps;
  state.counters["bytes_per_robot"] = bytes / n;
  state.counters["threads"] = threads;
}

}  // namespace
}  // namespace viabot

VIABOT_BENCHMARK(viabot::BM_FleetCircle)
    ->ArgsProduct({{100, 1000, 10000}, {1, 2}})
    ->Iterations(2)
    ->Unit(benchmark::kMillisecond);
