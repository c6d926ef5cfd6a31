// `naobox run` as the scenario tests call it: quiet, with stderr kept.
#pragma once

#include <filesystem>
#include <sstream>
#include <string>

#include "naobox/scenarios/commands.h"

namespace naobox::scenarios {

inline RunCommandOptions QuietRunOptions(const std::filesystem::path& scenario,
                                         const std::filesystem::path& out, bool frames) {
  RunCommandOptions options;
  options.scenario_path = scenario.string();
  options.out_dir = out.string();
  options.no_frames = !frames;
  options.quiet = true;
  // The browser replay and the plots have their own tests; the rest skip them.
  options.no_replay = true;
  options.no_plots = true;
  return options;
}

// The exit status; *err (when given) gets what went to stderr.
inline int RunKeepingErrors(const RunCommandOptions& options, std::string* err = nullptr) {
  std::ostringstream out, errors;
  const int status = RunRunCommand(options, out, errors);
  if (err) *err = errors.str();
  return status;
}

}  // namespace naobox::scenarios
