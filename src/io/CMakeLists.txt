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
  atomic_file.cpp
  folder_lock.cpp
  folder_marker.cpp
  output_format.cpp
  output_reader.cpp
  output_writer.cpp
  plot.cpp
  seventeen_digits.cpp
  plot_output_directory.cpp
)

# Exports (`viabot run --format mat,json`): libmatio for MAT files.
set(VIABOT_IO_EXPORT_SOURCES
  export_columns.cpp
  export_format.cpp
  export_json.cpp
  export_mat.cpp
)

# HTML replay (html_replay.hpp): the page's template, style and script are
# files in replay_assets/, turned into a generated header at build time.
set(VIABOT_REPLAY_ASSET_DIR ${CMAKE_CURRENT_SOURCE_DIR}/replay_assets)
set(VIABOT_REPLAY_ASSETS_HEADER ${CMAKE_CURRENT_BINARY_DIR}/replay_assets/replay_assets.hpp)
add_custom_command(
  OUTPUT ${VIABOT_REPLAY_ASSETS_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${VIABOT_REPLAY_ASSETS_HEADER}
          "-DINPUTS=Template=${VIABOT_REPLAY_ASSET_DIR}/replay.html|Style=${VIABOT_REPLAY_ASSET_DIR}/replay.css|Script=${VIABOT_REPLAY_ASSET_DIR}/replay.js"
          -P ${VIABOT_REPLAY_ASSET_DIR}/embed_assets.cmake
  DEPENDS ${VIABOT_REPLAY_ASSET_DIR}/embed_assets.cmake ${VIABOT_REPLAY_ASSET_DIR}/replay.html
          ${VIABOT_REPLAY_ASSET_DIR}/replay.css ${VIABOT_REPLAY_ASSET_DIR}/replay.js
  COMMENT "Embedding the HTML replay page"
  VERBATIM)
set(VIABOT_IO_REPLAY_SOURCES
  html_replay.cpp
  ${VIABOT_REPLAY_ASSETS_HEADER}
)

viabot_add_layer(io SOURCES ${VIABOT_IO_SCENARIO_SOURCES} ${VIABOT_IO_OUTPUT_SOURCES} ${VIABOT_IO_EXPORT_SOURCES} ${VIABOT_IO_REPLAY_SOURCES} DEPENDS geometry)
target_link_libraries(viabot_io PRIVATE yaml-cpp)
target_include_directories(viabot_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/replay_assets)  # HTML replay
set_property(GLOBAL APPEND PROPERTY VIABOT_PUBLIC_DEPENDENCIES "yaml-cpp")
set_property(GLOBAL APPEND PROPERTY VIABOT_PKGCONFIG_REQUIRES "yaml-cpp")

# Outputs and plots: nlohmann_json appears in the public headers (summaries
# are JSON); Cairo only inside plot.cpp. Both are found GLOBAL so that
# viabot::viabot and the tests can see the imported targets (see
# cmake/viabot_install.cmake), and only if nobody found them before.
if(NOT TARGET nlohmann_json::nlohmann_json)
  find_package(nlohmann_json 3 REQUIRED GLOBAL)
endif()
if(NOT TARGET PkgConfig::CAIRO)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)
endif()
target_link_libraries(viabot_io PUBLIC nlohmann_json::nlohmann_json PRIVATE PkgConfig::CAIRO)
set_property(GLOBAL APPEND PROPERTY VIABOT_PUBLIC_DEPENDENCIES "nlohmann_json 3" "PKGCONFIG CAIRO cairo")
set_property(GLOBAL APPEND PROPERTY VIABOT_PKGCONFIG_REQUIRES "nlohmann_json")

# Exports: libmatio (Debian libmatio-dev, pkg-config `matio`), only inside
# export_mat.cpp; found GLOBAL like Cairo so that viabot::viabot forwards it.
if(NOT TARGET PkgConfig::MATIO)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET GLOBAL matio)
endif()
target_link_libraries(viabot_io PRIVATE PkgConfig::MATIO)
set_property(GLOBAL APPEND PROPERTY VIABOT_PUBLIC_DEPENDENCIES "PKGCONFIG MATIO matio")
