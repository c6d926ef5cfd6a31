#include "child_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <sstream>

extern char** environ;

namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;

// What is kept of a program's output: its end, where the error is (a
// traceback is a few KB).
constexpr size_t kMaxOutputBytes = 64 * 1024;

}  // namespace

std::optional<fs::path> FindOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::stringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty() || dir[0] != '/') continue;
    const fs::path candidate = fs::path(dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

int StartCaptured(const std::string& program, std::vector<std::string> args, pid_t* pid, int* output_fd) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return errno;  // CLOEXEC: other children do not hold it open
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  int error = posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  if (error == 0) error = posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  if (error == 0) error = posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  if (error == 0) error = posix_spawn(pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (error != 0) {
    ::close(fds[0]);
    return error;
  }
  *output_fd = fds[0];
  return 0;
}

ChildResult RunCaptured(std::vector<std::string> args) {
  ChildResult result;
  if (args.empty()) {
    result.start_error = EINVAL;
    return result;
  }
  if (args[0].find('/') == std::string::npos) {
    const auto found = FindOnPath(args[0]);
    if (!found) {
      result.start_error = ENOENT;
      return result;
    }
    args[0] = found->string();
  }
  pid_t pid = 0;
  int fd = -1;
  const std::string program = args[0];
  if (const int error = StartCaptured(program, std::move(args), &pid, &fd); error != 0) {
    result.start_error = error;
    return result;
  }
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n > 0) {
      result.output.append(buffer, static_cast<size_t>(n));
      if (result.output.size() > 2 * kMaxOutputBytes) result.output.erase(0, result.output.size() - kMaxOutputBytes);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;
    }
  }
  ::close(fd);
  if (result.output.size() > kMaxOutputBytes) result.output.erase(0, result.output.size() - kMaxOutputBytes);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return result;
  }
  if (WIFEXITED(status)) result.exit_status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

std::string LastLine(const std::string& output) {
  std::istringstream lines(output);
  std::string last;
  for (std::string line; std::getline(lines, line);) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last;
}

}  // namespace naobox::scenarios
