// --video: ffmpeg missing is bad input before the run, a failed encode fails
// the run and leaves no video, an odd frame size is padded. The first two
// run with or without ffmpeg (a PATH without it, a stand-in that fails); the
// last needs the real one and skips without it.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "naobox/scenarios/commands.h"

namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;

// A fight of a few frames.
constexpr const char* kShortFight = "name: short\nduration_s: 0.1\noutput: {fps: 30, width: 32, height: 32}\n";

// PATH for the test's lifetime, restored after.
class PathFor {
 public:
  explicit PathFor(const std::string& path) : saved_(std::getenv("PATH") ? std::getenv("PATH") : "") {
    ::setenv("PATH", path.c_str(), 1);
  }
  ~PathFor() { ::setenv("PATH", saved_.c_str(), 1); }
  const std::string& saved() const { return saved_; }

 private:
  std::string saved_;
};

bool FfmpegInstalled() {
  std::stringstream dirs(std::getenv("PATH") ? std::getenv("PATH") : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (!dir.empty() && ::access((fs::path(dir) / "ffmpeg").c_str(), X_OK) == 0) return true;
  }
  return false;
}

class VideoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("naobox_video_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "bin");
    std::ofstream(dir_ / "short.yaml") << kShortFight;
    options_.scenario_path = (dir_ / "short.yaml").string();
    options_.out_dir = (dir_ / "out").string();
    options_.video = true;
    options_.quiet = true;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  RunCommandOptions options_;
};

TEST_F(VideoTest, FfmpegMissingIsBadInputBeforeTheRun) {
  const PathFor empty((dir_ / "bin").string());
  std::ostringstream out, err;
  EXPECT_EQ(RunRunCommand(options_, out, err), kExitBadInput);
  EXPECT_EQ(err.str().rfind("naobox run: error: --video: ffmpeg is not installed", 0), 0u) << err.str();
  EXPECT_FALSE(fs::exists(dir_ / "out")) << "the run started";
}

TEST_F(VideoTest, AFailedEncodeFailsTheRunAndLeavesNoVideo) {
  // An ffmpeg that writes half a file where it was told to, then fails.
  const fs::path fake = dir_ / "bin" / "ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\nfor last; do :; done\nprintf 'half' > \"$last\"\nexit 1\n";
  fs::permissions(fake, fs::perms::owner_all);
  const PathFor with_fake((dir_ / "bin").string() + ":" + (std::getenv("PATH") ? std::getenv("PATH") : ""));
  std::ostringstream out, err;
  EXPECT_EQ(RunRunCommand(options_, out, err), kExitRunFailure);
  EXPECT_NE(err.str().find("--video: ffmpeg failed (status 1); no fight.mp4"), std::string::npos) << err.str();
  EXPECT_FALSE(fs::exists(dir_ / "out" / "fight.mp4"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "report.json"));  // the fight itself ran
  EXPECT_TRUE(fs::exists(dir_ / "out" / "frames" / "frame_000001.png"));
  for (const auto& e : fs::directory_iterator(dir_ / "out")) {
    EXPECT_EQ(e.path().filename().string().find("fight"), std::string::npos) << e.path() << " was left";
  }
}

TEST_F(VideoTest, AnOddFrameSizeIsPadded) {
  if (!FfmpegInstalled()) GTEST_SKIP() << "ffmpeg is not installed (apt-get install ffmpeg)";
  options_.size = "33x25";
  std::ostringstream out, err;
  EXPECT_EQ(RunRunCommand(options_, out, err), kExitOk) << err.str();
  std::error_code ec;
  EXPECT_GT(fs::file_size(dir_ / "out" / "fight.mp4", ec), 0u) << ec.message();
}

}  // namespace
}  // namespace naobox::scenarios
