// --set PATH=VALUE on naobox run and validate: a field of the scenario set
// from the command line, read and checked exactly as the file's own, its
// errors placed at the option instead of a line of the file.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../label_name.h"
#include "naobox/scenarios/commands.h"
#include "naobox/scenarios/scenario.h"
#include "quiet_run.h"

namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;

// A valid scenario the cases change from the command line.
constexpr const char* kScenario = R"(# two actions, no output section
name: base
duration_s: 1.0
robots:
  distance_m: 0.3
  red: {pose: guard}
actions:
  - {at_s: 0.2, robot: red, pose: stand}
  - {at_s: 0.5, robot: blue, joints_deg: {HeadYaw: 10}}
)";

class SetOptionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A parameterised test's name holds a '/': one folder per test, so
    // that TearDown removes it all.
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ = fs::temp_directory_path() / ("naobox_set_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    file_ = dir_ / "base.yaml";
    std::ofstream(file_) << kScenario;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The scenario with `sets` applied, as `naobox run --set ...` reads it.
  Scenario Load(const std::vector<std::string>& sets) const {
    std::vector<ScenarioOverride> overrides;
    std::string error;
    EXPECT_TRUE(ToOverrides("run", sets, std::nullopt, &overrides, &error)) << error;
    return LoadScenarioWithOverrides(file_, overrides);
  }

  // `naobox <args>` with "SCENARIO" standing for the file; stderr into *err.
  int Cli(std::vector<std::string> args, std::string* err, std::string* out = nullptr) const {
    args.insert(args.begin(), "naobox");
    for (std::string& a : args) {
      if (a == "SCENARIO") a = file_.string();
    }
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    std::ostringstream o, e;
    const int status = RunCommandLine(static_cast<int>(argv.size()), argv.data(), o, e);
    *err = e.str();
    if (out) *out = o.str();
    return status;
  }

  fs::path dir_, file_;
};

TEST_F(SetOptionTest, SetsFieldsOfEveryKind) {
  const Scenario s = Load({"duration_s=2", "physics.step_s=0.0005", "robots.distance_m=0.31",
                           "robots.red.pose=stand", "actions.0.at_s=0.3", "actions[1].at_s=0.6",
                           "description=set from the command line"});
  EXPECT_EQ(s.duration_s, 2.0);
  EXPECT_EQ(s.physics.step_s, 0.0005);
  EXPECT_EQ(s.distance_m, 0.31);
  EXPECT_EQ(s.robots[0].pose, "stand");
  ASSERT_EQ(s.actions.size(), 2u);
  EXPECT_EQ(s.actions[0].at_s, 0.3);
  EXPECT_EQ(s.actions[1].at_s, 0.6);
  EXPECT_EQ(s.description, "set from the command line");
  // What is not set is the file's.
  EXPECT_EQ(s.name, "base");
  EXPECT_EQ(s.robots[1].pose, "guard");
}

TEST_F(SetOptionTest, ValuesAreYaml) {
  const Scenario s = Load({"output.frames=false", "robots.blue.joints_deg={HeadYaw: 20, HeadPitch: -5}",
                           "actions=[{at_s: 0.1, robot: blue, pose: zero}]", "servo.use_urdf_velocity_limits=no"});
  EXPECT_FALSE(s.output.frames);
  EXPECT_EQ(s.robots[1].joints_deg.at("HeadYaw"), 20.0);
  EXPECT_EQ(s.robots[1].joints_deg.at("HeadPitch"), -5.0);
  ASSERT_EQ(s.actions.size(), 1u);
  EXPECT_EQ(s.actions[0].robot, 1);
  EXPECT_EQ(s.actions[0].pose.pose, "zero");
  EXPECT_FALSE(s.servo.use_urdf_velocity_limits);
}

TEST_F(SetOptionTest, MissingMappingsAreAdded) {
  // The file has no output, servo or start_jitter section, and blue has no joints_deg.
  const Scenario s = Load({"output.camera=front", "output.fps=20", "servo.tick_s=0.01",
                           "start_jitter.distance_m=0.01", "robots.blue.joints_deg.HeadYaw=15"});
  EXPECT_EQ(s.output.camera, "front");
  EXPECT_EQ(s.output.fps, 20);
  EXPECT_EQ(s.output.width, 640);  // the rest of the added section is the defaults
  EXPECT_EQ(s.servo.tick_s, 0.01);
  ASSERT_TRUE(s.start_jitter.has_value());
  EXPECT_EQ(s.start_jitter->distance_m, 0.01);
  EXPECT_EQ(s.start_jitter->joints_deg, 0.0);
  EXPECT_EQ(s.robots[1].joints_deg.at("HeadYaw"), 15.0);
}

TEST_F(SetOptionTest, ALaterSetWinsAndSeedWinsOverSetSeed) {
  EXPECT_EQ(Load({"duration_s=2", "duration_s=4"}).duration_s, 4.0);
  EXPECT_EQ(Load({"output={fps: 10, width: 320}", "output.fps=12"}).output.width, 320);
  EXPECT_EQ(Load({"output={fps: 10, width: 320}", "output.fps=12"}).output.fps, 12);
  std::vector<ScenarioOverride> overrides;
  std::string error;
  ASSERT_TRUE(ToOverrides("run", {"seed=3"}, std::string("9"), &overrides, &error)) << error;
  EXPECT_EQ(LoadScenarioWithOverrides(file_, overrides).seed, 9);
}

TEST_F(SetOptionTest, APathSplitsAtDotsAndBrackets) {
  ScenarioOverride o;
  std::string why;
  ASSERT_TRUE(ParseOverride("actions[0].punch.limb=LArm", &o, &why)) << why;
  EXPECT_EQ(o.path, (std::vector<std::string>{"actions", "0", "punch", "limb"}));
  EXPECT_EQ(o.value, "LArm");
  EXPECT_EQ(o.option, "--set actions[0].punch.limb=LArm");
  ASSERT_TRUE(ParseOverride("actions.0.punch=x=y", &o, &why)) << why;  // the first '=' ends the path
  EXPECT_EQ(o.path, (std::vector<std::string>{"actions", "0", "punch"}));
  EXPECT_EQ(o.value, "x=y");
  ASSERT_TRUE(ParseOverride("description=", &o, &why)) << why;  // an empty value: YAML's null
  EXPECT_EQ(o.value, "");
  for (const char* bad : {"duration_s", "=1", ".a=1", "a.=1", "a..b=1", "a[=1", "a[x]=1", "a[0]b=1", "[0]=1",
                          "a]=1", "a[-1]=1"}) {
    EXPECT_FALSE(ParseOverride(bad, &o, &why)) << bad;
    EXPECT_FALSE(why.empty()) << bad;
  }
}

// Bad values: the message the same file value gets, placed at the option.
struct BadSet {
  const char* label;
  std::string set;
  const char* message;  // the whole line
};

void PrintTo(const BadSet& c, std::ostream* os) { *os << c.label; }

std::vector<BadSet> BadSets() {
  return {
      {"not a number", "physics.step_s=abc",
       "--set physics.step_s=abc: error: physics.step_s: expected a number, got 'abc'"},
      {"out of range", "physics.step_s=0.5",
       "--set physics.step_s=0.5: error: physics.step_s: must be in [0.0001, 0.01] s, got 0.5"},
      {"unknown key", "physics.stepsize=0.001",
       "--set physics.stepsize=0.001: error: physics.stepsize: unknown key (expected one of step_s, "
       "solver_iterations, impact_solver_iterations, gravity_m_s2, friction, restitution, contact_stiffness_n_m, "
       "contact_damping_n_s_m, max_link_speed_m_s, max_joint_speed_rad_s)"},
      {"misspelt limb in a list", "actions[0]={at_s: 0.2, robot: red, punch: {limb: LArmm}}",
       "--set actions[0]={at_s: 0.2, robot: red, punch: {limb: LArmm}}: error: actions[0].punch.limb: unknown "
       "limb 'LArmm' (did you mean 'LArm'?) (expected one of LArm, RArm)"},
      {"joint outside its limits", "robots.red.joints_deg={RShoulderPitch: 500}",
       "--set robots.red.joints_deg={RShoulderPitch: 500}: error: robots.red.joints_deg.RShoulderPitch: must be "
       "in [-119.502, 119.502] deg, got 500"},
      {"a mapping for a number", "duration_s={a: 1}",
       "--set duration_s={a: 1}: error: duration_s: expected a number"},
      {"empty value", "name=", "--set name=: error: name: expected a string"},
      {"YAML syntax", "robots.red=[1,",
       "--set robots.red=[1,: error: robots.red: YAML syntax: end of sequence flow not found"},
      {"through a value", "duration_s.x=1",
       "--set duration_s.x=1: error: duration_s: holds a value, not a mapping or list: duration_s.x cannot be "
       "set in it"},
      {"past the end of a list", "actions.2.at_s=0.7",
       "--set actions.2.at_s=0.7: error: actions[2]: past the end of actions, which has 2 entries (to add one, "
       "set the whole list: --set 'actions=[...]')"},
      {"a key into a list", "actions.first.at_s=0.7",
       "--set actions.first.at_s=0.7: error: actions: is a list: expected an index (0, 1, ...), got 'first'"},
      {"an added mapping that is not a scenario's", "robots.green.pose=guard",
       "--set robots.green.pose=guard: error: robots.green: unknown key (expected one of distance_m, red, blue)"},
      // Found after reading (the arena, the duration): placed at the option too.
      {"start poses that overlap", "robots.distance_m=0.3",
       "--set robots.distance_m=0.3: error: robots.distance_m: the robots overlap at the start"},
      {"step that does not divide the tick", "physics.step_s=0.003",
       "--set physics.step_s=0.003: error: physics.step_s: the servo tick (0.02 s) must be a whole number of "
       "physics steps (0.003 s)"},
  };
}

class BadSetTest : public SetOptionTest, public ::testing::WithParamInterface<BadSet> {};

TEST_P(BadSetTest, ExitsTwoWithTheFilesMessageAtTheOptionAndWritesNothing) {
  const BadSet& c = GetParam();
  // Both robots in pose zero for the overlap case: arms straight out, the fists meet.
  const std::vector<std::string> zero_poses = {"--set", "robots.red.pose=zero", "--set", "robots.blue={pose: zero}"};
  const bool overlap = std::string(c.label) == "start poses that overlap";
  for (const char* command : {"run", "validate"}) {
    std::vector<std::string> args{command, "SCENARIO"};
    if (overlap) args.insert(args.end(), zero_poses.begin(), zero_poses.end());
    args.insert(args.end(), {"--set", c.set});
    if (std::string(command) == "run") args.insert(args.end(), {"--out", (dir_ / "out").string()});
    std::string err, out;
    EXPECT_EQ(Cli(args, &err, &out), kExitBadInput) << command << " " << c.label << ": " << err;
    EXPECT_EQ(err.rfind(c.message, 0), 0u) << command << ": expected the start\n" << c.message << "\n" << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(out, "") << command;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << c.label << ": the output folder was created";
  }
}

INSTANTIATE_TEST_SUITE_P(All, BadSetTest, ::testing::ValuesIn(BadSets()), naobox::testing::LabelName());

TEST_F(SetOptionTest, AFileErrorTheSetDoesNotTouchIsStillTheFiles) {
  std::string err;
  EXPECT_EQ(Cli({"validate", "SCENARIO", "--set", "duration_s=0.4"}, &err), kExitBadInput);
  // The file's action at 0.5 s is now past the end: the file's line says so.
  EXPECT_EQ(err, file_.string() + ":9:12: error: actions[1].at_s: must be in [0, 0.4] s, got 0.5\n");
}

TEST_F(SetOptionTest, ValidateAcceptsWhatRunAccepts) {
  std::string err, out;
  EXPECT_EQ(Cli({"validate", "SCENARIO", "--set", "duration_s=2", "--set", "output.frames=false"}, &err, &out),
            kExitOk)
      << err;
  EXPECT_EQ(out, file_.string() + ": ok: 'base', 2 s, 2 actions\n");
  RunCommandOptions run = QuietRunOptions(file_, dir_ / "out", true);
  run.sets = {"duration_s=0.3", "output.frames=false", "actions=[]"};
  ASSERT_EQ(RunKeepingErrors(run, &err), kExitOk) << err;
  std::ifstream in(dir_ / "out/report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  EXPECT_EQ(report["duration_s"], 0.3);
  EXPECT_EQ(report["frames"]["count"], 0);  // output.frames=false from the option
}

TEST_F(SetOptionTest, ParsingAloneRefusesAMalformedSet) {
  // The command-line fuzzer's mode: no file is read.
  for (const char* command : {"run", "validate"}) {
    const std::string scenario = file_.string();
    const char* argv[] = {"naobox", command, scenario.c_str(), "--set", "nothing"};
    std::ostringstream o, e;
    CommandLineContext parse_only;
    parse_only.execute = false;
    EXPECT_EQ(RunCommandLine(5, argv, o, e, parse_only), kExitBadInput) << command;
    EXPECT_EQ(e.str().rfind("naobox " + std::string(command) + ": error: --set: expected PATH=VALUE", 0), 0u)
        << e.str();
  }
}

TEST_F(SetOptionTest, HelpShowsSetAndSeed) {
  for (const char* command : {"run", "validate"}) {
    std::string err, out;
    ASSERT_EQ(Cli({"help", command}, &err, &out), kExitOk) << err;
    EXPECT_NE(out.find("--set PATH=VALUE"), std::string::npos) << out;
    EXPECT_NE(out.find("--seed N"), std::string::npos) << out;
    ASSERT_NE(out.find("Examples:"), std::string::npos) << out;
    EXPECT_NE(out.substr(out.find("Examples:")).find("--set "), std::string::npos) << "no example uses --set\n" << out;
  }
}

}  // namespace
}  // namespace naobox::scenarios
