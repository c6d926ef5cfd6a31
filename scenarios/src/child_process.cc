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
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    result.start_error = errno;
    return result;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  int file_actions = posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  if (file_actions == 0) file_actions = posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  if (file_actions == 0) file_actions = posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned =
      file_actions != 0 ? file_actions : posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (spawned != 0) {
    ::close(fds[0]);
    result.start_error = spawned;
    return result;
  }
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n > 0) {
      result.output.append(buffer, static_cast<size_t>(n));
      if (result.output.size() > 2 * kMaxOutputBytes) result.output.erase(0, result.output.size() - kMaxOutputBytes);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;
    }
  }
  ::close(fds[0]);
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
