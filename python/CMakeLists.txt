# The Python module `viabot` (pybind11 and numpy from Debian).
#
# The module is a package: python/viabot/__init__.py (copied into the build
# tree) re-exports the compiled extension `viabot._viabot`. After a build,
#     PYTHONPATH=<build>/python /usr/bin/python3 -c "import viabot"
# works; the tests run exactly that way.
#
# Python: Debian's interpreter, /usr/bin/python3, whose numpy, pytest and
# matplotlib come from Debian too. A `python3` earlier on PATH (pyenv, a
# virtualenv) would have neither, so it is not searched for unless the caller
# names one with -DPython3_EXECUTABLE=... .
if(NOT DEFINED Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "viabot: Python module not built (needs ${Python3_EXECUTABLE} with headers, and pybind11-dev)")
  return()
endif()
message(STATUS "viabot: Python module for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")

set(VIABOT_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR})
# Link-time optimization through CMake (GCC: -flto=auto, in parallel) rather
# than pybind11's own -flto, with which GCC warns that it links serially.
# pybind11 leaves LTO to CMake when this is defined.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
pybind11_add_module(viabot_python MODULE
  src/module.cpp
  src/convert.cpp
  src/py_geometry.cpp
  src/py_models.cpp
  src/py_behavior.cpp
  src/py_sim.cpp
  src/py_testing.cpp)
# The layers it binds, like the tests do (tests/CMakeLists.txt), rather than
# the union viabot::viabot: the module then builds while an unrelated layer
# is being written.
target_link_libraries(viabot_python PRIVATE
  viabot_geometry viabot_models viabot_behavior viabot_sim viabot_io viabot_app viabot_flags)
# pybind11's own headers trip -Wshadow/-Wconversion; they are system headers.
target_include_directories(viabot_python SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS})
set_target_properties(viabot_python PROPERTIES
  OUTPUT_NAME _viabot
  LIBRARY_OUTPUT_DIRECTORY ${VIABOT_PYTHON_DIR}/viabot)

# The pure-Python part of the package, copied next to the extension (CMake
# re-copies it whenever it changes).
foreach(file __init__.py)
  configure_file(viabot/${file} ${VIABOT_PYTHON_DIR}/viabot/${file} COPYONLY)
endforeach()

if(VIABOT_BUILD_TESTS)
  # The pytest suite, one ctest test; pytest prints its own count
  # ("N passed") in the test's output.
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${VIABOT_PYTHON_DIR};VIABOT_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1"
    LABELS python TIMEOUT 300)
  if(VIABOT_BUILD_EXAMPLES)
    add_test(NAME example.python.compose_and_run
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/compose_and_run.py
                     --out ${CMAKE_CURRENT_BINARY_DIR}/compose_and_run.png
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(example.python.compose_and_run PROPERTIES
      ENVIRONMENT "PYTHONPATH=${VIABOT_PYTHON_DIR};MPLBACKEND=Agg;MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/mplconfig;PYTHONDONTWRITEBYTECODE=1"
      LABELS python TIMEOUT 120)
  endif()
endif()
