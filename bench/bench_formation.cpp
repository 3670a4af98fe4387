// The formation-patrol fleet of issue 5 (scenarios/bench/formation_patrol_1000.yaml):
// 333 squads of three (a leader on its patrol, two wings following slots in
// its frame) and one lone patroller, all avoiding each other. Unlike the
// Circle, every robot's soft set moves at every supervisor tick (a wing's
// slot goes with its leader, a leader's corridor with its waypoint), so the
// automaton's set update, with its linear programs, is most of the work.
//
//   viabot_bench --benchmark_filter=BM_FormationPatrol
//
// The scenario is read once; each iteration builds the simulation from it
// (untimed) and times steps 1 … 100 (5 s of its dt = 0.05 s), read by the
// observer. Threads: the argument. Two iterations, whatever
// VIABOT_BENCH_ITERATIONS says (a quarter of a second each on one thread,
// which the test suite's smoke run also pays); --benchmark_repetitions
// gives more.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "bench_support.hpp"
#include "viabot/app/scenario_builder.hpp"
#include "viabot/io/scenario.hpp"
#include "window_timer.hpp"

namespace viabot {
namespace {

void BM_FormationPatrol(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  constexpr std::int64_t kSteps = 100;
  static const io::ScenarioSpec spec =
      io::load_scenario_file(VIABOT_SOURCE_DIR "/scenarios/bench/formation_patrol_1000.yaml");
  double seconds = 0.0;
  int robots = 0;
  for (auto _ : state) {
    BuiltScenario built = build_scenario(spec);
    Simulation& sim = built.simulation;
    sim.set_execution({threads, 1, false});
    robots = sim.robot_count();
    bench::WindowTimer timer;
    timer.begin_ = 1;
    timer.end_ = 1 + kSteps;
    sim.run(timer);
    seconds += timer.seconds_;
    state.SetIterationTime(timer.seconds_);
  }
  const double robot_steps = static_cast<double>(state.iterations()) * static_cast<double>(kSteps) * robots;
  state.counters["ns_per_robot_step"] = 1e9 * seconds / robot_steps;
  state.counters["threads"] = threads;
}

}  // namespace
}  // namespace viabot

VIABOT_BENCHMARK(viabot::BM_FormationPatrol)
    ->Arg(1)
    ->Arg(2)
    ->UseManualTime()
    ->Iterations(2)
    ->Unit(benchmark::kMillisecond);
