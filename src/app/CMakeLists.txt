viabot_add_layer(app
  SOURCES
    scenario_builder.cpp
    run_scenario.cpp
  DEPENDS geometry models behavior sim io)
target_link_libraries(viabot_app PUBLIC nlohmann_json::nlohmann_json)
