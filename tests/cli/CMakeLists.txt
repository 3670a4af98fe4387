# CLI-level tests (issue 4): shell scripts driving the built `viabot`
# program like a user would (exit statuses, messages, output folders,
# signals, permissions, a full disk, limits, determinism). Each runs in its
# own temporary folder; see lib.sh.
find_program(VIABOT_BASH bash REQUIRED)

# viabot_add_cli_test(NAME): tests/cli/NAME.sh, as the ctest test NAME.
function(viabot_add_cli_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_test(NAME ${name}
           COMMAND ${VIABOT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh $<TARGET_FILE:viabot_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS cli TIMEOUT ${T_TIMEOUT} SKIP_RETURN_CODE 77)
endfunction()

viabot_add_cli_test(test_cli_errors)
viabot_add_cli_test(test_cli_bad_corpus)
viabot_add_cli_test(test_cli_output_dir)
viabot_add_cli_test(test_cli_folder_kinds)
viabot_add_cli_test(test_cli_kill)
viabot_add_cli_test(test_cli_unwritable)
viabot_add_cli_test(test_cli_full_disk)
viabot_add_cli_test(test_cli_limits)
viabot_add_cli_test(test_cli_ready_scenarios TIMEOUT 900)
