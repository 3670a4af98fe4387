find_package(CLI11 CONFIG REQUIRED)
# How whole-number options read what a user types; its own library so that
# tests/app can test it.
add_library(viabot_cli_options STATIC whole_number_option.cpp)
target_include_directories(viabot_cli_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(viabot_cli_options PUBLIC CLI11::CLI11 PRIVATE viabot_flags)
add_executable(viabot_cli viabot.cpp cli_common.cpp cmd_run.cpp cmd_validate.cpp cmd_plot.cpp cmd_replay.cpp cmd_sweep.cpp)
set_target_properties(viabot_cli PROPERTIES OUTPUT_NAME viabot RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(viabot_cli PRIVATE viabot::viabot viabot_flags viabot_cli_options CLI11::CLI11)
install(TARGETS viabot_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
