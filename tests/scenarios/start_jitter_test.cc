// Randomised starts: start_jitter draws the start distance and every joint
// of both start poses from the seed (the scenario's, or --seed): the same
// seed gives the same bytes, another seed another start within the ranges,
// and a scenario without start_jitter is as it was, whatever its seed.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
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

constexpr double kDistance_m = 0.3;
constexpr double kDistanceJitter_m = 0.02;
constexpr double kJointsJitter_deg = 1.5;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class StartJitterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("naobox_jitter_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A short fight, with `extra` (YAML lines) added.
  fs::path Write(const std::string& name, const std::string& extra) const {
    const fs::path file = dir_ / (name + ".yaml");
    std::ofstream(file) << "name: " << name << "\nduration_s: 0.3\nrobots: {distance_m: " << kDistance_m
                        << "}\nactions:\n  - {at_s: 0.1, robot: red, joints_deg: {RShoulderPitch: 30}}\n"
                        << "output: {frames: false}\n"
                        << extra;
    return file;
  }
  std::string Jitter() const {
    std::ostringstream os;
    os << "start_jitter: {distance_m: " << kDistanceJitter_m << ", joints_deg: " << kJointsJitter_deg << "}\n";
    return os.str();
  }

  // `naobox run FILE --seed SEED` (no --seed when empty): report.json's text.
  std::string Run(const fs::path& file, const std::string& seed, const std::string& out) const {
    RunCommandOptions options = QuietRunOptions(file, dir_ / out, false);
    if (!seed.empty()) options.seed = seed;
    std::string err;
    EXPECT_EQ(RunKeepingErrors(options, &err), kExitOk) << err;
    return Read(dir_ / out / "report.json");
  }

  fs::path dir_;
};

TEST_F(StartJitterTest, TheSameSeedGivesByteIdenticalReports) {
  const fs::path file = Write("same", Jitter());
  const std::string a = Run(file, "7", "a"), b = Run(file, "7", "b");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_EQ(Read(dir_ / "a/timeseries.csv"), Read(dir_ / "b/timeseries.csv"));
  EXPECT_EQ(Json::parse(a)["seed"], 7);
}

// --seed is decimal: leading zeros change nothing (as YAML, 010 would be octal 8).
TEST_F(StartJitterTest, ASeedWithLeadingZerosIsTheSameSeed) {
  const fs::path file = Write("zeros", Jitter());
  const std::string padded = Run(file, "010", "padded"), plain = Run(file, "10", "plain");
  EXPECT_EQ(Json::parse(padded)["seed"], 10);
  EXPECT_EQ(padded, plain);
}

TEST_F(StartJitterTest, DifferentSeedsDrawDifferentStartsWithinTheRanges) {
  const fs::path file = Write("seeds", Jitter());
  std::set<double> distances;
  for (int seed = 1; seed <= 6; ++seed) {
    const std::string name = std::to_string(seed);  // the seed, and its run's folder
    const Json report = Json::parse(Run(file, name, name));
    const Json& jitter = report["start_jitter"];
    ASSERT_TRUE(jitter.is_object()) << report.dump();
    EXPECT_EQ(jitter["distance_m"], kDistanceJitter_m);
    EXPECT_EQ(jitter["joints_deg"], kJointsJitter_deg);
    const double offset = jitter["distance_offset_m"].get<double>();
    EXPECT_LE(std::abs(offset), kDistanceJitter_m) << seed;
    // The report's start distance is the one drawn.
    EXPECT_EQ(report["distance_m"].get<double>(), kDistance_m + offset) << seed;
    distances.insert(report["distance_m"].get<double>());
    for (const char* robot : {"red", "blue"}) {
      const Json& joints = jitter["joint_offsets_deg"][robot];
      EXPECT_GE(joints.size(), 20u) << robot;  // every joint with its own motor
      EXPECT_FALSE(joints.contains("RHipYawPitch")) << "it follows LHipYawPitch";
      for (const auto& [joint, deg] : joints.items()) {
        EXPECT_LE(std::abs(deg.get<double>()), kJointsJitter_deg) << seed << " " << robot << " " << joint;
      }
    }
  }
  EXPECT_EQ(distances.size(), 6u) << "six seeds, six start distances";
}

TEST_F(StartJitterTest, TheArenaStartsWhereTheDrawsSay) {
  const fs::path file = Write("arena", Jitter());
  ScenarioOverride seed{"--seed 3", {"seed"}, "3"};
  const Simulation simulation(LoadScenarioWithOverrides(file, {seed}));
  const Json report = Json::parse(simulation.ReportJson());
  EXPECT_EQ(simulation.arena().def().distance_m, report["distance_m"].get<double>());
  const robots::RobotModel& model = simulation.arena().model(0);
  Eigen::VectorXd guard;
  ASSERT_TRUE(robots::NamedPose(model, "guard", &guard));
  const double deg = std::numbers::pi / 180.0;
  int moved = 0;
  for (const auto& [joint, offset] : report["start_jitter"]["joint_offsets_deg"]["red"].items()) {
    const int d = model.FindDof(joint);
    const robots::Joint& j = model.dof_joint(d);
    const double expected = std::clamp(guard[d] + offset.get<double>() * deg, j.lower_rad, j.upper_rad);
    EXPECT_NEAR(simulation.arena().state(0).q[d], expected, 1e-9) << joint;
    moved += std::abs(expected - guard[d]) > 1e-6 ? 1 : 0;
  }
  EXPECT_GT(moved, 10);
}

TEST_F(StartJitterTest, SeedOnTheCommandLineOverridesTheScenarios) {
  const std::string five = Run(Write("seeded", Jitter() + "seed: 5\n"), "", "file");
  const std::string overridden = Run(Write("seeded", Jitter() + "seed: 3\n"), "5", "option");
  EXPECT_EQ(five, overridden);
  EXPECT_NE(five, Run(Write("seeded", Jitter() + "seed: 3\n"), "", "three"));
}

TEST_F(StartJitterTest, TheDistanceDrawnDoesNotDependOnTheJointsRange) {
  const Json a = Json::parse(Run(Write("a", "start_jitter: {distance_m: 0.01}\n"), "11", "a"));
  const Json b = Json::parse(Run(Write("b", "start_jitter: {distance_m: 0.01, joints_deg: 5}\n"), "11", "b"));
  EXPECT_EQ(a["start_jitter"]["distance_offset_m"], b["start_jitter"]["distance_offset_m"]);
  for (const auto& [joint, deg] : a["start_jitter"]["joint_offsets_deg"]["red"].items()) {
    EXPECT_EQ(deg.get<double>(), 0.0) << joint;
  }
}

TEST_F(StartJitterTest, WithoutJitterTheSeedChangesNothingButItself) {
  const fs::path file = Write("plain", "");
  const std::string one = Run(file, "1", "one"), two = Run(file, "2", "two");
  const Json a = Json::parse(one), b = Json::parse(two);
  EXPECT_FALSE(a.contains("start_jitter"));
  EXPECT_EQ(a["distance_m"], kDistance_m);
  EXPECT_EQ(b["seed"], 2);
  Json b_as_one = b;
  b_as_one["seed"] = 1;
  EXPECT_EQ(a, b_as_one);
}

TEST_F(StartJitterTest, AStartThatOverlapsSaysWhatWasDrawn) {
  // Arms straight out at 0.3 m: the fists overlap whatever is drawn.
  const fs::path file = Write("overlap", "start_jitter: {distance_m: 0.01}\nseed: 4\n");
  std::string err;
  RunCommandOptions options = QuietRunOptions(file, dir_ / "out", false);
  options.sets = {"robots.red.pose=zero", "robots.blue.pose=zero"};
  EXPECT_EQ(RunKeepingErrors(options, &err), kExitBadInput);
  EXPECT_NE(err.find("error: robots.distance_m: the robots overlap at the start"), std::string::npos) << err;
  EXPECT_NE(err.find("(start_jitter from seed 4 drew a start distance of "), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
}  // namespace naobox::scenarios
