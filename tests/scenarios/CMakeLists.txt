naobox_test(scenarios_test
  SOURCES bad_scenario_test.cc scenario_run_test.cc step_strike_test.cc impact_step_test.cc snapshot_test.cc
          output_folder_test.cc data_dir_test.cc video_test.cc replay_output_test.cc step_action_test.cc bound_command_test.cc plot_command_test.cc
          set_option_test.cc start_jitter_test.cc batch_run_test.cc shared_model_test.cc swing_strike_test.cc
          repertoire_strike_test.cc fast_strike_test.cc fight_test.cc push_action_test.cc move_action_test.cc balance_test.cc get_up_test.cc kick_test.cc
          recovery_step_test.cc
  LIBS naobox::scenarios naobox::render nlohmann_json::nlohmann_json)
# The concurrent-run test starts the real tool as a second process.
target_compile_definitions(scenarios_test PRIVATE NAOBOX_BINARY="$<TARGET_FILE:naobox>")
add_dependencies(scenarios_test naobox)
# plot_command_test.cc reaches MakePlots through its private header.
target_include_directories(scenarios_test PRIVATE ${PROJECT_SOURCE_DIR}/scenarios/src)

# The bash completion script, sourced in bash: its completions for a few
# command lines, and its lists of commands and options against the program's.
add_test(NAME bash_completion
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/completion_test.sh
                 ${NAOBOX_SOURCE_DIR}/scenarios/completion/naobox.bash $<TARGET_FILE:naobox>)
set_tests_properties(bash_completion PROPERTIES TIMEOUT 60)
