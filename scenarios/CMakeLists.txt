naobox_module(scenarios
  SOURCES model_command.cc
  PUBLIC_DEPS naobox::robots
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

add_executable(naobox main.cc)
target_compile_options(naobox PRIVATE ${NAOBOX_WARNINGS})
target_link_libraries(naobox PRIVATE naobox::scenarios CLI11::CLI11)
# build/naobox, next to nothing else: the command users type.
set_target_properties(naobox PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
