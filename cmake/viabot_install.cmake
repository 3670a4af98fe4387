# Installs viabot as a CMake package and a pkg-config module:
#
#   find_package(viabot 0.1 CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE viabot::viabot)
#
#   c++ -std=c++20 app.cpp $(pkg-config --cflags --libs viabot)
#
# viabot::viabot is a static library, so its users must link whatever its
# layers link. A layer that links an outside library declares the package once,
# in its src/<module>/CMakeLists.txt, next to its find_package():
#
#   find_package(yaml-cpp REQUIRED GLOBAL)
#   viabot_add_layer(io SOURCES ... DEPENDS ...)
#   target_link_libraries(viabot_io PRIVATE yaml-cpp)
#   set_property(GLOBAL APPEND PROPERTY VIABOT_PUBLIC_DEPENDENCIES "yaml-cpp")
#   set_property(GLOBAL APPEND PROPERTY VIABOT_PKGCONFIG_REQUIRES "yaml-cpp")
#
# An entry of VIABOT_PUBLIC_DEPENDENCIES is either the arguments of one
# find_dependency() call ("yaml-cpp", "Eigen3 3.3 NO_MODULE"), or, for a
# library found through pkg-config with
#   pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# the entry "PKGCONFIG CAIRO cairo" (prefix, then the module spec), which
# recreates PkgConfig::CAIRO for the users and adds the module to viabot.pc.
# VIABOT_PKGCONFIG_REQUIRES lists pkg-config modules for viabot.pc's Requires.
#
# This file runs after src/, so it can forward each layer's outside link
# libraries to viabot itself; a layer never has to touch the viabot target.
# That is why outside packages are found GLOBAL (find_package(... GLOBAL),
# pkg_check_modules(... IMPORTED_TARGET GLOBAL ...)): their imported targets
# must be visible here, outside the layer's directory.
include(CMakePackageConfigHelpers)

set_property(GLOBAL APPEND PROPERTY VIABOT_PUBLIC_DEPENDENCIES "Eigen3 3.3 NO_MODULE")
set_property(GLOBAL APPEND PROPERTY VIABOT_PKGCONFIG_REQUIRES "eigen3")

# Forward the layers' outside libraries (anything that is not a viabot layer
# or viabot_flags) to the library that users link.
get_property(_viabot_layers GLOBAL PROPERTY VIABOT_LAYERS)
foreach(_layer IN LISTS _viabot_layers)
  foreach(_kind IN ITEMS INTERFACE_LINK_LIBRARIES LINK_LIBRARIES)
    get_target_property(_libs ${_layer} ${_kind})
    if(NOT _libs)
      continue()
    endif()
    foreach(_lib IN LISTS _libs)
      if(_lib MATCHES "^viabot_" OR _lib STREQUAL "Eigen3::Eigen" OR _lib MATCHES "^\\$<")
        continue()
      endif()
      if(NOT TARGET ${_lib})
        get_target_property(_layer_dir ${_layer} SOURCE_DIR)
        get_property(_local_imports DIRECTORY ${_layer_dir} PROPERTY IMPORTED_TARGETS)
        if(_lib MATCHES "::" OR _lib IN_LIST _local_imports)
          message(FATAL_ERROR "${_layer} links ${_lib}, an imported target that viabot::viabot "
            "cannot see: find its package with GLOBAL (find_package(<pkg> REQUIRED GLOBAL) or "
            "pkg_check_modules(<PREFIX> REQUIRED IMPORTED_TARGET GLOBAL <module>)); "
            "see cmake/viabot_install.cmake")
        endif()
      endif()
      if(_kind STREQUAL "INTERFACE_LINK_LIBRARIES")
        target_link_libraries(viabot PUBLIC ${_lib})
      else()
        target_link_libraries(viabot PRIVATE ${_lib})
      endif()
    endforeach()
  endforeach()
endforeach()

# viabot_flags is exported because its -ffp-contract=off (and, in a
# sanitizer build, -fsanitize) must reach users' code that inlines viabot's
# headers. The warning options are viabot's own policy: users do not inherit
# them.
get_target_property(_flags viabot_flags INTERFACE_COMPILE_OPTIONS)
if(_flags)
  set(_kept "")
  foreach(_flag IN LISTS _flags)
    if(_flag MATCHES "^-W")
      list(APPEND _kept "$<BUILD_INTERFACE:${_flag}>")
    else()
      list(APPEND _kept "${_flag}")
    endif()
  endforeach()
  set_target_properties(viabot_flags PROPERTIES INTERFACE_COMPILE_OPTIONS "${_kept}")
endif()

# The config file's find_dependency() block, one call per declared package.
get_property(_viabot_deps GLOBAL PROPERTY VIABOT_PUBLIC_DEPENDENCIES)
get_property(_viabot_pc_requires GLOBAL PROPERTY VIABOT_PKGCONFIG_REQUIRES)
list(REMOVE_DUPLICATES _viabot_deps)
set(VIABOT_FIND_DEPENDENCIES "")
set(_viabot_need_pkgconfig OFF)
foreach(_dep IN LISTS _viabot_deps)
  separate_arguments(_args UNIX_COMMAND "${_dep}")
  list(GET _args 0 _first)
  if(_first STREQUAL "PKGCONFIG")
    list(LENGTH _args _n)
    if(_n LESS 3)
      message(FATAL_ERROR "VIABOT_PUBLIC_DEPENDENCIES entry '${_dep}': expected 'PKGCONFIG <PREFIX> <module>'")
    endif()
    list(GET _args 1 _prefix)
    list(SUBLIST _args 2 -1 _modules)
    list(JOIN _modules " " _modules)
    if(NOT _viabot_need_pkgconfig)
      string(APPEND VIABOT_FIND_DEPENDENCIES "find_dependency(PkgConfig)\n")
      set(_viabot_need_pkgconfig ON)
    endif()
    string(APPEND VIABOT_FIND_DEPENDENCIES
      "if(NOT TARGET PkgConfig::${_prefix})\n"
      "  pkg_check_modules(${_prefix} QUIET IMPORTED_TARGET ${_modules})\n"
      "  if(NOT ${_prefix}_FOUND)\n"
      "    set(viabot_FOUND FALSE)\n"
      "    set(viabot_NOT_FOUND_MESSAGE \"viabot needs the pkg-config module ${_modules}\")\n"
      "    return()\n"
      "  endif()\n"
      "endif()\n")
    list(APPEND _viabot_pc_requires ${_modules})
  else()
    string(APPEND VIABOT_FIND_DEPENDENCIES "find_dependency(${_dep})\n")
  endif()
endforeach()
list(REMOVE_DUPLICATES _viabot_pc_requires)
list(JOIN _viabot_pc_requires ", " VIABOT_PC_REQUIRES)

set(_viabot_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/viabot)
install(TARGETS viabot viabot_flags EXPORT viabotTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/viabot DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT viabotTargets NAMESPACE viabot:: DESTINATION ${_viabot_cmake_dir})

configure_package_config_file(cmake/viabotConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/viabotConfig.cmake
  INSTALL_DESTINATION ${_viabot_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/viabotConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/viabotConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/viabotConfigVersion.cmake
        DESTINATION ${_viabot_cmake_dir})

# viabot.pc, relocatable: the prefix is found from the .pc file's own place,
# so `cmake --install build --prefix P` works for any P.
set(_viabot_pc_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(VIABOT_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(VIABOT_PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
else()
  file(RELATIVE_PATH _up "/viabot_root/${_viabot_pc_dir}" "/viabot_root")
  string(REGEX REPLACE "/$" "" _up "${_up}")
  set(VIABOT_PC_PREFIX "\${pcfiledir}/${_up}")
  set(VIABOT_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(VIABOT_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  set(VIABOT_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
# The flags of viabot_flags that change results, not the warnings: users who
# compile viabot's inline code must not fuse multiply-adds either.
set(VIABOT_PC_CFLAGS "-ffp-contract=off")
if(VIABOT_SANITIZE)
  string(APPEND VIABOT_PC_CFLAGS " -fsanitize=address,undefined")
  set(VIABOT_PC_LIBS_EXTRA " -fsanitize=address,undefined")
endif()
configure_file(cmake/viabot.pc.in ${CMAKE_CURRENT_BINARY_DIR}/viabot.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/viabot.pc DESTINATION ${_viabot_pc_dir})
