# viabot_bench: every benchmark of viabot in one Google Benchmark program.
#
#   build/bench/viabot_bench --benchmark_filter=Geometry
#   scripts/callgrind_step.sh 'BM_Project'        # instructions per iteration
#
# Add a benchmark file with one line in the list below. Register benchmarks
# with VIABOT_BENCHMARK (bench_support.hpp) so that the callgrind script can
# fix their iteration count.
find_package(benchmark REQUIRED)

set(VIABOT_BENCH_SOURCES
  bench_main.cpp
  bench_geometry.cpp
  bench_step.cpp
  bench_fleet.cpp
  bench_formation.cpp
  bench_loader.cpp
)

add_executable(viabot_bench ${VIABOT_BENCH_SOURCES})
target_include_directories(viabot_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# BM_FormationPatrol and BM_LoadScenario read scenarios/bench/.
target_compile_definitions(viabot_bench PRIVATE VIABOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(viabot_bench PRIVATE viabot::viabot benchmark::benchmark)

# A smoke run in the test suite keeps the benchmarks building and running;
# the numbers come from running the program on its own.
if(VIABOT_BUILD_TESTS)
  # Without the crowds of 1000 and 10000 robots (seconds and minutes per
  # iteration, bench_fleet.cpp; the filter's pattern matches both).
  add_test(NAME bench.smoke COMMAND viabot_bench --benchmark_min_time=0.0001
           --benchmark_filter=-BM_FleetCircleCrowd/1000)
  set_tests_properties(bench.smoke PROPERTIES LABELS bench TIMEOUT 120
    ENVIRONMENT VIABOT_BENCH_ITERATIONS=10)
endif()
