// The naobox subcommands, callable from main() and from tests. Each returns
// the process exit status: 0 success, 1 run failure, 2 bad input.
#pragma once

#include <iosfwd>
#include <string>

namespace naobox::scenarios {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailure = 1;
inline constexpr int kExitBadInput = 2;

struct ModelCommandOptions {
  std::string urdf_path;
  bool json = false;
};
int RunModelCommand(const ModelCommandOptions& options, std::ostream& out, std::ostream& err);

struct RunCommandOptions {
  std::string scenario_path;
  std::string out_dir;
  bool no_frames = false;
  static constexpr int kUnset = -1000000;
  int fps = kUnset;      // kUnset: the scenario's
  std::string size;      // "WxH"; empty: the scenario's
  std::string camera;    // empty: the scenario's
  bool quiet = false;
  bool progress = false;  // the CLI sets it when stderr is a terminal
  bool video = false;
  bool profile = false;
};
int RunRunCommand(const RunCommandOptions& options, std::ostream& out, std::ostream& err);

struct ValidateCommandOptions {
  std::string scenario_path;
  bool quiet = false;
};
int RunValidateCommand(const ValidateCommandOptions& options, std::ostream& out, std::ostream& err);

struct TableCommandOptions {
  bool json = false;
  bool quiet = false;
  std::string dir;  // the four Table I scenarios; empty: the bundled scenarios/table1/
};
int RunTableCommand(const TableCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace naobox::scenarios
