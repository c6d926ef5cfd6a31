naobox_test(scenarios_test
  SOURCES bad_scenario_test.cc scenario_run_test.cc step_strike_test.cc impact_step_test.cc snapshot_test.cc
          output_folder_test.cc data_dir_test.cc video_test.cc
  LIBS naobox::scenarios nlohmann_json::nlohmann_json)
# The concurrent-run test starts the real tool as a second process.
target_compile_definitions(scenarios_test PRIVATE NAOBOX_BINARY="$<TARGET_FILE:naobox>")
add_dependencies(scenarios_test naobox)
