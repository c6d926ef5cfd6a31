naobox_module(scenarios
  SOURCES model_command.cc scenario.cc names.cc simulation.cc strikes.cc runner.cc scene_builder.cc timeseries.cc
          run_commands.cc table_command.cc output_folder.cc command_line.cc
  PUBLIC_DEPS naobox::robots naobox::arena
  PRIVATE_DEPS naobox::input naobox::planner naobox::render yaml-cpp nlohmann_json::nlohmann_json
               CLI11::CLI11)
# Relative URDF paths in scenarios fall back to the project's bundled models.
target_compile_definitions(naobox_scenarios PRIVATE NAOBOX_SOURCE_DIR="${NAOBOX_SOURCE_DIR}")

add_executable(naobox main.cc)
target_compile_options(naobox PRIVATE ${NAOBOX_WARNINGS})
target_link_libraries(naobox PRIVATE naobox::scenarios)
# build/naobox: the command users type.
set_target_properties(naobox PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS naobox EXPORT naoboxTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The bundled scenarios, with their layout: scenarios/*.yaml, scenarios/table1/*.yaml.
file(GLOB _bundled_scenarios CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
install(FILES ${_bundled_scenarios} DESTINATION ${NAOBOX_INSTALL_DATADIR}/scenarios)
install(DIRECTORY table1 DESTINATION ${NAOBOX_INSTALL_DATADIR}/scenarios FILES_MATCHING PATTERN "*.yaml")
