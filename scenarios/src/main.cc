// naobox: the command-line tool. The command line itself lives in the
// scenarios library (RunCommandLine) so that tests and the fuzzer call the
// same code; main() adds the terminal check and the signals.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "naobox/scenarios/commands.h"

namespace {

// Set by SIGINT, SIGTERM or SIGHUP: `naobox run` stops at the next physics
// step and ends as a failed run (report says status "failed").
std::atomic<int> stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "set from a signal handler");

void OnStopSignal(int signal) { stop_signal.store(signal); }

}  // namespace

int main(int argc, char** argv) {
  using namespace naobox::scenarios;
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction action {};
    action.sa_handler = OnStopSignal;
    sigemptyset(&action.sa_mask);
    sigaction(signal, &action, nullptr);
  }
  CommandLineContext context;
  context.stop_signal = &stop_signal;
  context.progress = ::isatty(STDERR_FILENO) != 0;  // the progress line only on a terminal
  const int status = RunCommandLine(argc, argv, std::cout, std::cerr, context);
  // Interrupted: die of the same signal once the outputs are safe, so that a
  // shell loop or make stops too.
  if (const int signal = stop_signal.load(); signal != 0) {
    std::cout.flush();
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
  return status;
}
