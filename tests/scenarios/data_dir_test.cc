// ProjectDir(): the bundled data is found by NAOBOX_DATA_DIR first, and a
// test program, inside the build tree, finds the source folder's.
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "naobox/scenarios/scenario.h"

namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;

// Each test sets NAOBOX_DATA_DIR as it needs; the caller's value comes back after.
class DataDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* v = std::getenv("NAOBOX_DATA_DIR")) saved_ = v;
    unsetenv("NAOBOX_DATA_DIR");
  }
  void TearDown() override {
    if (saved_) {
      setenv("NAOBOX_DATA_DIR", saved_->c_str(), 1);
    } else {
      unsetenv("NAOBOX_DATA_DIR");
    }
  }

 private:
  std::optional<std::string> saved_;
};

TEST_F(DataDirTest, ProgramInTheBuildTreeFindsTheSourceFolder) {
  EXPECT_TRUE(fs::equivalent(ProjectDir(), NAOBOX_SOURCE_DIR)) << ProjectDir();
}

TEST_F(DataDirTest, EnvironmentVariableComesFirst) {
  const fs::path elsewhere = fs::temp_directory_path() / "naobox-data-elsewhere";
  setenv("NAOBOX_DATA_DIR", elsewhere.c_str(), 1);
  EXPECT_EQ(ProjectDir(), elsewhere);  // taken as it is: it need not hold the data
}

TEST_F(DataDirTest, EmptyEnvironmentVariableCountsAsUnset) {
  setenv("NAOBOX_DATA_DIR", "", 1);
  EXPECT_TRUE(fs::equivalent(ProjectDir(), NAOBOX_SOURCE_DIR)) << ProjectDir();
}

TEST_F(DataDirTest, RelativeEnvironmentVariableIsMadeAbsolute) {
  setenv("NAOBOX_DATA_DIR", "some/data", 1);
  EXPECT_EQ(ProjectDir(), (fs::current_path() / "some/data").lexically_normal());
}

}  // namespace
}  // namespace naobox::scenarios
