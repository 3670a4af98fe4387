# install(EXPORT) and a package config, so that another project can say
#   find_package(viabot REQUIRED)
#   target_link_libraries(app PRIVATE viabot::viabot)
include(CMakePackageConfigHelpers)

install(TARGETS viabot viabot_flags EXPORT viabotTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/viabot DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT viabotTargets NAMESPACE viabot:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/viabot)

configure_package_config_file(cmake/viabotConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/viabotConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/viabot)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/viabotConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/viabotConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/viabotConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/viabot)
