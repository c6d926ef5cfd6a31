// The naobox command line (CLI11): every subcommand and option, then the
// command run through the functions in commands.h. main() only adds signals.
#include <CLI/CLI.hpp>
#include <algorithm>

#include "naobox/input/diagnostic.h"
#include "naobox/render/renderer.h"
#include "naobox/input/utf8.h"
#include "naobox/scenarios/commands.h"
#include "naobox/scenarios/names.h"
#include "naobox/scenarios/runner.h"

namespace naobox::scenarios {
namespace {

// CLI11 quotes the arguments it rejects; they are cut to keep the message short.
constexpr size_t kMaxMessageBytes = 300;

constexpr const char* kDescription =
    "naobox: two Nao H25 robots boxing in a Bullet physics world.\n"
    "Exit status: 0 success, 1 run failure (e.g. a physics blow-up), 2 bad input, 3 internal error.";

}  // namespace

int RunCommandLine(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
                   const CommandLineContext& context) {
  CLI::App app{kDescription, "naobox"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "naobox 0.1.0");
  app.footer(
      "Examples:\n"
      "  naobox run scenarios/default.yaml             # frames and report into out/default/\n"
      "  naobox run scenarios/stand.yaml --no-frames   # physics only\n"
      "  naobox validate scenarios/table1/straight.yaml\n"
      "  naobox table                                  # the report's Table I, measured\n"
      "  naobox model robots/nao/nao.urdf --json\n"
      "Run 'naobox <command> --help' for a command's options; docs/ has the guide.");

  ModelCommandOptions model_options;
  CLI::App* model = app.add_subcommand(
      "model",
      "Summary of a robot model: links, joints and limits, total mass, standing height, "
      "reach, link positions in the zero pose.");
  model->add_option("URDF", model_options.urdf_path, "URDF file")->required();
  model->add_flag("--json", model_options.json,
                  "JSON output, with every link origin in the zero pose (torso at the origin)");
  model->footer("Example:\n  naobox model robots/nao/nao.urdf --json > nao.json");

  RunCommandOptions run_options;
  int fps = 0;
  CLI::App* run =
      app.add_subcommand("run",
                         "Run a scenario headless: writes DIR/report.json, DIR/timeseries.csv and "
                         "DIR/frames/frame_000001.png ... (DIR defaults to out/<scenario name>).");
  run->add_option("SCENARIO", run_options.scenario_path, "scenario YAML file")->required();
  run->add_option("--out", run_options.out_dir,
                  "output folder (default out/<scenario name>): new, empty, or one naobox wrote");
  run->add_flag("--force", run_options.force,
                "write into a folder that holds other files too (only naobox's own earlier "
                "outputs there are removed)");
  run->add_flag("--no-frames", run_options.no_frames,
                "do not render frames (physics and report only)");
  CLI::Option* fps_option = run->add_option(
      "--fps", fps, "frames per simulated second, " + std::to_string(render::kMinFps) + " to " +
          std::to_string(render::kMaxFps) + " (default: the scenario's, 30)");
  run->add_option("--size", run_options.size,
                  "frame size WIDTHxHEIGHT (default: the scenario's, 640x480)");
  run->add_option("--camera", run_options.camera,
                  input::JoinNames(CameraNames()) + " (default: the scenario's, side)");
  run->add_flag("--video", run_options.video,
                "also make fight.mp4 with ffmpeg (refused before the run when ffmpeg is missing)");
  run->add_flag("--no-replay", run_options.no_replay, "do not write replay.html (the fight in a browser)");
  run->add_flag("--no-plots", run_options.no_plots,
                "do not write plots/ and contact_sheet.png (they need python3-matplotlib)");
  run->add_flag("--profile", run_options.profile, "print where the wall-clock time went");
  run->add_flag("-q,--quiet", run_options.quiet, "print nothing but errors");
  run->footer(
      "Examples:\n"
      "  naobox run scenarios/default.yaml\n"
      "  naobox run scenarios/stand.yaml --no-frames --out /tmp/stand\n"
      "  naobox run scenarios/default.yaml --camera orbit --size 1280x720 --video");

  ValidateCommandOptions validate_options;
  CLI::App* validate = app.add_subcommand(
      "validate",
      "Check scenarios (syntax, fields, ranges, names, action order, start poses) "
      "without running them.");
  validate->add_option("SCENARIO", validate_options.scenario_paths, "scenario YAML files")->required();
  validate->add_flag("-q,--quiet", validate_options.quiet, "print nothing but errors");
  validate->footer(
      "Examples:\n  naobox validate my_fight.yaml && naobox run my_fight.yaml\n  naobox validate scenarios/*.yaml");

  TableCommandOptions table_options;
  CLI::App* table = app.add_subcommand(
      "table",
      "The report's Table I (straight; straight + Bezier; straight + potential field; "
      "Bezier + potential field), measured in physics, beside the report's figures.");
  table->add_flag("--json", table_options.json, "JSON output");
  table->add_option(
      "--dir", table_options.dir,
      "folder with the four Table I scenarios (default: the bundled scenarios/table1/)");
  table->add_flag("-q,--quiet", table_options.quiet, "no progress lines on stderr");
  table->footer("Example:\n  naobox table\n  naobox table --json > table1.json");

  std::string help_topic;
  CLI::App* help = app.add_subcommand("help", "Show the help of a command (naobox help run).");
  help->add_option("COMMAND", help_topic, "model, run, validate or table");

  // An unknown command: name the close one, rather than CLI11's "A subcommand is required".
  std::vector<std::string> commands;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    commands.push_back(sub->get_name());
  }
  auto unknown_command = [&](const std::string& name) {
    err << "naobox: error: unknown command '" << input::Printable(name, kMaxMessageBytes) << "'"
        << input::DidYouMean(name, commands) << " (commands: " << input::JoinNames(commands) << ")\n";
    return kExitBadInput;
  };
  if (argc > 1 && argv[1][0] != '-' &&
      std::find(commands.begin(), commands.end(), std::string(argv[1])) == commands.end()) {
    return unknown_command(argv[1]);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e, out, err);  // --help, --version
  } catch (const CLI::ParseError& e) {
    // One line in the house format rather than CLI11's two.
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    err << "naobox: error: command line: " << input::Printable(what, kMaxMessageBytes)
        << " (naobox --help lists the commands and their options)\n";
    return kExitBadInput;
  }
  if (help->parsed()) {
    if (help_topic.empty()) {
      out << app.help();
      return kExitOk;
    }
    if (help_topic == "help" ||
        std::find(commands.begin(), commands.end(), help_topic) == commands.end()) {
      return unknown_command(help_topic);
    }
    out << app.get_subcommand(help_topic)->help("naobox");
    return kExitOk;
  }
  if (fps_option->count() > 0) run_options.fps = fps;
  run_options.stop_signal = context.stop_signal;
  run_options.progress = context.progress;

  if (!context.execute) {
    if (!run->parsed()) return kExitOk;
    RunOptions checked;
    std::string error;
    if (ToRunOptions(run_options, &checked, &error)) return kExitOk;
    err << error << "\n";
    return kExitBadInput;
  }
  // Bad input is the user's to fix (2); anything else that escapes a
  // command is naobox's (3), and says so.
  try {
    if (model->parsed()) return RunModelCommand(model_options, out, err);
    if (run->parsed()) return RunRunCommand(run_options, out, err);
    if (validate->parsed()) return RunValidateCommand(validate_options, out, err);
    if (table->parsed()) return RunTableCommand(table_options, out, err);
  } catch (const input::InputError& e) {
    err << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << InternalErrorMessage(e) << "\n";
    return kExitInternal;
  }
  return kExitBadInput;
}

}  // namespace naobox::scenarios
