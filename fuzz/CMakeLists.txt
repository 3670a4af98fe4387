# libFuzzer targets (issue 4 §3). Configured only with -DVIABOT_FUZZ=ON and
# clang; scripts/fuzz.sh builds and runs them.
#
# The whole tree is instrumented for coverage (-fsanitize=fuzzer-no-link on
# viabot_flags, which every viabot target links, so the library's own code is
# what the fuzzer explores) and each target links libFuzzer's main. Combine
# with -DVIABOT_SANITIZE=ON so that memory errors and undefined behavior are
# findings too (scripts/fuzz.sh does).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VIABOT_FUZZ=ON needs clang (configure with -DCMAKE_CXX_COMPILER=clang++); "
                      "the compiler is ${CMAKE_CXX_COMPILER_ID}")
endif()

target_compile_options(viabot_flags INTERFACE -fsanitize=fuzzer-no-link)

# viabot_add_fuzzer(NAME): fuzz/NAME.cpp, with LLVMFuzzerTestOneInput.
function(viabot_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE viabot::viabot viabot_flags)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

viabot_add_fuzzer(fuzz_scenario_loader)
viabot_add_fuzzer(fuzz_polytope)
viabot_add_fuzzer(fuzz_automaton_step)
viabot_add_fuzzer(fuzz_output_numbers)
# The io layer's private encoders (src/io/output_format.hpp,
# seventeen_digits.hpp), which this target checks against their references.
target_include_directories(fuzz_output_numbers PRIVATE ${PROJECT_SOURCE_DIR}/src/io)

# Every finding, once fixed, is kept in regressions/TARGET/ and replayed by
# ctest (libFuzzer runs the given files once each and fails on a crash).
if(VIABOT_BUILD_TESTS)
  foreach(_target fuzz_scenario_loader fuzz_polytope fuzz_automaton_step fuzz_output_numbers)
    file(GLOB _inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${_target}/*)
    if(_inputs)
      add_test(NAME ${_target}.regressions COMMAND ${_target} ${_inputs})
      set_tests_properties(${_target}.regressions PROPERTIES LABELS unit)
    endif()
  endforeach()
endif()
