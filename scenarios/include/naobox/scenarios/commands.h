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

}  // namespace naobox::scenarios
