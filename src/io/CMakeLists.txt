# The io layer: scenario files (YAML) and outputs/plots. Two owners share this
# file; each edits only their own source list.
# Scenario loader: yaml-cpp (0.7 on Debian 12, target `yaml-cpp`), found
# GLOBAL so that viabot::viabot can forward it (see cmake/viabot_install.cmake).
if(NOT TARGET yaml-cpp)
  find_package(yaml-cpp 0.7 REQUIRED GLOBAL)
endif()

# Scenario loader (YAML → ScenarioSpec).
set(VIABOT_IO_SCENARIO_SOURCES
  scenario.cpp
  yaml_tree.cpp
)

# Outputs and plots.
set(VIABOT_IO_OUTPUT_SOURCES
)

viabot_add_layer(io SOURCES ${VIABOT_IO_SCENARIO_SOURCES} ${VIABOT_IO_OUTPUT_SOURCES} DEPENDS geometry)
target_link_libraries(viabot_io PRIVATE yaml-cpp)
set_property(GLOBAL APPEND PROPERTY VIABOT_PUBLIC_DEPENDENCIES "yaml-cpp")
set_property(GLOBAL APPEND PROPERTY VIABOT_PKGCONFIG_REQUIRES "yaml-cpp")
