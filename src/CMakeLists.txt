# viabot_add_layer(NAME SOURCES... DEPENDS layers...)
# Each layer is an object library; viabot::viabot is their union.
function(viabot_add_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(viabot_${name} OBJECT ${L_SOURCES})
  target_include_directories(viabot_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
  target_link_libraries(viabot_${name} PUBLIC viabot_flags Eigen3::Eigen)
  foreach(dep IN LISTS L_DEPENDS)
    target_link_libraries(viabot_${name} PUBLIC viabot_${dep})
  endforeach()
  set_property(GLOBAL APPEND PROPERTY VIABOT_LAYERS viabot_${name})
endfunction()

# Layers, each depending only on those before it.
add_subdirectory(geometry)
add_subdirectory(models)
add_subdirectory(behavior)
add_subdirectory(sim)
add_subdirectory(io)
add_subdirectory(app)
add_subdirectory(sweep)

get_property(layers GLOBAL PROPERTY VIABOT_LAYERS)
set(objects)
foreach(layer IN LISTS layers)
  list(APPEND objects $<TARGET_OBJECTS:${layer}>)
endforeach()
add_library(viabot STATIC ${objects})
add_library(viabot::viabot ALIAS viabot)
set_target_properties(viabot PROPERTIES EXPORT_NAME viabot)
target_include_directories(viabot PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(viabot PUBLIC viabot_flags Eigen3::Eigen)

# The union carries the layers' own third-party dependencies (yaml-cpp,
# Cairo, nlohmann_json, ...), so that linking viabot::viabot is enough.
set(third_party)
foreach(layer IN LISTS layers)
  get_target_property(libs ${layer} LINK_LIBRARIES)
  foreach(lib IN LISTS libs)
    if(lib AND NOT lib MATCHES "^viabot_" AND NOT lib STREQUAL "Eigen3::Eigen")
      list(APPEND third_party ${lib})
    endif()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES third_party)
target_link_libraries(viabot PUBLIC ${third_party})
