// Internal to scenarios: running a helper program (ffmpeg, python3) with an
// argument vector, no shell.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace naobox::scenarios {

// `program` in the absolute folders of PATH (empty and relative entries are
// skipped: the working folder is never searched), executable; nullopt if none.
std::optional<std::filesystem::path> FindOnPath(const std::string& program);

struct ChildResult {
  int start_error = 0;   // non-zero: the program could not be started (an errno)
  int exit_status = -1;  // -1: it did not exit normally
  int signal = 0;        // the signal that ended it
  std::string output;    // its stdout and stderr, interleaved; the last 64 KB of them
};

// Starts the executable `program` with the argument vector `args` (args[0]
// is what it sees as its name), stdin from /dev/null, stdout and stderr into
// one pipe whose read end (close-on-exec) is returned in *output_fd. 0, or
// an errno.
int StartCaptured(const std::string& program, std::vector<std::string> args, pid_t* pid, int* output_fd);

// Runs `args` (args[0] is a path, or a name looked up with FindOnPath) with
// stdin from /dev/null and stdout and stderr captured together.
ChildResult RunCaptured(std::vector<std::string> args);

// The last non-empty line of a program's output ("" if none).
std::string LastLine(const std::string& output);

}  // namespace naobox::scenarios
