# Tests of the io layer. Two owners share this file; each adds only their own tests.

# Scenario loader.
viabot_add_test(test_scenario SOURCES test_scenario.cpp test_scenario_corpus.cpp LAYERS geometry io)
target_compile_definitions(test_scenario PRIVATE
  VIABOT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
viabot_add_test(test_heap_optional SOURCES test_heap_optional.cpp LAYERS geometry io)

# Outputs and plots.
viabot_add_test(test_output_writer SOURCES test_output_writer.cpp test_output_reader.cpp LAYERS geometry io)
target_compile_definitions(test_output_writer PRIVATE
  VIABOT_TEST_OUTPUT_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data/outputs")
viabot_add_test(test_plot SOURCES test_plot.cpp LAYERS geometry io)
target_link_libraries(test_plot PRIVATE PkgConfig::CAIRO)
target_compile_definitions(test_plot PRIVATE
  VIABOT_TEST_OUTPUT_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data/outputs")

# Exports (--format mat, json): read back with libmatio and nlohmann_json;
# the end-to-end cases run a scenario, hence the app layer.
viabot_add_test(test_export
  SOURCES test_export_format.cpp test_export_json.cpp test_export_mat.cpp
  LAYERS geometry models behavior sim io app)
target_link_libraries(test_export PRIVATE PkgConfig::MATIO)

# The direct text form of sets.json's records against the JSON tree's dump(),
# and the 17-digit numbers of trajectory.csv against std::to_chars; both are
# private to the io layer, hence its source folder.
viabot_add_test(test_output_format SOURCES test_output_format.cpp test_seventeen_digits.cpp LAYERS geometry io)
target_include_directories(test_output_format PRIVATE ${PROJECT_SOURCE_DIR}/src/io)
