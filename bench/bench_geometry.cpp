// Geometry on the per-step path: the largest violation (the automaton's
// guard) and the exact Euclidean projection, on the paper's regular polygon
// of radius 0.3 m with 15 facets (Fig. 4) and with 64 and 256 facets to show
// how the cost grows with m.
//
// The query points lie outside the polygon, on a circle of radius 0.45 m, at
// angles that fall both in facet regions (one active facet) and in vertex
// regions (two), cycled so that no single branch is measured alone.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <numbers>

#include "bench_support.hpp"
#include "viabot/geometry/polytope.hpp"

namespace viabot {
namespace {

constexpr int kPoints = 64;

std::array<Vector2, kPoints> outside_points() {
  std::array<Vector2, kPoints> points;
  for (int k = 0; k < kPoints; ++k) {
    // An irrational step (golden angle) spreads the points over all regions.
    const double a = k * std::numbers::pi * (3.0 - std::sqrt(5.0));
    points[k] = 0.45 * Vector2(std::cos(a), std::sin(a));
  }
  return points;
}

void BM_MaxViolation(benchmark::State& state) {
  const Polytope polygon = Polytope::regular_polygon(static_cast<int>(state.range(0)), 0.3);
  const auto points = outside_points();
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(polygon.max_violation(points[k]));
    k = (k + 1) % kPoints;
  }
  state.counters["facets"] = static_cast<double>(polygon.num_facets());
}
VIABOT_BENCHMARK(BM_MaxViolation)->Arg(15)->Arg(64)->Arg(256);

void BM_Project(benchmark::State& state) {
  const Polytope polygon = Polytope::regular_polygon(static_cast<int>(state.range(0)), 0.3);
  const auto points = outside_points();
  int k = 0;
  for (auto _ : state) {
    Vector x = polygon.project(points[k]);
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kPoints;
  }
  state.counters["facets"] = static_cast<double>(polygon.num_facets());
}
VIABOT_BENCHMARK(BM_Project)->Arg(15)->Arg(64)->Arg(256);

}  // namespace
}  // namespace viabot
