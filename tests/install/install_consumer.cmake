# cmake -P script run by the install.consumer test (see CMakeLists.txt here).
# Fails with a message saying which step went wrong.
cmake_minimum_required(VERSION 3.25)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: ${what} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${PREFIX}" "${CONSUMER_BUILD}")

run("cmake --install" ${CMAKE_COMMAND} --install "${VIABOT_BUILD_DIR}" --prefix "${PREFIX}")
foreach(f ${LIBDIR}/cmake/viabot/viabotConfig.cmake ${LIBDIR}/pkgconfig/viabot.pc
          include/viabot/geometry/polytope.hpp)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "install test: ${PREFIX}/${f} was not installed")
  endif()
endforeach()

# 1. find_package(viabot CONFIG REQUIRED) from a separate project. The
#    package registry is off, so only the fresh prefix can satisfy it.
run("configuring examples/consumer" ${CMAKE_COMMAND} -S "${CONSUMER_SOURCE}" -B "${CONSUMER_BUILD}"
    -G "${GENERATOR}" -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
    -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
file(STRINGS "${CONSUMER_BUILD}/CMakeCache.txt" found_dir REGEX "^viabot_DIR:")
if(NOT found_dir MATCHES "${PREFIX}")
  message(FATAL_ERROR "install test: the consumer found another viabot: ${found_dir}")
endif()
run("building examples/consumer" ${CMAKE_COMMAND} --build "${CONSUMER_BUILD}")
run("running viabot_consumer" "${CONSUMER_BUILD}/viabot_consumer" "${CONSUMER_BUILD}/run")
message(STATUS "${run_output}")

# 2. The same program through pkg-config.
if(PKG_CONFIG)
  set(ENV{PKG_CONFIG_PATH} "${PREFIX}/${LIBDIR}/pkgconfig")
  run("pkg-config viabot" ${PKG_CONFIG} --cflags --libs viabot)
  separate_arguments(pc_flags UNIX_COMMAND "${run_output}")
  run("compiling with pkg-config flags" ${CXX} -std=c++20 "${CONSUMER_SOURCE}/main.cpp"
      -o "${CONSUMER_BUILD}/viabot_consumer_pc" ${pc_flags})
  run("running viabot_consumer_pc" "${CONSUMER_BUILD}/viabot_consumer_pc" "${CONSUMER_BUILD}/run_pc")
  message(STATUS "${run_output}")
else()
  message(STATUS "pkg-config not found: viabot.pc not checked")
endif()
# 3. The installed program, with the exports.
run("installed viabot run --format mat,json" "${PREFIX}/bin/viabot" run "${CONSUMER_SOURCE}/../../scenarios/paper/fig4_elliptic.yaml"
    --out "${CONSUMER_BUILD}/run_cli" --format mat --format json --quiet)
foreach(f trajectory.csv trajectory.mat trajectory.json summary.json)
  if(NOT EXISTS "${CONSUMER_BUILD}/run_cli/${f}")
    message(FATAL_ERROR "install test: the installed viabot did not write ${f}")
  endif()
endforeach()
message(STATUS "install test: ok")
