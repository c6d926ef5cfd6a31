// replay.html as naobox run writes it: on by default, off with --no-replay,
// its recorded samples and embedded report consistent with the run, and the
// same bytes from the same scenario. The page itself is tested in a browser
// (tests/replay/replay_test.mjs).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "naobox/scenarios/commands.h"
#include "quiet_run.h"
#include "replay.h"

namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;

// A blow within a short fight: step_strike's contact comes at about 1.6 s.
constexpr double kDuration_s = 2.0;

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path Out(const std::string& name) { return fs::path(::testing::TempDir()) / ("replay_output_" + name); }

RunCommandOptions ReplayRun(const fs::path& out) {
  RunCommandOptions options = QuietRunOptions(fs::path(NAOBOX_SOURCE_DIR) / "scenarios/step_strike.yaml", out, false);
  options.no_replay = false;
  options.sets = {"duration_s=" + std::to_string(kDuration_s)};
  options.force = true;
  return options;
}

nlohmann::json EmbeddedData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"naobox-replay-data\">";
  const size_t begin = html.find(open);
  const size_t end = html.find("</script>", begin);
  if (begin == std::string::npos || end == std::string::npos) return nullptr;
  return nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

TEST(ReplayOutput, RecordsTheRunAndRepeatsToTheByte) {
  if (!ReplayBundlePath()) GTEST_SKIP() << "the replay bundle is not built (replay/node_modules missing)";
  const fs::path a = Out("a"), b = Out("b");
  ASSERT_EQ(RunKeepingErrors(ReplayRun(a)), kExitOk);
  ASSERT_EQ(RunKeepingErrors(ReplayRun(b)), kExitOk);
  const std::string html = ReadAll(a / "replay.html");
  EXPECT_EQ(html, ReadAll(b / "replay.html"));

  const nlohmann::json data = EmbeddedData(html);
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["format"], "naobox-replay-1");
  // Samples at t = k / rate from 0 to the end, each within a step of its time.
  const auto& times = data["times_s"];
  ASSERT_EQ(times.size(), static_cast<size_t>(std::lround(kDuration_s * kReplayRate_hz)) + 1);
  for (size_t k = 0; k < times.size(); ++k) {
    EXPECT_NEAR(times[k].get<double>(), static_cast<double>(k) / kReplayRate_hz, 1e-3) << k;
  }
  // Seven floats (position, quaternion) per link per sample, ten per camera.
  const size_t links = data["links"].size();
  EXPECT_GT(links, 20u);
  EXPECT_EQ(data["poses"].get<std::string>().size(), (times.size() * links * 7 * 4 + 2) / 3 * 4);
  EXPECT_EQ(data["cameras"].get<std::string>().size(), (times.size() * 10 * 4 + 2) / 3 * 4);
  // The report inside is the run's report.json.
  EXPECT_EQ(data["report"], nlohmann::json::parse(ReadAll(a / "report.json")));
  ASSERT_FALSE(data["report"]["strikes"].empty());
  EXPECT_FALSE(data["report"]["strikes"][0]["t_contact_s"].is_null());
}

TEST(ReplayOutput, NoReplayWritesNone) {
  const fs::path out = Out("none");
  RunCommandOptions options = QuietRunOptions(fs::path(NAOBOX_SOURCE_DIR) / "scenarios/stand.yaml", out, false);
  options.force = true;
  options.sets = {"duration_s=0.2"};
  ASSERT_TRUE(options.no_replay);  // as the quiet runs of the other tests
  ASSERT_EQ(RunKeepingErrors(options), kExitOk);
  EXPECT_TRUE(fs::exists(out / "report.json"));
  EXPECT_FALSE(fs::exists(out / "replay.html"));
}

}  // namespace
}  // namespace naobox::scenarios
