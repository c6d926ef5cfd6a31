// naobox run A.yaml B.yaml ... -j N: every scenario checked before any runs,
// one folder each, runs in processes of their own whose reports are those of
// runs on their own, lines passed on whole with the run's name, and a status
// that is 0 only when every run succeeded.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "naobox/scenarios/commands.h"
#include "quiet_run.h"

extern char** environ;

namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;

// A short scenario named `name`: a pose change, so that the report has an action.
std::string ShortScenario(const std::string& name, double duration_s = 0.3) {
  return "name: " + name + "\nduration_s: " + std::to_string(duration_s) +
         "\nrobots: {distance_m: 0.3}\nactions:\n  - {at_s: 0.1, robot: red, pose: stand}\n";
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class BatchRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("naobox_batch_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path Write(const std::string& file, const std::string& text) const {
    std::ofstream(dir_ / file) << text;
    return dir_ / file;
  }

  // `naobox run <args> --no-replay --no-plots`, the runs by the real naobox; stderr into *err.
  int Run(std::vector<std::string> args, std::string* err, bool execute = true) const {
    args.insert(args.begin(), {"naobox", "run"});
    args.insert(args.end(), {"--no-replay", "--no-plots"});
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    CommandLineContext context;
    context.program = NAOBOX_BINARY;
    context.execute = execute;
    std::ostringstream o, e;
    const int status = RunCommandLine(static_cast<int>(argv.size()), argv.data(), o, e, context);
    *err = e.str();
    return status;
  }

  fs::path dir_;
};

TEST_F(BatchRunTest, EachRunsIntoItsFolderWithTheReportOfARunOnItsOwn) {
  const fs::path one = Write("one.yaml", ShortScenario("one"));
  const fs::path two = Write("two.yaml", ShortScenario("two", 0.4));
  std::string err;
  ASSERT_EQ(
      Run({one.string(), two.string(), "-j", "2", "--no-frames", "--out", (dir_ / "all").string()},
          &err),
      kExitOk)
      << err;
  // Each line whole, from one run ("[name] ...") or the closing line.
  std::istringstream lines(err);
  int done = 0;
  for (std::string line; std::getline(lines, line);) {
    EXPECT_TRUE(std::regex_match(
        line,
        std::regex(
            R"(\[(one|two)\] naobox: .*|naobox run: 2 scenarios, 2 at a time, .*: all succeeded)")))
        << line;
    done += line.find("naobox: done:") != std::string::npos;
  }
  EXPECT_EQ(done, 2) << err;

  for (const fs::path& scenario : {one, two}) {
    const std::string name = scenario.stem().string();
    const std::string alone = (dir_ / ("alone_" + name)).string();
    ASSERT_EQ(RunKeepingErrors(QuietRunOptions(scenario, alone, false)), kExitOk);
    const std::string report = ReadFile(dir_ / "all" / name / "report.json");
    EXPECT_FALSE(report.empty()) << name;
    EXPECT_EQ(report, ReadFile(fs::path(alone) / "report.json")) << name;
    EXPECT_EQ(ReadFile(dir_ / "all" / name / "timeseries.csv"),
              ReadFile(fs::path(alone) / "timeseries.csv"))
        << name;
  }
}

TEST_F(BatchRunTest, QuietSaysNothingWhenAllSucceed) {
  const fs::path one = Write("one.yaml", ShortScenario("one"));
  const fs::path two = Write("two.yaml", ShortScenario("two"));
  std::string err;
  ASSERT_EQ(Run({one.string(), two.string(), "-q", "--no-frames", "--out", (dir_ / "all").string()},
                &err),
            kExitOk);
  EXPECT_EQ(err, "");
  EXPECT_TRUE(fs::exists(dir_ / "all" / "one" / "report.json"));
  EXPECT_TRUE(fs::exists(dir_ / "all" / "two" / "report.json"));
}

TEST_F(BatchRunTest, ABadScenarioStopsThemAllBeforeAnyRuns) {
  const fs::path good = Write("good.yaml", ShortScenario("good"));
  const fs::path bad = Write("bad.yaml", ShortScenario("bad") + "physics: {step_s: 5}\n");
  std::string err;
  EXPECT_EQ(
      Run({good.string(), bad.string(), "-j", "2", "--no-frames", "--out", (dir_ / "all").string()},
          &err),
      kExitBadInput);
  EXPECT_EQ(err,
            bad.string() + ":6:19: error: physics.step_s: must be in [0.0001, 0.01] s, got 5\n");
  EXPECT_FALSE(fs::exists(dir_ / "all"));
}

TEST_F(BatchRunTest, TwoOfOneNameAreRefusedBeforeAnyRuns) {
  const fs::path first = Write("first.yaml", ShortScenario("same"));
  const fs::path second = Write("second.yaml", ShortScenario("same"));
  const std::string out = (dir_ / "all").string();
  std::string err;
  EXPECT_EQ(Run({first.string(), second.string(), "--no-frames", "--out", out}, &err),
            kExitBadInput);
  EXPECT_EQ(err, second.string() + ":1:7: error: name: 'same' is also the name of " +
                     first.string() + ": both runs would write into " + out +
                     "/same (give each scenario a name of its own)\n");
  EXPECT_EQ(Run({first.string(), first.string(), "--no-frames", "--out", out}, &err),
            kExitBadInput);
  EXPECT_EQ(err, "naobox run: error: " + first.string() +
                     ": given twice (both runs would write into " + out + "/same)\n");
  EXPECT_FALSE(fs::exists(dir_ / "all"));
}

TEST_F(BatchRunTest, JobsMustBeOneOrMore) {
  const fs::path one = Write("one.yaml", ShortScenario("one"));
  const fs::path two = Write("two.yaml", ShortScenario("two"));
  for (const bool execute : {true, false}) {
    for (const char* jobs : {"0", "-1"}) {
      std::string err;
      EXPECT_EQ(Run({one.string(), two.string(), "-j", jobs, "--no-frames"}, &err, execute),
                kExitBadInput);
      EXPECT_EQ(err, "naobox run: error: -j: must be 1 or more runs at once, got " +
                         std::string(jobs) + "\n");
    }
  }
  std::string err;
  EXPECT_EQ(Run({one.string(), "-j", "0"}, &err), kExitBadInput) << "one scenario checks -j too";
  EXPECT_EQ(Run({one.string(), two.string(), "-j", "two"}, &err), kExitBadInput);
  EXPECT_EQ(err.rfind("naobox: error: command line: ", 0), 0u) << err;
}

TEST_F(BatchRunTest, TheClosingLineNamesTheRunThatFailedAndTheStatusIsItsOwn) {
  const fs::path one = Write("one.yaml", ShortScenario("one"));
  const fs::path two = Write("two.yaml", ShortScenario("two"));
  // two's folder holds a file naobox did not write: its run is refused (2), one's goes on.
  fs::create_directories(dir_ / "all" / "two");
  std::ofstream(dir_ / "all" / "two" / "notes.txt") << "mine\n";
  std::string err;
  EXPECT_EQ(
      Run({one.string(), two.string(), "-j", "2", "--no-frames", "--out", (dir_ / "all").string()},
          &err),
      kExitBadInput);
  EXPECT_NE(err.find("[two] naobox run: error: --out: "), std::string::npos) << err;
  EXPECT_NE(err.find("naobox run: 2 scenarios, 2 at a time, "), std::string::npos) << err;
  EXPECT_NE(err.find(": 1 succeeded; failed: two (" + two.string() + ", exit 2)\n"),
            std::string::npos)
      << err;
  EXPECT_TRUE(fs::exists(dir_ / "all" / "one" / "report.json"));
  EXPECT_FALSE(fs::exists(dir_ / "all" / "two" / "report.json"));
}

TEST_F(BatchRunTest, AStopSignalToTheBatchAloneStopsEveryRun) {
  const fs::path one = Write("one.yaml", ShortScenario("one", 30.0));
  const fs::path two = Write("two.yaml", ShortScenario("two", 30.0));
  const std::string out = (dir_ / "all").string(), log = (dir_ / "log.txt").string();
  std::vector<std::string> args = {NAOBOX_BINARY, "run",       one.string(), two.string(), "-j",
                                   "2",           "--no-frames", "--no-replay", "--no-plots", "--out",
                                   out};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  ASSERT_EQ(::posix_spawn(&pid, NAOBOX_BINARY, &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  // Both runs under way, then SIGTERM to the batch only (not its process group).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string text = ReadFile(log);
    if (text.find("[one] naobox: running") != std::string::npos &&
        text.find("[two] naobox: running") != std::string::npos) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  const std::string text = ReadFile(log);
  EXPECT_NE(text.find("0 succeeded; failed: one ("), std::string::npos) << text;
  for (const char* name : {"one", "two"}) {
    EXPECT_NE(ReadFile(dir_ / "all" / name / "report.json").find("\"status\": \"failed\""), std::string::npos)
        << name << "\n"
        << text;
  }
}

TEST_F(BatchRunTest, OneScenarioWithOutIsTheFolderItself) {
  const fs::path one = Write("one.yaml", ShortScenario("one"));
  std::string err;
  ASSERT_EQ(Run({one.string(), "-q", "--no-frames", "--out", (dir_ / "here").string()}, &err),
            kExitOk)
      << err;
  EXPECT_TRUE(fs::exists(dir_ / "here" / "report.json"));
}

TEST_F(BatchRunTest, HelpShowsJobsAndAnExample) {
  const char* argv[] = {"naobox", "help", "run"};
  std::ostringstream o, e;
  ASSERT_EQ(RunCommandLine(3, argv, o, e), kExitOk);
  EXPECT_NE(o.str().find("-j,--jobs N"), std::string::npos) << o.str();
  EXPECT_NE(o.str().substr(o.str().find("Examples:")).find(" -j "), std::string::npos) << o.str();
}

}  // namespace
}  // namespace naobox::scenarios
