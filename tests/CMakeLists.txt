find_package(GTest REQUIRED)
include(GoogleTest)

# viabot_add_test(NAME SOURCES... LAYERS layers...)
# One executable per test file group; links only the layers it needs, so a
# layer can be tested while another is being written.
function(viabot_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LAYERS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  foreach(layer IN LISTS T_LAYERS)
    target_link_libraries(${name} PRIVATE viabot_${layer})
  endforeach()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE viabot_flags GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(models)
add_subdirectory(behavior)
add_subdirectory(io)
add_subdirectory(support)
add_subdirectory(install)
