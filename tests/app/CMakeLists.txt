viabot_add_test(test_ready_scenarios SOURCES test_ready_scenarios.cpp LAYERS geometry models behavior sim io app)
target_compile_definitions(test_ready_scenarios PRIVATE VIABOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
viabot_add_test(test_supervisor_features SOURCES test_supervisor_features.cpp LAYERS geometry models behavior sim io app)
viabot_add_test(test_loader_agrees_with_simulator SOURCES test_loader_agrees_with_simulator.cpp
                LAYERS geometry models behavior sim io)
viabot_add_test(test_whole_number_option SOURCES test_whole_number_option.cpp LAYERS cli_options)

# The fleet benchmark scenarios are generated: the committed files must be
# what scripts/generate_bench_scenarios.py writes (standard library only).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME bench_scenarios.generated
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/generate_bench_scenarios.py --check
                   ${PROJECT_SOURCE_DIR}/scenarios/bench)
  set_tests_properties(bench_scenarios.generated PROPERTIES LABELS unit TIMEOUT 120)
endif()
