viabot_add_test(test_ready_scenarios SOURCES test_ready_scenarios.cpp LAYERS geometry models behavior sim io app)
target_compile_definitions(test_ready_scenarios PRIVATE VIABOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
viabot_add_test(test_supervisor_features SOURCES test_supervisor_features.cpp LAYERS geometry models behavior sim io app)
