// Loading a fleet's scenario file: scenarios/bench/circle_N.yaml (issue 5's
// Circle, one goto behavior per robot composed with robot avoidance), parsed
// and validated by io::parse_scenario from its text, which is read once,
// untimed. For 10⁴ robots loading cost more memory than the whole run (see
// docs/fleet.md, fifteenth session); this keeps its time and the spec's
// size measured.
//
//   viabot_bench --benchmark_filter=BM_LoadScenario
//
// Counters: ns_per_robot, the whole parse (YAML tree, validation, the
// resolved spec) over the robots; spec_bytes_per_robot, the heap bytes the
// returned spec holds (bench::heap_bytes_in_use(), with the spec alive,
// minus before the parse), over the robots. The load's peak, the YAML tree
// beside the spec, is not a count mallinfo2 gives (it tells what is in use,
// not the most that was); massif measures it. Three iterations, whatever
// VIABOT_BENCH_ITERATIONS says (a second and a half in all at N = 10⁴, which
// the test suite's smoke run pays too); --benchmark_repetitions gives more.
#include <benchmark/benchmark.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>

#include "bench_support.hpp"
#include "viabot/io/scenario.hpp"

namespace viabot {
namespace {

void BM_LoadScenario(benchmark::State& state) {
  const auto robots = static_cast<int>(state.range(0));
  const std::string file = VIABOT_SOURCE_DIR "/scenarios/bench/circle_" + std::to_string(robots) + ".yaml";
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    state.SkipWithError(("cannot read " + file).c_str());
    return;
  }
  std::ostringstream text;
  text << in.rdbuf();
  const std::string yaml = text.str();
  io::LoadOptions options;
  options.trajectory = false;  // as `viabot run --no-trajectory`: circle_10000's rows exceed the output limit
  double seconds = 0.0, bytes = 0.0;
  for (auto _ : state) {
    const long before = bench::heap_bytes_in_use();
    const auto start = std::chrono::steady_clock::now();
    io::ScenarioSpec spec = io::parse_scenario(yaml, file, options);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    seconds += elapsed;
    state.SetIterationTime(elapsed);
    bytes = static_cast<double>(bench::heap_bytes_in_use() - before);
    if (static_cast<int>(spec.robots.size()) != robots) state.SkipWithError("the scenario has another robot count");
    spec = io::ScenarioSpec();  // freed here, outside the parse's time (the benchmark's time is manual)
  }
  state.counters["ns_per_robot"] = 1e9 * seconds / (static_cast<double>(state.iterations()) * robots);
  state.counters["spec_bytes_per_robot"] = bytes / robots;
}

}  // namespace
}  // namespace viabot

VIABOT_BENCHMARK(viabot::BM_LoadScenario)
    ->Arg(1000)
    ->Arg(10000)
    ->UseManualTime()
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);
