# `cmake --build build --target docs`: the API documentation from the headers
# (docs/Doxyfile), written to build/docs/html. Not part of the default build
# (no ALL) and not needed by the tests. Needs Debian's doxygen
# (scripts/bootstrap.sh installs it); without it the target says so and fails.
find_package(Doxygen QUIET)
set(_viabot_docs_out ${PROJECT_BINARY_DIR}/docs)
if(DOXYGEN_FOUND)
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_viabot_docs_out}
    COMMAND ${CMAKE_COMMAND} -E env VIABOT_SOURCE_DIR=${PROJECT_SOURCE_DIR} VIABOT_DOCS_OUT=${_viabot_docs_out}
            VIABOT_VERSION=${PROJECT_VERSION} $<TARGET_FILE:Doxygen::doxygen> ${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile
    COMMAND ${CMAKE_COMMAND} -E echo "viabot API documentation: ${_viabot_docs_out}/html/index.html"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Generating the API documentation with Doxygen"
    VERBATIM)
else()
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E echo "the docs target needs doxygen (Debian package doxygen; scripts/bootstrap.sh installs it)"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
endif()
