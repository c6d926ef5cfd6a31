#include <algorithm>
#include <charconv>
#include <ostream>

#include "naobox/arena/arena.h"
#include "naobox/input/diagnostic.h"
#include "naobox/input/utf8.h"
#include "naobox/robots/robot_model.h"
#include "naobox/scenarios/commands.h"
#include "naobox/scenarios/runner.h"
#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

// Loads a scenario with the command line's overrides (--set, --seed) and
// checks it as the reader does. Prints the error and returns false on bad input.
bool Load(const std::string& path, const std::vector<ScenarioOverride>& overrides, Scenario* scenario,
          std::ostream& err) {
  try {
    *scenario = LoadScenarioWithOverrides(path, overrides);
    return true;
  } catch (const input::InputError& e) {  // a scenario's, a URDF's or an input file's
    err << e.what() << "\n";
  }
  return false;
}

// A pixel count of 1 to 5 digits (the range is checked with the scenario's).
bool ParsePixels(std::string_view text, int* value) {
  constexpr size_t kMaxDigits = 5;
  if (text.empty() || text.size() > kMaxDigits) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

std::string InternalErrorMessage(const std::exception& e) {
  return input::Printable(
      std::string("naobox: internal error (a bug in naobox; please report it with the input that caused it): ") +
          e.what(),
      std::string::npos);
}

bool ToOverrides(const std::string& command, const std::vector<std::string>& sets,
                 const std::optional<std::string>& seed, std::vector<ScenarioOverride>* overrides,
                 std::string* error) {
  overrides->clear();
  for (const std::string& text : sets) {
    ScenarioOverride o;
    if (std::string why; !ParseOverride(text, &o, &why)) {
      *error = "naobox " + command + ": error: --set: " + why;
      return false;
    }
    overrides->push_back(std::move(o));
  }
  // --seed N is --set seed=N, last so that it wins, and named as given. It
  // is read as decimal digits only: as YAML, 010 would be octal and 0x10 hex.
  if (seed) {
    const bool digits = !seed->empty() && seed->size() <= 20 &&
                        std::all_of(seed->begin(), seed->end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits) {
      *error = "naobox " + command + ": error: --seed: expected a decimal integer, got '" + input::Printable(*seed) + "'";
      return false;
    }
    const size_t first = std::min(seed->find_first_not_of('0'), seed->size() - 1);  // 010 is 10
    overrides->push_back({"--seed " + input::Printable(*seed), {"seed"}, seed->substr(first)});
  }
  return true;
}

bool ToRunOptions(const RunCommandOptions& options, RunOptions* run, std::string* error) {
  run->out_dir = options.out_dir;
  if (options.no_frames) run->frames = false;
  if (options.fps) run->fps = *options.fps;
  if (!options.size.empty()) {
    const size_t x = options.size.find('x');
    int width = 0, height = 0;
    if (x == std::string::npos ||
        !ParsePixels(std::string_view(options.size).substr(0, x), &width) ||
        !ParsePixels(std::string_view(options.size).substr(x + 1), &height)) {
      // The value is not repeated: it may be any bytes, and this message is one line.
      *error = "naobox run: error: --size: expected WIDTHxHEIGHT in pixels (e.g. 1280x720)";
      return false;
    }
    run->width = width;
    run->height = height;
  }
  if (!options.camera.empty()) run->camera = options.camera;
  run->quiet = options.quiet;
  run->progress = options.progress;
  run->video = options.video;
  run->profile = options.profile;
  run->force = options.force;
  run->replay = !options.no_replay;
  run->plots = !options.no_plots;
  run->stop_signal = options.stop_signal;
  return true;
}

int RunRunCommand(const RunCommandOptions& options, std::ostream& out, std::ostream& err) {
  RunOptions run;
  if (std::string error; !ToRunOptions(options, &run, &error)) {
    err << error << "\n";
    return kExitBadInput;
  }
  std::vector<ScenarioOverride> overrides;
  if (std::string error; !ToOverrides("run", options.sets, options.seed, &overrides, &error)) {
    err << error << "\n";
    return kExitBadInput;
  }
  Scenario scenario;
  if (!Load(options.scenario_path, overrides, &scenario, err)) return kExitBadInput;
  (void)out;  // results go to files; messages and progress to stderr
  const RunResult result = RunScenario(scenario, run, err);
  if (result.exit_code == kExitBadInput) err << result.error << "\n";
  if (result.exit_code == kExitRunFailure) err << "naobox run: " << result.error << "\n";
  return result.exit_code;
}

int RunValidateCommand(const ValidateCommandOptions& options, std::ostream& out, std::ostream& err) {
  std::vector<ScenarioOverride> overrides;
  if (std::string error; !ToOverrides("validate", options.sets, options.seed, &overrides, &error)) {
    err << error << "\n";
    return kExitBadInput;
  }
  int status = kExitOk;
  for (const std::string& path : options.scenario_paths) {
    Scenario scenario;
    if (!Load(path, overrides, &scenario, err)) {
      status = kExitBadInput;
      continue;
    }
    try {
      Simulation simulation(scenario);  // builds the world: catches overlapping starts
    } catch (const input::InputError& e) {
      err << Locate(scenario, e).what() << "\n";
      status = kExitBadInput;
      continue;
    }
    if (!options.quiet) {
      out << path << ": ok: '" << scenario.name << "', " << input::FormatNumber(scenario.duration_s) << " s, "
          << scenario.actions.size() << (scenario.actions.size() == 1 ? " action\n" : " actions\n");
    }
  }
  return status;
}

}  // namespace naobox::scenarios
