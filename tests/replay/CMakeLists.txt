# The browser replay: its pure helpers under Node's test runner
# (data_test.mjs), and the page in headless Chromium against an OSMesa frame
# (replay_test.mjs: skipped, exit 77, where Chromium is not installed).
set(_node_modules ${NAOBOX_SOURCE_DIR}/replay/node_modules)
find_program(NAOBOX_NODE node)
if(NOT NAOBOX_NODE OR NOT TARGET naobox_replay)
  message(WARNING "Node.js or replay/node_modules is missing (scripts/setup installs them): "
                  "the replay tests are not registered")
  return()
endif()
add_test(NAME replay_data COMMAND ${NAOBOX_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/data_test.mjs)
add_test(NAME replay_browser
         COMMAND ${NAOBOX_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/replay_test.mjs --naobox $<TARGET_FILE:naobox>
                 --scenario ${NAOBOX_SOURCE_DIR}/scenarios/default.yaml --work ${CMAKE_CURRENT_BINARY_DIR}/browser
                 --modules ${_node_modules})
set_tests_properties(replay_data replay_browser PROPERTIES LABELS replay)
set_tests_properties(replay_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
