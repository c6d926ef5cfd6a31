// naobox run A.yaml B.yaml ... -j N: several scenarios, each run by a naobox
// process of its own (`naobox run A.yaml --out out/a ...`), up to N at once.
//
// Processes rather than threads: a run is then exactly the run it would be on
// its own (the same code, so the same report to the byte), one that crashes
// or blows up costs only its own scenario, each keeps its own signal handling
// and exit status, and nothing has to prove Bullet's, Mesa's and the planners'
// global state safe to share. What a process costs beside a thread is a
// second parse of its scenario, a few milliseconds.
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include "child_process.h"
#include "naobox/input/diagnostic.h"
#include "naobox/input/utf8.h"
#include "naobox/render/camera.h"
#include "naobox/render/renderer.h"
#include "naobox/scenarios/commands.h"
#include "naobox/scenarios/names.h"
#include "naobox/scenarios/output_folder.h"
#include "naobox/scenarios/runner.h"
#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;

// How often the wait for the runs' output looks at the stop signal.
constexpr int kPollMs = 100;
// A run's output line longer than this is passed on in pieces.
constexpr size_t kMaxLineBytes = 64 * 1024;

// What RunScenario refuses for every scenario alike before it writes
// anything, checked once here so that a batch stops before its first run
// (each run checks again). The messages are RunScenario's.
std::string CheckCommonOptions(const RunOptions& run) {
  if (run.fps && (*run.fps < render::kMinFps || *run.fps > render::kMaxFps)) {
    return "naobox run: error: --fps: must be in [" + std::to_string(render::kMinFps) + ", " +
           std::to_string(render::kMaxFps) + "]";
  }
  auto side_ok = [](const std::optional<int>& side) {
    return !side || (*side >= render::kMinImageSide && *side <= render::kMaxImageSide);
  };
  if (!side_ok(run.width) || !side_ok(run.height)) {
    return "naobox run: error: --size: width and height must be in [" +
           std::to_string(render::kMinImageSide) + ", " + std::to_string(render::kMaxImageSide) +
           "] pixels";
  }
  if (run.camera && !render::ParseCameraPreset(*run.camera)) {
    return "naobox run: error: --camera: unknown camera '" + input::Printable(*run.camera) + "'" +
           input::DidYouMean(*run.camera, CameraNames()) + " (expected one of " +
           input::JoinNames(CameraNames()) + ")";
  }
  if (run.video && !FindOnPath("ffmpeg")) {
    return "naobox run: error: --video: ffmpeg is not installed (apt-get install ffmpeg); "
           "without --video the runs write the PNG frames only";
  }
  return "";
}

// The same for what depends on the scenario: its output with the command
// line's overrides. "" when it can run.
std::string CheckScenarioOptions(const std::string& path, const Scenario& scenario,
                                 const RunOptions& run) {
  OutputSpec out = scenario.output;
  if (run.frames) out.frames = *run.frames;
  if (run.fps) out.fps = *run.fps;
  if (run.width) out.width = *run.width;
  if (run.height) out.height = *run.height;
  const std::string file = input::Printable(path, std::string::npos);
  if (run.video && !out.frames)
    return "naobox run: error: " + file + ": --video: needs frames (it has none)";
  if (const std::string why = CheckOutputSize(scenario, out); !why.empty()) {
    return "naobox run: error: " + file + ": --fps, --size: " + why;
  }
  return "";
}

// The child's command line: the parent's run options, its own folder, and
// the scenario last, after "--" (a file named "-x.yaml" is not an option).
// Values go as --option=VALUE, so that one starting with '-' stays a value.
std::vector<std::string> RunArguments(const RunCommandOptions& o, const std::string& path,
                                      const fs::path& out_dir) {
  std::vector<std::string> args = {"naobox", "run"};
  for (const std::string& set : o.sets) args.push_back("--set=" + set);
  if (o.seed) args.push_back("--seed=" + *o.seed);
  args.push_back("--out=" + out_dir.string());
  if (o.fps) args.push_back("--fps=" + std::to_string(*o.fps));
  if (!o.size.empty()) args.push_back("--size=" + o.size);
  if (!o.camera.empty()) args.push_back("--camera=" + o.camera);
  const std::pair<bool, const char*> flags[] = {
      {o.force, "--force"},         {o.no_frames, "--no-frames"}, {o.video, "--video"},
      {o.no_replay, "--no-replay"}, {o.no_plots, "--no-plots"},   {o.profile, "--profile"},
      {o.quiet, "--quiet"}};
  for (const auto& [set, flag] : flags) {
    if (set) args.push_back(flag);
  }
  args.push_back("--");
  args.push_back(path);
  return args;
}

// One scenario of the batch.
struct Job {
  std::string path;
  std::string name;
  fs::path out_dir;
  pid_t pid = -1;       // running while > 0
  int output_fd = -1;   // its stdout and stderr
  std::string pending;  // output after the last newline
  bool started = false;
  bool finished = false;
  int status = kExitOk;  // the exit status, or what a signal counts as
  std::string how;       // how it ended, for the summary: "exit 1", "killed by signal 11 (...)"
};

// Passes a run's complete lines on, prefixed with its name, one write each
// (`last`: the run's output ended, and so does its last line).
void PassLinesOn(Job* job, std::ostream& err, bool last) {
  size_t begin = 0;
  for (;;) {
    size_t end = job->pending.find('\n', begin);
    if (end == std::string::npos && job->pending.size() - begin > kMaxLineBytes)
      end = begin + kMaxLineBytes;
    if (end == std::string::npos && last && begin < job->pending.size()) end = job->pending.size();
    if (end == std::string::npos) break;
    std::string line = "[" + job->name + "] " + job->pending.substr(begin, end - begin) + "\n";
    err << line << std::flush;
    const bool newline = end < job->pending.size() && job->pending[end] == '\n';
    begin = newline ? end + 1 : end;
    if (begin >= job->pending.size()) break;
  }
  job->pending.erase(0, begin);
}

// What a run's wait status comes to: its exit status, or for a signal 1 (a
// stop signal: the run was interrupted) or 3 (a crash: naobox's bug).
void Record(Job* job, int wait_status) {
  job->finished = true;
  if (WIFEXITED(wait_status)) {
    job->status = WEXITSTATUS(wait_status);
    job->how = "exit " + std::to_string(job->status);
    return;
  }
  const int signal = WIFSIGNALED(wait_status) ? WTERMSIG(wait_status) : 0;
  const bool crash = signal == SIGSEGV || signal == SIGBUS || signal == SIGFPE ||
                     signal == SIGILL || signal == SIGABRT;
  job->status = crash ? kExitInternal : kExitRunFailure;
  job->how = "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
}

}  // namespace

int RunBatchCommand(const BatchRunOptions& options, std::ostream& out, std::ostream& err) {
  (void)out;  // as naobox run: results go to files, messages to stderr
  const auto start = std::chrono::steady_clock::now();
  if (options.jobs < 1) {
    err << "naobox run: error: -j: must be 1 or more runs at once, got " << options.jobs << "\n";
    return kExitBadInput;
  }
  if (options.program.empty()) {
    err << InternalErrorMessage(
               std::logic_error("naobox run: several scenarios, but no naobox program to run them"))
        << "\n";
    return kExitInternal;
  }
  RunOptions run;
  std::vector<ScenarioOverride> overrides;
  if (std::string error;
      !ToRunOptions(options.run, &run, &error) ||
      !ToOverrides("run", options.run.sets, options.run.seed, &overrides, &error) ||
      !(error = CheckCommonOptions(run)).empty()) {
    err << error << "\n";
    return kExitBadInput;
  }

  // Every scenario is read and its world built, as `naobox validate` does,
  // and every error reported, before the first run.
  std::vector<Job> jobs;
  std::map<std::string, size_t> by_name;  // the first job of each name
  std::set<std::string> reported;         // the messages said
  bool bad = false;
  for (const std::string& path : options.scenario_paths) {
    Scenario scenario;
    try {
      scenario = LoadScenarioWithOverrides(path, overrides);
      Simulation simulation(scenario);
    } catch (const input::InputError& e) {
      // A --set that is wrong for every scenario is said once.
      if (const std::string message = scenario.file.empty() ? e.what() : Locate(scenario, e).what();
          reported.insert(message).second) {
        err << message << "\n";
      }
      bad = true;
      continue;
    }
    if (const std::string why = CheckScenarioOptions(path, scenario, run); !why.empty()) {
      err << why << "\n";
      bad = true;
      continue;
    }
    Job job;
    job.path = path;
    job.name = scenario.name;
    job.out_dir = (run.out_dir.empty() ? fs::path("out") : run.out_dir) / scenario.name;
    // The folder is named after the scenario: two of one name would write into one folder.
    if (const auto [it, inserted] = by_name.emplace(job.name, jobs.size()); !inserted) {
      const std::string& first = jobs[it->second].path;
      std::error_code ec;
      const bool same_file = fs::equivalent(first, path, ec);
      const std::string folder = input::Printable(job.out_dir.string(), std::string::npos);
      err << (same_file
                  ? "naobox run: error: " + input::Printable(path, std::string::npos) +
                        ": given twice (both runs would write into " + folder + ")"
                  : Locate(scenario, input::InputError(
                                         "name", "'" + job.name + "' is also the name of " +
                                                     input::Printable(first, std::string::npos) +
                                                     ": both runs would write into " + folder +
                                                     " (give each scenario a name of its own)"))
                        .what())
          << "\n";
      bad = true;
      continue;
    }
    jobs.push_back(std::move(job));
  }
  if (bad) return kExitBadInput;

  const size_t parallel = std::min(jobs.size(), static_cast<size_t>(options.jobs));
  std::vector<Job*> running;
  size_t next = 0;
  int forwarded_signal = 0;
  while (running.size() > 0 || (next < jobs.size() && forwarded_signal == 0)) {
    // An interruption stops what runs (each ends as a failed run, its
    // report saying so) and starts nothing more. A terminal's Ctrl-C reaches
    // the runs anyway; a kill of this process alone is passed on.
    const int signal = options.run.stop_signal ? options.run.stop_signal->load() : 0;
    if (signal != 0 && forwarded_signal == 0) {
      forwarded_signal = signal;
      for (Job* job : running) ::kill(job->pid, signal);
    }
    while (forwarded_signal == 0 && running.size() < parallel && next < jobs.size()) {
      Job& job = jobs[next++];
      job.started = true;
      if (const int error = StartCaptured(options.program, RunArguments(options.run, job.path, job.out_dir),
                                          &job.pid, &job.output_fd);
          error != 0) {
        job.finished = true;
        job.status = kExitInternal;
        job.how = "could not start " + input::Printable(options.program, std::string::npos) + " (" +
                  std::strerror(error) + ")";
        err << "[" << job.name << "] naobox run: " << job.how << "\n";
        continue;
      }
      running.push_back(&job);
    }
    if (running.empty()) continue;

    std::vector<pollfd> polled;
    for (const Job* job : running) polled.push_back({job->output_fd, POLLIN, 0});
    if (::poll(polled.data(), polled.size(), kPollMs) < 0 && errno != EINTR) {
      throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    }
    for (size_t i = 0; i < polled.size(); ++i) {
      if (polled[i].revents == 0) continue;
      Job& job = *running[i];
      char buffer[16384];
      const ssize_t n = ::read(job.output_fd, buffer, sizeof buffer);
      if (n > 0) {
        job.pending.append(buffer, static_cast<size_t>(n));
        PassLinesOn(&job, err, false);
        continue;
      }
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      // The end of its output: the run is ending.
      PassLinesOn(&job, err, true);
      ::close(job.output_fd);
      job.output_fd = -1;
      int wait_status = 0;
      while (::waitpid(job.pid, &wait_status, 0) < 0 && errno == EINTR) {
      }
      Record(&job, wait_status);
      job.pid = -1;
    }
    std::erase_if(running, [](const Job* job) { return job->finished; });
  }

  // The closing line: errors always, success unless quiet.
  int status = kExitOk;
  std::vector<std::string> failed, not_run;
  for (const Job& job : jobs) {
    if (!job.started) {
      not_run.push_back(job.name);
      status = std::max(status, kExitRunFailure);
    } else if (job.status != kExitOk) {
      failed.push_back(job.name + " (" + input::Printable(job.path, std::string::npos) + ", " +
                       job.how + ")");
      status = std::max(status, job.status);
    }
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostringstream summary;
  summary << "naobox run: " << jobs.size() << " scenarios, " << parallel << " at a time, "
          << std::fixed << std::setprecision(1) << wall_s << " s: ";
  if (status == kExitOk) {
    if (options.run.quiet) return kExitOk;
    summary << "all succeeded";
  } else {
    summary << jobs.size() - failed.size() - not_run.size() << " succeeded";
    for (size_t i = 0; i < failed.size(); ++i)
      summary << (i == 0 ? "; failed: " : "; ") << failed[i];
    if (!not_run.empty()) summary << "; not run (interrupted): " << input::JoinNames(not_run);
  }
  err << summary.str() << "\n";
  return status;
}

}  // namespace naobox::scenarios
