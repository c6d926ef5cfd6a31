// `naobox plot RUN_DIR` on bad input: a missing folder, a file, a folder that
// is not a run's, a malformed report are exit 2 and write nothing; MakePlots
// without its script fails and says where it looked. The plots themselves
// are tested with a real run in python/tests/test_plot.py.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "naobox/scenarios/commands.h"
#include "plots.h"

namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;

class PlotCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("naobox_plot_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // `naobox plot <run_dir>` through the whole command line.
  int Plot(const fs::path& run_dir) {
    const std::string arg = run_dir.string();
    const std::vector<const char*> argv = {"naobox", "plot", arg.c_str()};
    out_.str("");
    err_.str("");
    return RunCommandLine(static_cast<int>(argv.size()), argv.data(), out_, err_);
  }

  fs::path dir_;
  std::ostringstream out_, err_;
};

TEST_F(PlotCommandTest, AMissingFolderIsBadInput) {
  EXPECT_EQ(Plot(dir_ / "nowhere"), kExitBadInput);
  EXPECT_EQ(err_.str(), "naobox plot: error: " + (dir_ / "nowhere").string() + ": not found\n");
  EXPECT_EQ(out_.str(), "");
  EXPECT_FALSE(fs::exists(dir_ / "nowhere"));
}

TEST_F(PlotCommandTest, AFileIsBadInput) {
  std::ofstream(dir_ / "report.json") << "{}";
  EXPECT_EQ(Plot(dir_ / "report.json"), kExitBadInput);
  EXPECT_NE(err_.str().find("is not a folder"), std::string::npos) << err_.str();
}

TEST_F(PlotCommandTest, AFolderWithoutAReportIsBadInputAndGetsNothing) {
  EXPECT_EQ(Plot(dir_), kExitBadInput);
  EXPECT_NE(err_.str().find("holds no report.json"), std::string::npos) << err_.str();
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(PlotCommandTest, AMalformedReportIsBadInput) {
  std::ofstream(dir_ / "report.json") << "{\"scenario\": ";
  // A naobox run's folder, with plots from before: a failed plot leaves them.
  fs::create_directory(dir_ / "plots");
  std::ofstream(dir_ / "plots" / "fight.png") << "earlier";
  std::ofstream(dir_ / ".naobox-output") << "report.json\nplots\n";
  EXPECT_EQ(Plot(dir_), kExitBadInput);
  EXPECT_TRUE(fs::exists(dir_ / "plots" / "fight.png"));
  // plot.py names the file; with no python3 at all the plots are skipped, also exit 2.
  const std::string err = err_.str();
  EXPECT_TRUE(err.find((dir_ / "report.json").string() + ":1:") != std::string::npos ||
              err.find("no python3 with matplotlib") != std::string::npos)
      << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
}

// As a run's output folder: one naobox did not write is refused, as `naobox run --out` refuses it.
TEST_F(PlotCommandTest, AFolderNaoboxDidNotWriteIsRefused) {
  std::ofstream(dir_ / "report.json") << "{}";
  EXPECT_EQ(Plot(dir_), kExitBadInput);
  EXPECT_NE(err_.str().find("holds files naobox did not write (report.json)"), std::string::npos) << err_.str();
  EXPECT_FALSE(fs::exists(dir_ / "plots"));
}

TEST_F(PlotCommandTest, WithoutItsScriptMakePlotsFailsAndSaysWhere) {
  std::optional<std::string> saved;
  if (const char* v = std::getenv("NAOBOX_DATA_DIR")) saved = v;
  ::setenv("NAOBOX_DATA_DIR", dir_.c_str(), 1);
  const PlotOutcome outcome = MakePlots(dir_, dir_);
  if (saved) {
    ::setenv("NAOBOX_DATA_DIR", saved->c_str(), 1);
  } else {
    ::unsetenv("NAOBOX_DATA_DIR");
  }
  EXPECT_EQ(outcome.status, PlotOutcome::Status::kFailed);
  EXPECT_NE(outcome.message.find((dir_ / "python" / "naobox" / "plot.py").string() + " not found"),
            std::string::npos)
      << outcome.message;
}

}  // namespace
}  // namespace naobox::scenarios
