cmake_minimum_required(VERSION 3.25)
project(viabot VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Mobile-robot behaviors as hybrid automata: viable sets, velocity profiles, sampled-data viability")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(cmake/viabot_options.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# One library, assembled from one object library per layer (geometry, models,
# behavior, ...). The layers exist so that each can be built and tested on
# its own; users only ever see viabot::viabot.
add_subdirectory(src)
add_subdirectory(apps)

if(PROJECT_IS_TOP_LEVEL)
  option(VIABOT_BUILD_TESTS "Build the tests" ON)
  option(VIABOT_BUILD_BENCH "Build the benchmarks" ON)
  option(VIABOT_BUILD_EXAMPLES "Build the examples" ON)
  if(VIABOT_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
  if(VIABOT_BUILD_BENCH)
    add_subdirectory(bench)
  endif()
  if(VIABOT_BUILD_EXAMPLES)
    add_subdirectory(examples)
  endif()
  add_subdirectory(docs)  # the `docs` target (Doxygen), not built by default
  # The Python module; skipped with a message when pybind11 or Python's
  # headers are missing (python/CMakeLists.txt).
  option(VIABOT_BUILD_PYTHON "Build the Python module (pybind11)" ON)
  if(VIABOT_BUILD_PYTHON)
    add_subdirectory(python)
  endif()
endif()

# libFuzzer targets, clang only (fuzz/CMakeLists.txt, scripts/fuzz.sh); after
# the tests, so that their regression inputs can be ctest tests too.
option(VIABOT_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(VIABOT_FUZZ)
  add_subdirectory(fuzz)
endif()

include(cmake/viabot_install.cmake)
