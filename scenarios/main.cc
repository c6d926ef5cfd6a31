// naobox: the command-line tool. Parsing only; every command lives in the
// scenarios library so that tests call the same code.
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "naobox/scenarios/commands.h"

namespace {

constexpr const char* kDescription =
    "naobox: two Nao H25 robots boxing in a Bullet physics world.\n"
    "Exit status: 0 success, 1 run failure (e.g. a physics blow-up), 2 bad input.";

}  // namespace

int main(int argc, char** argv) {
  using namespace naobox::scenarios;
  CLI::App app{kDescription, "naobox"};
  app.require_subcommand(1);
  app.footer(
      "Examples:\n"
      "  naobox model robots/nao/nao.urdf\n"
      "  naobox model robots/nao/nao.urdf --json\n"
      "Run 'naobox <command> --help' for a command's options.");

  ModelCommandOptions model_options;
  CLI::App* model = app.add_subcommand(
      "model", "Summary of a robot model: links, joints and limits, total mass, standing height, "
               "reach, link positions in the zero pose.");
  model->add_option("URDF", model_options.urdf_path, "URDF file")->required();
  model->add_flag("--json", model_options.json,
                  "JSON output, with every link origin in the zero pose (torso at the origin)");
  model->footer("Example:\n  naobox model robots/nao/nao.urdf --json > nao.json");

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  if (model->parsed()) return RunModelCommand(model_options, std::cout, std::cerr);
  return kExitBadInput;
}
