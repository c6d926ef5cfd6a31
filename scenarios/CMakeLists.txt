# scenarios/: the bundled scenario files (*.yaml, table1/) are data; the
# module's code is under src/ and its public headers under include/.
naobox_module(scenarios
  SOURCES src/model_command.cc src/scenario.cc src/names.cc src/simulation.cc src/strikes.cc src/runner.cc
          src/scene_builder.cc src/timeseries.cc src/run_commands.cc src/table_command.cc src/output_folder.cc
          src/command_line.cc src/data_dir.cc src/replay.cc src/bound_command.cc src/child_process.cc src/plots.cc
          src/batch_run.cc src/boxer.cc src/moves.cc src/fight_command.cc src/balance.cc src/get_up.cc
          src/recovery_step.cc
  PUBLIC_DEPS naobox::input naobox::robots naobox::planner naobox::arena naobox::referee
  PRIVATE_DEPS naobox::render yaml-cpp nlohmann_json::nlohmann_json
               CLI11::CLI11)
# Where ProjectDir() looks for the bundled data (scenario.h has the order):
# beside the program in the installed layout, under the prefix built for,
# and the source folder for a program inside this build tree.
file(RELATIVE_PATH _bin_to_data ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/naobox)
set(_data_dir_definitions
  NAOBOX_BIN_TO_DATA_DIR="${_bin_to_data}"
  NAOBOX_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/naobox"
  NAOBOX_BUILD_DIR="${CMAKE_BINARY_DIR}"
  NAOBOX_SOURCE_DIR="${NAOBOX_SOURCE_DIR}")
set_source_files_properties(src/data_dir.cc PROPERTIES COMPILE_DEFINITIONS "${_data_dir_definitions}")

add_executable(naobox src/main.cc)
target_compile_options(naobox PRIVATE ${NAOBOX_WARNINGS})
target_link_libraries(naobox PRIVATE naobox::scenarios)
# build/naobox: the command users type.
set_target_properties(naobox PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS naobox EXPORT naoboxTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The bundled scenarios, with their layout: scenarios/*.yaml, scenarios/table1/*.yaml.
file(GLOB _bundled_scenarios CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
install(FILES ${_bundled_scenarios} DESTINATION ${NAOBOX_INSTALL_DATADIR}/scenarios)
install(DIRECTORY table1 DESTINATION ${NAOBOX_INSTALL_DATADIR}/scenarios FILES_MATCHING PATTERN "*.yaml")
# Bash completion, where bash-completion loads it from the first time naobox is completed.
install(FILES completion/naobox.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME naobox)
# plot.py, which MakePlots (src/plots.cc) finds under the data folder: here, not in
# python/, so that a build without the Python module (the asan preset) installs it too.
install(FILES ${NAOBOX_SOURCE_DIR}/python/naobox/plot.py DESTINATION ${NAOBOX_INSTALL_DATADIR}/python/naobox)
target_link_libraries(naobox_scenarios PRIVATE ${CMAKE_DL_LIBS})  # dladdr, in src/data_dir.cc
