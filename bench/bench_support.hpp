#pragma once
// Registration of viabot's benchmarks, and the heap count their memory
// figures are made of.
//
// VIABOT_BENCHMARK(fn) is BENCHMARK(fn) plus one thing: when the environment
// variable VIABOT_BENCH_ITERATIONS=N is set, every benchmark runs exactly N
// iterations, once. scripts/callgrind_step.sh relies on it to count
// instructions per iteration. (Google Benchmark 1.8 has
// --benchmark_min_time=Nx for this; Debian 12 ships 1.7.1, which has not.)
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>

namespace viabot::bench {

/// Heap bytes in use now: glibc's mallinfo2() counts every allocation,
/// operator new and Eigen's malloc alike, in every arena, the allocator's
/// own chunk headers included. A count, not a sample of resident pages, so
/// the same on every run.
inline long heap_bytes_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<long>(m.uordblks + m.hblkhd);
}

inline void apply_environment(benchmark::internal::Benchmark* b) {
  const char* text = std::getenv("VIABOT_BENCH_ITERATIONS");
  if (text == nullptr || *text == '\0') return;
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(text, &end, 10);
  if (errno != 0 || *end != '\0' || n < 1) {
    std::fprintf(stderr, "viabot_bench: VIABOT_BENCH_ITERATIONS='%s' is not a positive integer\n", text);
    std::exit(2);
  }
  b->Iterations(static_cast<benchmark::IterationCount>(n));
}

}  // namespace viabot::bench

#define VIABOT_BENCHMARK(fn) BENCHMARK(fn)->Apply(::viabot::bench::apply_environment)
