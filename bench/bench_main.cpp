// The entry point of viabot_bench; the benchmarks are in the other bench_*.cpp.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
