# The HTML replay (include/viabot/io/html_replay.hpp).

# The page's data, budgets, options and the folder entry point.
viabot_add_test(test_html_replay SOURCES test_html_replay.cpp LAYERS geometry io)

# End to end in headless Chromium (Debian's chromium, driven by playwright-core
# from tests/replay/node_modules, which scripts/bootstrap.sh installs). The
# script exits 77, reported as skipped, only when Chromium is absent. The
# screenshot is left in the build folder (replay_browser/replay.png); set
# VIABOT_README_IMAGE=docs/images/replay_fig6.png to refresh the README's copy.
set(VIABOT_REPLAY_SCENARIO ${PROJECT_SOURCE_DIR}/scenarios/paper/fig6_formation.yaml)
if(NOT EXISTS ${VIABOT_REPLAY_SCENARIO})
  set(VIABOT_REPLAY_SCENARIO ${PROJECT_SOURCE_DIR}/scenarios/paper/fig4_elliptic.yaml)
endif()
find_program(VIABOT_NODE node)
if(VIABOT_NODE)
  add_test(NAME replay_browser
           COMMAND ${VIABOT_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/replay_browser_test.mjs
                   --viabot $<TARGET_FILE:viabot_cli> --scenario ${VIABOT_REPLAY_SCENARIO}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/replay_browser)
else()
  # Without Node.js the test cannot run: skipped if Chromium is absent too,
  # failed otherwise (the bootstrap should have provided both).
  add_test(NAME replay_browser
           COMMAND sh -c "if [ -x /usr/bin/chromium ]; then echo 'FAIL: node not found'; exit 1; else echo 'SKIP: no chromium'; exit 77; fi")
endif()
set_tests_properties(replay_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS e2e)
