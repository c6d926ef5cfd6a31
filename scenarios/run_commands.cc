#include <ostream>
#include <regex>

#include "naobox/arena/arena.h"
#include "naobox/robots/robot_model.h"
#include "naobox/scenarios/commands.h"
#include "naobox/scenarios/runner.h"
#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

// Loads and fully checks a scenario, including what only the arena can tell
// (overlapping start poses). Prints the error and returns false on bad input.
bool Load(const std::string& path, Scenario* scenario, std::ostream& err) {
  try {
    *scenario = LoadScenario(path);
    return true;
  } catch (const ScenarioError& e) {
    err << e.what() << "\n";
  } catch (const robots::ModelError& e) {
    err << e.what() << "\n";
  }
  return false;
}

}  // namespace

int RunRunCommand(const RunCommandOptions& options, std::ostream& out, std::ostream& err) {
  Scenario scenario;
  if (!Load(options.scenario_path, &scenario, err)) return kExitBadInput;
  RunOptions run;
  run.out_dir = options.out_dir;
  if (options.no_frames) run.frames = false;
  if (options.fps != RunCommandOptions::kUnset) run.fps = options.fps;
  if (!options.size.empty()) {
    std::smatch m;
    if (!std::regex_match(options.size, m, std::regex(R"((\d{1,5})x(\d{1,5}))"))) {
      err << "naobox run: --size: expected WIDTHxHEIGHT in pixels (e.g. 1280x720), got '" << options.size << "'\n";
      return kExitBadInput;
    }
    run.width = std::stoi(m[1]);
    run.height = std::stoi(m[2]);
  }
  if (!options.camera.empty()) run.camera = options.camera;
  run.quiet = options.quiet;
  run.progress = options.progress;
  run.video = options.video;
  run.profile = options.profile;
  (void)out;  // results go to files; messages and progress to stderr
  const RunResult result = RunScenario(scenario, run, err);
  if (result.exit_code == kExitBadInput) err << result.error << "\n";
  if (result.exit_code == kExitRunFailure) err << "naobox run: " << result.error << "\n";
  return result.exit_code;
}

int RunValidateCommand(const ValidateCommandOptions& options, std::ostream& out, std::ostream& err) {
  Scenario scenario;
  if (!Load(options.scenario_path, &scenario, err)) return kExitBadInput;
  try {
    Simulation simulation(scenario);  // builds the world: catches overlapping starts
  } catch (const ScenarioError& e) {
    err << e.what() << "\n";  // already located
    return kExitBadInput;
  } catch (const robots::ModelError& e) {
    err << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << options.scenario_path << ": error: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!options.quiet) {
    out << options.scenario_path << ": ok: '" << scenario.name << "', " << scenario.duration_s << " s, "
        << scenario.actions.size() << " actions\n";
  }
  return kExitOk;
}

}  // namespace naobox::scenarios
