# The sweep layer: Monte-Carlo sweeps of scenarios (docs/sweeps.md).
# OpenMPI (Debian's libopenmpi-dev) is optional: when CMake finds MPI, the
# MPI path (mpi_sweep.cpp) is compiled and `mpirun -np N viabot sweep` spreads
# runs over ranks; otherwise mpi_stub.cpp keeps everything in one process.
if(NOT TARGET yaml-cpp)
  find_package(yaml-cpp 0.7 REQUIRED GLOBAL)
endif()
if(NOT TARGET PkgConfig::CAIRO)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)
endif()
option(VIABOT_WITH_MPI "Build the MPI path of viabot sweep when MPI is found" ON)
if(VIABOT_WITH_MPI AND NOT TARGET MPI::MPI_CXX)
  find_package(MPI COMPONENTS CXX QUIET GLOBAL)
endif()

set(VIABOT_SWEEP_SOURCES sweep_spec.cpp scenario_checks.cpp run_record.cpp sweep_summary.cpp sweep_plot.cpp sweep_runner.cpp)
if(VIABOT_WITH_MPI AND TARGET MPI::MPI_CXX)
  list(APPEND VIABOT_SWEEP_SOURCES mpi_sweep.cpp)
  set(VIABOT_SWEEP_MPI ON CACHE INTERNAL "the sweep layer has the MPI path")
  message(STATUS "viabot sweep: MPI found (${MPI_CXX_LIBRARY_VERSION_STRING}); mpirun support on")
else()
  list(APPEND VIABOT_SWEEP_SOURCES mpi_stub.cpp)
  set(VIABOT_SWEEP_MPI OFF CACHE INTERNAL "the sweep layer has the MPI path")
  message(STATUS "viabot sweep: MPI not found; sweeps run in one process")
endif()

viabot_add_layer(sweep SOURCES ${VIABOT_SWEEP_SOURCES} DEPENDS geometry models behavior sim io app)
target_link_libraries(viabot_sweep PUBLIC nlohmann_json::nlohmann_json PRIVATE yaml-cpp PkgConfig::CAIRO)
if(VIABOT_SWEEP_MPI)
  target_link_libraries(viabot_sweep PRIVATE MPI::MPI_CXX)
  set_property(GLOBAL APPEND PROPERTY VIABOT_PUBLIC_DEPENDENCIES "MPI COMPONENTS CXX")
  set_property(GLOBAL APPEND PROPERTY VIABOT_PKGCONFIG_REQUIRES "ompi-cxx")
endif()
