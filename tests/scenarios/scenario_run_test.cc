// The bundled scenarios are the fixtures: each validates and runs headless;
// the outputs follow the report contract; runs are bit-identical.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "naobox/robots/poses.h"
#include "naobox/scenarios/commands.h"
#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"
#include "quiet_run.h"

namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Every bundled strike's push, from its blow to its limb leaving the
// opponent: at most this (measured: 23 ms).
constexpr double kLongestPush_s = 0.1;
// A back-driven joint's speed over its own limit (measured: 1.0 but for the
// named exception).
constexpr double kBackdrivenRatio = 1.5;

std::vector<fs::path> BundledScenarios() {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(NAOBOX_SOURCE_DIR) / "scenarios")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class ScenarioRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("naobox_run_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int Run(const fs::path& scenario, const fs::path& out, bool frames, std::string* err = nullptr) {
    return RunKeepingErrors(QuietRunOptions(scenario, out, frames), err);
  }
  fs::path dir_;
};

TEST_F(ScenarioRunTest, EveryBundledScenarioValidates) {
  const auto files = BundledScenarios();
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) {
    std::ostringstream o, e;
    EXPECT_EQ(RunValidateCommand({{f.string()}, true}, o, e), kExitOk) << f << "\n" << e.str();
    // Each documents itself in one line at its top.
    EXPECT_EQ(Read(f).rfind("# ", 0), 0u) << f << " has no one-line description at its top";
  }
}

TEST_F(ScenarioRunTest, OneUrdfIsParsedOnceAndSharedByBothRobotsAndTheArena) {
  const Scenario scenario = LoadScenario(fs::path(NAOBOX_SOURCE_DIR) / "scenarios" / "default.yaml");
  ASSERT_NE(scenario.robots[0].model, nullptr);
  EXPECT_EQ(scenario.robots[0].model, scenario.robots[1].model);
  const Simulation simulation(scenario);
  EXPECT_EQ(&simulation.arena().model(0), scenario.robots[0].model.get());
  EXPECT_EQ(&simulation.arena().model(1), scenario.robots[0].model.get());
}

TEST_F(ScenarioRunTest, JointOffsetsAreAddedToThePose) {
  const fs::path file = dir_ / "offsets.yaml";
  std::ofstream(file) << "name: offsets\nduration_s: 0.5\nrobots:\n"
                         "  red: {pose: guard, joints_offset_deg: {RShoulderPitch: -10, LKneePitch: 5}}\n"
                         "actions:\n  - {at_s: 0.1, robot: blue, pose: guard, joints_offset_deg: {HeadPitch: 10}}\n";
  Simulation simulation(LoadScenario(file));
  const robots::RobotModel& model = simulation.arena().model(0);
  Eigen::VectorXd guard;
  ASSERT_TRUE(robots::NamedPose(model, "guard", &guard));
  const double deg = std::numbers::pi / 180.0;
  const Eigen::VectorXd& q = simulation.arena().state(0).q;
  EXPECT_NEAR(q[model.FindDof("RShoulderPitch")], guard[model.FindDof("RShoulderPitch")] - 10 * deg, 1e-12);
  EXPECT_NEAR(q[model.FindDof("LKneePitch")], guard[model.FindDof("LKneePitch")] + 5 * deg, 1e-12);
  EXPECT_NEAR(q[model.FindDof("LHipPitch")], guard[model.FindDof("LHipPitch")], 1e-12);  // the rest is the pose
  ASSERT_TRUE(simulation.RunToEnd().ok);
  const int head = model.FindDof("HeadPitch");
  EXPECT_NEAR(simulation.arena().state(1).q[head], guard[head] + 10 * deg, 1 * deg);  // reached, within the servo's lag
}

TEST_F(ScenarioRunTest, EveryBundledScenarioRunsHeadlessWithItsFrames) {
  for (const auto& f : BundledScenarios()) {
    // A bout runs for minutes and ends when it is decided: fight_test.cc runs it shortened.
    if (LoadScenario(f).fight) continue;
    const fs::path out = dir_ / f.stem();
    RunCommandOptions o;
    o.scenario_path = f.string();
    o.out_dir = out.string();
    o.size = "160x120";  // small frames: the count and the files are what is checked here
    o.quiet = true;
    std::ostringstream so, se;
    ASSERT_EQ(RunRunCommand(o, so, se), kExitOk) << f << "\n" << se.str();
    const Json report = Json::parse(Read(out / "report.json"));
    EXPECT_EQ(report["status"], "ok") << f;
    const Scenario scenario = LoadScenario(f);
    const int frames = static_cast<int>(std::floor(scenario.duration_s * scenario.output.fps + 1e-9));
    EXPECT_EQ(report["frames"]["count"], frames) << f;
    EXPECT_TRUE(fs::exists(out / "frames" / ("frame_" + std::string(6 - std::to_string(frames).size(), '0') +
                                             std::to_string(frames) + ".png")))
        << f;
    // A shove may be meant to fell a robot (knockdown.yaml); a fall then
    // back-drives its joints past their limits, which is the fall's doing.
    const bool shoved = std::any_of(scenario.actions.begin(), scenario.actions.end(),
                                    [](const Action& a) { return a.kind == Action::Kind::kPush; });
    if (shoved) continue;
    EXPECT_TRUE(report["servo"]["within_limit"].get<bool>()) << f << ": " << report["servo"].dump();
    for (const char* robot : {"red", "blue"}) {
      EXPECT_FALSE(report["robots"][robot]["fell"].get<bool>()) << f << " " << robot;
    }
    // A strike ends: its limb is back within kLongestPush_s of landing.
    for (const Json& strike : report["strikes"]) {
      EXPECT_LE(strike["push_duration_s"].get<double>(), kLongestPush_s) << f << ": " << strike.dump();
    }
    // Back-driven joints stay within 1.5 times their own limits, but for the
    // one named exception (docs/measurements.md): step-and-strike's own wrist.
    const Json& servo = report["servo"];
    if (servo["max_backdriven_ratio_joint"] != "red/RWristYaw") {
      EXPECT_LE(servo["max_backdriven_ratio"].get<double>(), kBackdrivenRatio) << f << ": " << servo.dump();
    }
  }
}

// FNV-1a, 64 bits: a fingerprint of a report's bytes.
std::uint64_t Fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

// The default fight's report, pinned to the byte (Box2D's determinism test):
// any change to the physics, the planners or the measurements changes it.
// Another compiler, libm or Bullet build may too. When the change is meant,
// put the printed value here and say why in the commit.
// 0x464afc0e075bafb1: each strike's punch_kind added (without those two
// lines the report hashes to the previous pin, 0x28f7e29f3394ea8b).
constexpr std::uint64_t kDefaultFightReportHash = 0x464afc0e075bafb1ull;

TEST_F(ScenarioRunTest, DefaultFightReportHashIsPinned) {
  ASSERT_EQ(Run(fs::path(NAOBOX_SOURCE_DIR) / "scenarios/default.yaml", dir_ / "default", false), kExitOk);
  const std::uint64_t hash = Fnv1a(Read(dir_ / "default/report.json"));
  char printed[32];
  std::snprintf(printed, sizeof printed, "0x%016llxull", static_cast<unsigned long long>(hash));
  EXPECT_EQ(hash, kDefaultFightReportHash) << "the default fight's report.json now hashes to " << printed;
}

TEST_F(ScenarioRunTest, StandRunTwiceGivesByteIdenticalReports) {
  const fs::path stand = fs::path(NAOBOX_SOURCE_DIR) / "scenarios/stand.yaml";
  ASSERT_EQ(Run(stand, dir_ / "a", false), kExitOk);
  ASSERT_EQ(Run(stand, dir_ / "b", false), kExitOk);
  EXPECT_EQ(Read(dir_ / "a/report.json"), Read(dir_ / "b/report.json"));
  EXPECT_EQ(Read(dir_ / "a/timeseries.csv"), Read(dir_ / "b/timeseries.csv"));
  const Json report = Json::parse(Read(dir_ / "a/report.json"));
  // Standing after 10 s, joint speeds within 1.02 x their limits.
  EXPECT_EQ(report["steps"], 10000);
  EXPECT_LE(report["servo"]["max_speed_ratio"].get<double>(), 1.02);
  for (const char* robot : {"red", "blue"}) {
    const Json& r = report["robots"][robot];
    EXPECT_FALSE(r["fell"].get<bool>());
    EXPECT_GT(r["min_torso_height_m"].get<double>(), r["start_torso_height_m"].get<double>() - 0.01);
  }
}

TEST_F(ScenarioRunTest, OutputsFollowTheContract) {
  const fs::path file = dir_ / "short.yaml";
  std::ofstream(file) << "# short\nname: short\nduration_s: 0.5\n"
                         "actions:\n  - {at_s: 0.1, robot: red, joints_deg: {RShoulderPitch: 30}}\n"
                         "output: {fps: 20, width: 160, height: 120}\n";
  ASSERT_EQ(Run(file, dir_ / "out", true), kExitOk);
  const Json report = Json::parse(Read(dir_ / "out/report.json"));
  for (const char* key : {"scenario", "status", "duration_s", "steps", "robots", "servo", "strikes", "hits", "frames"}) {
    EXPECT_TRUE(report.contains(key)) << key;
  }
  for (const char* key : {"limit_rad_s", "max_joint_speed_rad_s", "max_joint", "max_backdriven_rad_s"}) {
    EXPECT_TRUE(report["servo"].contains(key)) << key;
  }
  for (const char* key : {"fell", "min_torso_height_m"}) EXPECT_TRUE(report["robots"]["red"].contains(key)) << key;
  // duration x fps frames, numbered from 1.
  EXPECT_EQ(report["frames"]["count"], 10);
  EXPECT_EQ(report["frames"]["dir"], "frames");
  EXPECT_TRUE(fs::exists(dir_ / "out/frames/frame_000001.png"));
  EXPECT_TRUE(fs::exists(dir_ / "out/frames/frame_000010.png"));
  EXPECT_FALSE(fs::exists(dir_ / "out/frames/frame_000011.png"));
  // One timeseries row per physics step, plus the header.
  const std::string csv = Read(dir_ / "out/timeseries.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 501);
  EXPECT_EQ(csv.rfind("t_s,red_torso_height_m,", 0), 0u);
  // The commanded joint moved to 30 degrees.
  EXPECT_EQ(report["robots"]["red"]["servo"]["max_joint"], "RShoulderPitch");
}

// Splits one CSV line at its commas.
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

TEST_F(ScenarioRunTest, FullTimeseriesHoldsJointsMomentumPressureAndContactForce) {
  const fs::path file = dir_ / "full.yaml";
  std::ofstream(file) << "name: full\nduration_s: 0.3\n"
                         "actions:\n  - {at_s: 0.0, robot: red, joints_deg: {RShoulderPitch: 30}}\n"
                         "output: {frames: false, timeseries: full}\n";
  ASSERT_EQ(Run(file, dir_ / "out", false), kExitOk);
  std::ifstream csv(dir_ / "out/timeseries.csv");
  std::string header, last, line;
  std::getline(csv, header);
  int rows = 0;
  while (std::getline(csv, line)) {
    last = line;
    ++rows;
  }
  EXPECT_EQ(rows, 300);
  const std::vector<std::string> names = Fields(header), values = Fields(last);
  ASSERT_EQ(names.size(), values.size());
  auto value = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return it == names.end() ? NAN : std::stod(values[static_cast<size_t>(it - names.begin())]);
  };
  // The commanded shoulder has reached its goal and rests.
  EXPECT_NEAR(value("red_RShoulderPitch_q_rad"), 30.0 * M_PI / 180.0, 0.01);
  EXPECT_LT(std::abs(value("red_RShoulderPitch_qdot_rad_s")), 0.05);
  EXPECT_LT(std::abs(value("red_RShoulderPitch_qdot_command_rad_s")), 0.05);
  // Standing still: almost no momentum, the centre of pressure between the
  // feet (red's soles at x = 0, y = +-0.05 m; blue's 0.32 m ahead).
  EXPECT_LT(std::abs(value("red_momentum_x_kg_m_s")), 0.05);
  EXPECT_LT(std::abs(value("red_cop_y_m")), 0.03);
  EXPECT_NEAR(value("red_cop_x_m"), 0.02, 0.03);
  EXPECT_NEAR(value("blue_cop_x_m"), 0.32 - 0.02, 0.03);
  // Apart, the robots exert no force on each other.
  EXPECT_EQ(value("blue_contact_force_x_n"), 0.0);
}

TEST_F(ScenarioRunTest, BlowUpIsARunFailureWithAFailedReport) {
  const fs::path file = dir_ / "blowup.yaml";
  // A speed bound no robot can meet: the check fires on the first step.
  std::ofstream(file) << "# blow-up\nname: blowup\nduration_s: 0.5\nphysics: {max_link_speed_m_s: 1e-6}\n";
  std::string err;
  EXPECT_EQ(Run(file, dir_ / "out", false, &err), kExitRunFailure);
  EXPECT_NE(err.find("physics blow-up at t = 0.0010 s"), std::string::npos) << err;
  const Json report = Json::parse(Read(dir_ / "out/report.json"));
  EXPECT_EQ(report["status"], "failed");
  EXPECT_NE(report["error"].get<std::string>().find("link"), std::string::npos);
  // The timeseries up to the failure is kept under a name that does not look complete.
  EXPECT_FALSE(fs::exists(dir_ / "out/timeseries.csv"));
  const std::string csv = Read(dir_ / "out/timeseries.csv.partial");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1);  // the header: the first step failed
}

TEST_F(ScenarioRunTest, AContactBelongsToTheStrikeThatMadeIt) {
  // The first punch is cut off by a pose action before it flies; the second
  // one lands on the guard. The contact is the second's.
  const fs::path file = dir_ / "two.yaml";
  std::ofstream(file) << "# two punches\nname: two\nduration_s: 2.5\nrobots: {distance_m: 0.29}\nactions:\n"
                         "  - {at_s: 0.3, robot: blue, punch: {limb: LArm, target: head, planner: straight, timing: bezier}}\n"
                         "  - {at_s: 0.34, robot: blue, pose: guard}\n"
                         "  - {at_s: 1.2, robot: blue, punch: {limb: LArm, target: head, planner: straight, timing: bezier}}\n"
                         "output: {frames: false}\n";
  ASSERT_EQ(Run(file, dir_ / "out", false), kExitOk);
  const Json report = Json::parse(Read(dir_ / "out/report.json"));
  ASSERT_EQ(report["strikes"].size(), 2u);
  EXPECT_TRUE(report["strikes"][0]["struck_link"].is_null()) << report["strikes"][0].dump();
  EXPECT_EQ(report["strikes"][1]["struck_link"], "r_hand");
  EXPECT_GT(report["strikes"][1]["t_contact_s"].get<double>(), 1.2);
}

}  // namespace
}  // namespace naobox::scenarios
