# Tests of the io layer. Two owners share this file; each adds only their own tests.

# Scenario loader.
viabot_add_test(test_scenario SOURCES test_scenario.cpp test_scenario_corpus.cpp LAYERS geometry io)
target_compile_definitions(test_scenario PRIVATE
  VIABOT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
