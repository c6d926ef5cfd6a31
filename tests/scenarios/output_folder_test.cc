// The output folder's rules (docs/report.md): a run writes only into a new,
// empty or naobox-marked folder; --force keeps others' files; one run at a
// time; a failed or interrupted run leaves nothing that looks complete.
#include "naobox/scenarios/output_folder.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "naobox/scenarios/commands.h"
#include "quiet_run.h"

extern char** environ;

namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Names in a folder, sorted, for comparisons.
std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("naobox_out_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // 0.1 s, two small frames: the files matter here, not the physics.
    std::ofstream(scenario_) << "# short\nname: short\nduration_s: 0.1\n"
                                "output: {fps: 20, width: 32, height: 24}\n";
  }
  void TearDown() override {
    fs::remove_all(dir_);
    fs::remove(scenario_);
  }

  // A run under a file-size limit: writes past it fail as on a full disk
  // (EFBIG instead of ENOSPC).
  int RunWithFileSizeLimit(const fs::path& out, rlim_t max_file_bytes, std::string* err) {
    rlimit saved{};
    EXPECT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = saved;
    small.rlim_cur = max_file_bytes;
    EXPECT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    const int status = Run(out, false, false, err);
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, old_handler);
    return status;
  }

  int Run(const fs::path& out, bool frames, bool force = false, std::string* err = nullptr,
          const std::atomic<int>* stop = nullptr) {
    RunCommandOptions options = QuietRunOptions(scenario_, out, frames);
    options.force = force;
    options.stop_signal = stop;
    return RunKeepingErrors(options, err);
  }

  fs::path dir_;
  fs::path scenario_ =
      fs::temp_directory_path() / ("naobox_out_scenario_" + std::to_string(::getpid()) + ".yaml");
};

TEST_F(OutputFolderTest, ANewFolderGetsTheOutputsAndAMarkerListingThem) {
  const fs::path out = dir_ / "new";
  ASSERT_EQ(Run(out, true), kExitOk);
  EXPECT_EQ(Names(out), (std::vector<std::string>{".naobox-lock", ".naobox-output", "frames",
                                                  "report.json", "timeseries.csv"}));
  const std::string marker = Read(out / ".naobox-output");
  for (const char* name : {"\nframes\n", "\nreport.json\n", "\ntimeseries.csv\n"}) {
    EXPECT_NE(marker.find(name), std::string::npos) << name << " in\n" << marker;
  }
  EXPECT_EQ(marker.find(".naobox-run-"), std::string::npos) << "the staging folder is gone:\n"
                                                            << marker;
}

TEST_F(OutputFolderTest, ALaterRunReplacesTheEarlierNaoboxOutputs) {
  const fs::path out = dir_ / "again";
  ASSERT_EQ(Run(out, true), kExitOk);
  ASSERT_TRUE(fs::exists(out / "frames/frame_000002.png"));
  ASSERT_EQ(Run(out, false), kExitOk);  // no frames this time: the old ones must not stay
  EXPECT_FALSE(fs::exists(out / "frames"));
  EXPECT_TRUE(fs::exists(out / "report.json"));
  EXPECT_EQ(Json::parse(Read(out / "report.json"))["frames"]["count"], 0);
}

TEST_F(OutputFolderTest, AnEmptyFolderIsUsed) {
  const fs::path out = dir_ / "empty";
  fs::create_directories(out);
  EXPECT_EQ(Run(out, false), kExitOk);
  EXPECT_TRUE(fs::exists(out / "report.json"));
}

TEST_F(OutputFolderTest, AFolderWithOtherFilesIsRefusedAndLeftAlone) {
  const fs::path out = dir_ / "theirs";
  fs::create_directories(out / "frames");
  std::ofstream(out / "notes.txt") << "mine";
  std::ofstream(out / "frames/frame_000001.png") << "my own picture";
  std::string err;
  EXPECT_EQ(Run(out, false, false, &err), kExitBadInput);
  EXPECT_EQ(err,
            "naobox run: error: --out: " + out.string() +
                ": holds files naobox did not write (frames, notes.txt): choose a new or empty "
                "folder, or add --force to write beside them (only naobox's own earlier "
                "outputs are then removed)\n");
  // Not a byte written: no marker, no lock.
  EXPECT_EQ(Names(out), (std::vector<std::string>{"frames", "notes.txt"}));
  EXPECT_EQ(Read(out / "frames/frame_000001.png"), "my own picture");
}

TEST_F(OutputFolderTest, ForceWritesBesideOtherFilesAndRemovesOnlyNaoboxOnes) {
  const fs::path out = dir_ / "shared";
  fs::create_directories(out / "photos");
  std::ofstream(out / "notes.txt") << "mine";
  std::ofstream(out / "photos/frame_000001.png") << "my own picture";
  ASSERT_EQ(Run(out, true, true), kExitOk);
  EXPECT_TRUE(fs::exists(out / "frames/frame_000002.png"));
  // Again with --force and no frames: naobox's frames go, the rest stays.
  ASSERT_EQ(Run(out, false, true), kExitOk);
  EXPECT_FALSE(fs::exists(out / "frames"));
  EXPECT_EQ(Read(out / "notes.txt"), "mine");
  EXPECT_EQ(Read(out / "photos/frame_000001.png"), "my own picture");
  // Without --force the folder is still someone else's.
  EXPECT_EQ(Run(out, false), kExitBadInput);
}

TEST_F(OutputFolderTest, AFileOfTheSameNameIsNeverReplacedEvenWithForce) {
  const fs::path out = dir_ / "clash";
  fs::create_directories(out);
  std::ofstream(out / "report.json") << "{\"mine\": true}";
  std::string err;
  EXPECT_EQ(Run(out, false, true, &err), kExitBadInput);
  EXPECT_NE(
      err.find("its report.json was not written by naobox, and is not replaced even with --force"),
      std::string::npos)
      << err;
  EXPECT_EQ(Read(out / "report.json"), "{\"mine\": true}");
  EXPECT_EQ(Names(out), (std::vector<std::string>{"report.json"}));
}

TEST_F(OutputFolderTest, AMarkerCannotMakeARunRemoveOtherFiles) {
  // A marker that lists a user's file, a path outside, and a frames folder
  // that is a link to someone else's pictures.
  const fs::path out = dir_ / "tampered";
  const fs::path elsewhere = dir_ / "elsewhere";
  fs::create_directories(out);
  fs::create_directories(elsewhere);
  std::ofstream(elsewhere / "frame_000001.png") << "not naobox's";
  std::ofstream(dir_ / "outside.txt") << "outside";
  std::ofstream(out / "notes.txt") << "mine";
  fs::create_directory_symlink(elsewhere, out / "frames");
  std::ofstream(out / ".naobox-output") << "notes.txt\n../outside.txt\nframes\n/etc/passwd\n";
  EXPECT_EQ(Run(out, false), kExitBadInput);
  EXPECT_EQ(Run(out, false, true), kExitBadInput);  // frames is not naobox's, even with --force
  EXPECT_EQ(Read(out / "notes.txt"), "mine");
  EXPECT_EQ(Read(dir_ / "outside.txt"), "outside");
  EXPECT_EQ(Read(elsewhere / "frame_000001.png"), "not naobox's");
}

TEST_F(OutputFolderTest, AFileWhereTheFolderShouldBeIsRefused) {
  std::ofstream(dir_ / "file") << "x";
  std::string err;
  EXPECT_EQ(Run(dir_ / "file", false, true, &err), kExitBadInput);
  EXPECT_EQ(err, "naobox run: error: --out: " + (dir_ / "file").string() + ": is not a folder\n");
}

TEST_F(OutputFolderTest, ABusyFolderIsRefused) {
  const fs::path out = dir_ / "busy";
  const OutputFolder first(out, {});  // holds the lock, as a run in progress does
  std::string err;
  EXPECT_EQ(Run(out, false, false, &err), kExitBadInput);
  EXPECT_NE(err.find(": another naobox run is writing into it"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out / "report.json"));
}

TEST_F(OutputFolderTest, TooLittleSpaceIsRefusedBeforeTheFolderIsMade) {
  const fs::path out = dir_ / "huge";
  try {
    OutputFolder folder(out, {false, std::uintmax_t{1} << 62, {}});
    FAIL() << "claimed with no space";
  } catch (const OutputFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("free, and the run needs about"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
}

// What a failed run must leave: a report saying so, and only .partial names.
void ExpectFailedRunOutputs(const fs::path& out, const std::string& error_part) {
  const Json report = Json::parse(Read(out / "report.json"));
  EXPECT_EQ(report["status"], "failed");
  EXPECT_NE(report["error"].get<std::string>().find(error_part), std::string::npos)
      << report["error"];
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(out / "frames"));
  for (const std::string& name : Names(out)) {
    EXPECT_EQ(name.find(".naobox-run-"), std::string::npos) << "staging folder left: " << name;
  }
}

TEST_F(OutputFolderTest, AnInterruptedRunLeavesNothingThatLooksComplete) {
  const fs::path out = dir_ / "interrupted";
  const std::atomic<int> stop{SIGINT};  // as if Ctrl-C came before the first step
  std::string err;
  EXPECT_EQ(Run(out, true, false, &err, &stop), kExitRunFailure);
  EXPECT_NE(err.find("interrupted by signal 2"), std::string::npos) << err;
  ExpectFailedRunOutputs(out, "interrupted by signal 2");
  EXPECT_TRUE(fs::exists(out / "timeseries.csv.partial"));
  EXPECT_TRUE(fs::is_directory(out / "frames.partial"));
}

TEST_F(OutputFolderTest, AWriteErrorStopsTheRunAtOnce) {
  std::ofstream(scenario_) << "# long enough\nname: long\nduration_s: 5\n";
  const fs::path out = dir_ / "full";
  std::string err;
  // 64 KB: the report fits, the 5000-row timeseries does not.
  const int status = RunWithFileSizeLimit(out, 64 * 1024, &err);
  EXPECT_EQ(status, kExitRunFailure) << err;
  EXPECT_NE(err.find("timeseries.csv: cannot be written (File too large)"), std::string::npos)
      << err;
  ExpectFailedRunOutputs(out, "timeseries.csv: cannot be written");
  const Json report = Json::parse(Read(out / "report.json"));
  EXPECT_LT(report["steps"].get<int>(), 5000) << "the run went on after the write failed";
}

TEST_F(OutputFolderTest, AReportThatCannotBeWrittenLeavesNothingThatLooksComplete) {
  // 0.01 s: the 11-row timeseries fits under the limit, the report does not.
  std::ofstream(scenario_) << "# tiny\nname: tiny\nduration_s: 0.01\noutput: {frames: false}\n";
  const fs::path out = dir_ / "no_report";
  std::string err;
  // Measured: the timeseries is 1008 bytes, the report 2013.
  const int status = RunWithFileSizeLimit(out, 1536, &err);
  EXPECT_EQ(status, kExitRunFailure) << err;
  EXPECT_NE(err.find("report.json: cannot be written (File too large)"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out / "report.json"));
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(out / "timeseries.csv.partial"));
  for (const std::string& name : Names(out)) {
    EXPECT_EQ(name.find(".naobox-run-"), std::string::npos) << "staging folder left: " << name;
  }
}

// A second process, the real tool: started into a folder, it holds the lock
// until it is sent SIGTERM, then ends as a failed run of that signal.
TEST_F(OutputFolderTest, TwoConcurrentRunsIntoOneFolderTheSecondIsRefused) {
  std::ofstream(scenario_) << "# long\nname: long\nduration_s: 600\noutput: {frames: false}\n";
  const fs::path out = dir_ / "concurrent";
  std::vector<std::string> args = {NAOBOX_BINARY, "run",        scenario_.string(),
                                   "--out",       out.string(), "-q"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(::posix_spawn(&pid, NAOBOX_BINARY, nullptr, nullptr, argv.data(), environ), 0);
  // Wait (bounded) until the first run holds the folder's lock.
  bool held = false;
  for (int i = 0; i < 6000 && !held; ++i) {
    const int fd = ::open((out / ".naobox-lock").c_str(), O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
      held = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
      if (!held) ::flock(fd, LOCK_UN);
      ::close(fd);
    }
    if (!held) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::string err;
  const int second = held ? Run(out, false, false, &err) : -1;
  ::kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(held) << "the first run never took the lock";
  EXPECT_EQ(second, kExitBadInput) << err;
  EXPECT_NE(err.find("another naobox run is writing into it"), std::string::npos) << err;
  // The first run was interrupted: it dies of SIGTERM, after writing a failed report.
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  ExpectFailedRunOutputs(out, "interrupted by signal 15");
}

TEST(OutputEstimate, FramesAndRowsFromTheScenario) {
  Scenario s;
  s.duration_s = 2.0;
  OutputSpec o;  // 640x480 at 30 fps
  const OutputEstimate e = EstimateOutput(s, o);
  EXPECT_EQ(e.frames, 60);
  EXPECT_EQ(e.timeseries_rows, 2001);
  // A 640x480 frame measured 48 KB: the estimate stays above it, within 3x.
  const double per_frame = static_cast<double>(e.bytes - EstimateOutput(s, {false}).bytes) / 60;
  EXPECT_GT(per_frame, 48e3);
  EXPECT_LT(per_frame, 3 * 48e3);
  o.width = o.height = 4096;
  o.fps = 240;
  s.duration_s = 600;
  EXPECT_NE(CheckOutputSize(s, o), "");
  EXPECT_EQ(CheckOutputSize(s, OutputSpec{}), "");
}

}  // namespace
}  // namespace naobox::scenarios
