set(_sweep_layers geometry models behavior sim io app sweep)
foreach(_t sweep_spec run_record sweep_summary sweep_plot sweep_runner)
  viabot_add_test(${_t}_test SOURCES test_${_t}.cpp LAYERS ${_sweep_layers})
  target_compile_definitions(${_t}_test PRIVATE VIABOT_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
endforeach()

# The program end to end (threads, shards, resume, replay; and MPI ranks).
foreach(_mode local mpi)
  add_test(NAME sweep_cli_${_mode}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_sweep_identity.sh $<TARGET_FILE:viabot_cli>
            ${PROJECT_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_BINARY_DIR}/cli_${_mode} ${_mode})
  set_tests_properties(sweep_cli_${_mode} PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()

if(VIABOT_SANITIZE)
  # Open MPI under LeakSanitizer: keep the MCA and PMIx components loaded and
  # unwind through libraries built without frame pointers, so that the
  # library patterns of scripts/sanitizers/lsan.supp match their leaks.
  set_tests_properties(sweep_cli_mpi PROPERTIES ENVIRONMENT_MODIFICATION
    "OMPI_MCA_mca_base_component_disable_dlclose=set:1;PMIX_MCA_mca_base_component_disable_dlclose=set:1;ASAN_OPTIONS=string_append::fast_unwind_on_malloc=0")
endif()
