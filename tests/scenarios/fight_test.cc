// Fight mode: scenarios/fight.yaml's two autonomous boxers, shortened to
// one round, decide for themselves (both act, differently per seed), the
// same seed gives the same report to the byte, and the referee decides.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "naobox/scenarios/commands.h"
#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

using Json = nlohmann::json;

const std::string kFight = std::string(NAOBOX_SOURCE_DIR) + "/scenarios/fight.yaml";
// One round this long: both styles have thrown by then (measured: 6-8
// punches by red, 1-4 by blue, seeds 1-2).
constexpr const char* kRoundS = "8";

std::string RunFight(long long seed) {
  std::vector<ScenarioOverride> overrides{{"--set fight.rounds=1", {"fight", "rounds"}, "1"},
                                          {"--set fight.round_s", {"fight", "round_s"}, kRoundS},
                                          {"--seed", {"seed"}, std::to_string(seed)}};
  Simulation sim(LoadScenarioWithOverrides(kFight, overrides));
  EXPECT_TRUE(sim.RunToEnd().ok);
  return sim.ReportJson();
}

TEST(Fight, BothBoxersActAndTheRefereeDecides) {
  const Json report = Json::parse(RunFight(1));
  const Json& fight = report["fight"];
  EXPECT_EQ(fight["red"]["style"], "swarmer");
  EXPECT_EQ(fight["blue"]["style"], "counterpuncher");
  EXPECT_GT(fight["red"]["punches"].get<int>(), 0) << fight.dump();
  EXPECT_GT(fight["blue"]["punches"].get<int>() + fight["blue"]["blocks"].get<int>(), 0) << fight.dump();
  // Every strike was chosen by a boxer (the file has no actions), both robots struck.
  int by[2] = {0, 0};
  for (const Json& s : report["strikes"]) ++by[s["robot"] == "red" ? 0 : 1];
  EXPECT_GT(by[0], 0);
  EXPECT_GT(by[1], 0);
  const Json& result = report["match"]["result"];
  EXPECT_TRUE(result["over"].get<bool>());
  EXPECT_NE(result["method"], "none");
  EXPECT_LE(result["end_s"].get<double>(), std::stod(kRoundS) + 1e-9);
  // The score is the referee's calls: each robot's clean hits are its clean hit events.
  int clean[2] = {0, 0};
  for (const Json& e : report["match"]["events"]) {
    if (e["kind"] == "hit" && e["call"] == "clean") ++clean[e["striker"] == "red" ? 0 : 1];
  }
  EXPECT_EQ(result["clean_hits"][0].get<int>(), clean[0]);
  EXPECT_EQ(result["clean_hits"][1].get<int>(), clean[1]);
  EXPECT_GT(clean[0] + clean[1], 0);
  EXPECT_EQ(report["status"], "ok");
  EXPECT_LE(report["simulated_s"].get<double>(), std::stod(kRoundS) + 1e-9);  // the run ends with the bout
  EXPECT_LE(report["servo"]["max_speed_ratio"].get<double>(), 1.02);
}

TEST(Fight, TheSameSeedGivesTheSameReportAndAnotherSeedAnotherFight) {
  const std::string a = RunFight(3);
  EXPECT_EQ(a, RunFight(3));
  EXPECT_NE(a, RunFight(4));
}

// A snapshot in mid-bout, restored, repeats the rest of the bout: the
// referee's count and the boxers' generators come back with the arena.
TEST(Fight, ARestoredSnapshotRepeatsTheBout) {
  Simulation sim(LoadScenarioWithOverrides(kFight, {{"--set fight.rounds=1", {"fight", "rounds"}, "1"},
                                                    {"--set fight.round_s", {"fight", "round_s"}, "5"}}));
  while (sim.arena().time_s() < 2.0) ASSERT_TRUE(sim.Step().ok);
  const SimulationState mid = sim.Snapshot();
  ASSERT_TRUE(sim.RunToEnd().ok);
  const std::string first = sim.ReportJson();
  const std::uint64_t end_hash = sim.Snapshot().Hash();
  sim.Restore(mid);
  ASSERT_TRUE(sim.RunToEnd().ok);
  EXPECT_EQ(sim.ReportJson(), first);
  EXPECT_EQ(sim.Snapshot().Hash(), end_hash);
  EXPECT_NE(mid.Hash(), end_hash);
}

TEST(Fight, AScriptedRobotFollowsItsActionsAgainstABoxer) {
  const std::string yaml =
      "name: half_scripted\n"
      "robots: {distance_m: 0.29, red: {pose: guard}, blue: {pose: guard}}\n"
      "fight: {rounds: 1, round_s: 3, red: swarmer}\n"
      "actions:\n"
      "  - {at_s: 0.5, robot: blue, punch: {limb: RArm, target: torso, planner: potential_field}}\n";
  Simulation sim(ParseScenario(yaml, std::string(NAOBOX_SOURCE_DIR) + "/scenarios/half_scripted.yaml"));
  ASSERT_TRUE(sim.RunToEnd().ok);
  const Json report = Json::parse(sim.ReportJson());
  EXPECT_EQ(report["fight"]["blue"], "scripted");
  EXPECT_EQ(report["fight"]["red"]["style"], "swarmer");
  bool blue_struck = false;
  for (const Json& st : report["strikes"]) blue_struck = blue_struck || (st["robot"] == "blue" && st["at_s"] == 0.5);
  EXPECT_TRUE(blue_struck);
}

// A swarmer just out of reach (0.31 m, keeping at most 0.30) against a
// scripted robot in guard: its first decision is a step in, and with
// step_strike_share 1 that step carries a punch, executed as a scripted
// step_strike is (the fist lands in the weight transfer); with 0 it is a
// plain step.
Json StepInReport(const std::string& share) {
  const std::string yaml =
      "name: step_in\n"
      "robots: {distance_m: 0.31, red: {pose: guard}, blue: {pose: guard}}\n"
      "fight: {rounds: 1, round_s: 3, red: {style: swarmer, keep_max_m: 0.30, step_strike_share: " + share + "}}\n";
  Simulation sim(ParseScenario(yaml, std::string(NAOBOX_SOURCE_DIR) + "/scenarios/step_in.yaml"));
  EXPECT_TRUE(sim.RunToEnd().ok);
  return Json::parse(sim.ReportJson());
}

TEST(Fight, ABoxerJustOutOfReachStepsInWithAStrike) {
  const Json report = StepInReport("1");
  const Json& red = report["fight"]["red"];
  EXPECT_EQ(red["step_strikes"], 1) << red.dump();
  EXPECT_EQ(red["steps_in"], 0) << red.dump();
  std::vector<Json> step_strikes;
  for (const Json& s : report["strikes"]) {
    if (s["kind"] == "step_strike") step_strikes.push_back(s);
  }
  ASSERT_EQ(step_strikes.size(), 1u) << report["strikes"].dump();
  const Json& s = step_strikes[0];
  EXPECT_EQ(s["robot"], "red");
  EXPECT_EQ(s["at_s"].get<double>(), 0.0);
  EXPECT_TRUE(s["planned"].get<bool>()) << s.dump();
  EXPECT_EQ(s["plan_status"], "reached_target");
  // It reached blue, in the weight transfer: the shift (0.6 s) and the
  // swing (0.5 s) come first, the transfer takes 0.6 s.
  ASSERT_FALSE(s["t_contact_s"].is_null()) << s.dump();
  EXPECT_GE(s["t_contact_s"].get<double>(), 1.1) << s.dump();
  EXPECT_LE(s["t_contact_s"].get<double>(), 1.8) << s.dump();
  EXPECT_GT(s["impact_impulse_kg_m_s"].get<double>(), 0.05) << s.dump();
  // And the striker stays up.
  EXPECT_EQ(report["match"]["result"]["knockdowns"][0], 0);
}

// The two styles 0.6 m apart, both walking: each first walks half the way
// to its band's middle (the swarmer's 0.25-0.30 m: 0.1625 m; the
// counterpuncher's 0.27-0.36 m: 0.1425 m), each place within 1 cm of its
// plan; they meet 0.26 m apart, and the swarmer throws within
// 6 s (measured: 3.5 s), when boxers that step 4 cm every 3 s are still
// 0.44 m apart; neither goes down.
Json FromAfarReport(const std::string& footwork) {
  const std::string yaml =
      "name: from_afar\n"
      "robots: {distance_m: 0.6, red: {pose: guard}, blue: {pose: guard}}\n"
      "fight: {rounds: 1, round_s: 8, red: {style: swarmer, footwork: " + footwork +
      "}, blue: {style: counterpuncher, footwork: " + footwork + "}}\n";
  Simulation sim(ParseScenario(yaml, std::string(NAOBOX_SOURCE_DIR) + "/scenarios/from_afar.yaml"));
  EXPECT_TRUE(sim.RunToEnd().ok);
  return Json::parse(sim.ReportJson());
}

TEST(Fight, ABoxerThatWalksClosesFromAfar) {
  const Json report = FromAfarReport("walk");
  const Json& red = report["fight"]["red"];
  EXPECT_EQ(red["footwork"], "walk");
  EXPECT_GE(red["walks_in"].get<int>(), 1) << red.dump();
  EXPECT_GE(report["fight"]["blue"]["walks_in"].get<int>(), 1) << report["fight"].dump();
  ASSERT_TRUE(report.contains("moves")) << report.dump();
  ASSERT_GE(report["moves"].size(), 2u) << report["moves"].dump();
  const double band_middle_m[2] = {0.275, 0.315};
  for (size_t r = 0; r < 2; ++r) {
    const Json& walk = report["moves"][r];
    EXPECT_EQ(walk["robot"], r == 0 ? "red" : "blue");
    EXPECT_EQ(walk["at_s"].get<double>(), 0.0);
    EXPECT_NEAR(walk["forward_m"].get<double>(), 0.5 * (0.6 - band_middle_m[r]), 1e-9);
    EXPECT_EQ(walk["status"], "ok") << walk.dump();
    EXPECT_LT(walk["place_error_m"].get<double>(), 0.01) << walk.dump();
  }
  // It closes in, and punches within the round, still on its feet.
  double first_punch_s = 1e9;
  for (const Json& s : report["strikes"]) {
    if (s["robot"] == "red") first_punch_s = std::min(first_punch_s, s["at_s"].get<double>());
  }
  EXPECT_LT(first_punch_s, 6.0) << report["strikes"].dump();
  EXPECT_EQ(report["match"]["result"]["knockdowns"][0], 0);
  EXPECT_EQ(report["match"]["result"]["knockdowns"][1], 0);
}

TEST(Fight, ABoxerThatStepsDoesNotWalk) {
  const Json report = FromAfarReport("step");
  const Json& red = report["fight"]["red"];
  EXPECT_EQ(red["footwork"], "step");
  EXPECT_EQ(red["walks_in"], 0) << red.dump();
  EXPECT_GE(red["steps_in"].get<int>(), 1) << red.dump();
  EXPECT_FALSE(report.contains("moves")) << report["moves"].dump();
}

TEST(Fight, WithoutAShareTheStepInIsAPlainStep) {
  const Json report = StepInReport("0");
  const Json& red = report["fight"]["red"];
  EXPECT_EQ(red["step_strikes"], 0) << red.dump();
  EXPECT_EQ(red["steps_in"], 1) << red.dump();
  for (const Json& s : report["strikes"]) EXPECT_NE(s["kind"], "step_strike");
}

}  // namespace
}  // namespace naobox::scenarios

namespace naobox::scenarios {
namespace {

// The step_strike_share out of range: one message naming the file and the field, exit 2.
TEST(FightCommand, AShareOutOfRangeIsBadInput) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "naobox_fight_share.yaml";
  std::ofstream(file) << "name: share\nfight: {red: {style: swarmer, step_strike_share: 1.5}}\n";
  const std::string path = file.string();
  const char* argv[] = {"naobox", "validate", path.c_str()};
  std::ostringstream o, e;
  EXPECT_EQ(RunCommandLine(3, argv, o, e), kExitBadInput);
  EXPECT_NE(e.str().find(path), std::string::npos) << e.str();
  EXPECT_NE(e.str().find("fight.red.step_strike_share: must be in [0, 1]"), std::string::npos) << e.str();
  std::filesystem::remove(file);
}

// An unknown footwork: one message naming the field and the choices, exit 2.
TEST(FightCommand, AnUnknownFootworkIsBadInput) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "naobox_fight_footwork.yaml";
  std::ofstream(file) << "name: footwork\nfight: {red: {style: swarmer, footwork: run}}\n";
  const std::string path = file.string();
  const char* argv[] = {"naobox", "validate", path.c_str()};
  std::ostringstream o, e;
  EXPECT_EQ(RunCommandLine(3, argv, o, e), kExitBadInput);
  EXPECT_NE(e.str().find(path), std::string::npos) << e.str();
  EXPECT_NE(e.str().find("fight.red.footwork"), std::string::npos) << e.str();
  EXPECT_NE(e.str().find("walk"), std::string::npos) << e.str();
  std::filesystem::remove(file);
}

int FightCommand(std::vector<std::string> args, std::string* out, std::string* err) {
  args.insert(args.begin(), {"naobox", "fight"});
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream o, e;
  const int status = RunCommandLine(static_cast<int>(argv.size()), argv.data(), o, e);
  *out = o.str();
  *err = e.str();
  return status;
}

// Two short bouts at once: one result each, the summary's wins add up, and
// the series repeats itself.
TEST(FightCommand, ASeriesSummarisesItsBouts) {
  const std::vector<std::string> args{"--seeds", "1-2", "--rounds", "1", "--round-s", "3", "-j", "2", "--json"};
  std::string out, err;
  ASSERT_EQ(FightCommand(args, &out, &err), kExitOk) << err;
  const Json j = Json::parse(out);
  ASSERT_EQ(j["bouts"].size(), 2u);
  EXPECT_EQ(j["bouts"][0]["seed"], 1);
  EXPECT_EQ(j["bouts"][1]["seed"], 2);
  int wins = j["draws"].get<int>();
  for (const Json& s : j["summary"]) wins += s["wins"].get<int>();
  EXPECT_EQ(wins, 2);
  EXPECT_EQ(j["summary"][0]["style"], "swarmer");
  std::string again;
  ASSERT_EQ(FightCommand(args, &again, &err), kExitOk) << err;
  EXPECT_EQ(again, out);
}

TEST(FightCommand, BadInputIsOneLineAndExitTwo) {
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  for (const Case& c : {Case{{"--red", "swarmr"}, "--red: unknown style 'swarmr' (did you mean 'swarmer'?)"},
                        Case{{"--seeds", "5-1"}, "--seeds: '5-1' is not A-B"},
                        Case{{"--seeds", "1-x"}, "--seeds: '1-x' is not A-B"},
                        Case{{"--scenario", std::string(NAOBOX_SOURCE_DIR) + "/scenarios/stand.yaml"}, "has no fight: section"},
                        Case{{"--scenario", "/nonexistent.yaml"}, "/nonexistent.yaml"}}) {
    std::string out, err;
    EXPECT_EQ(FightCommand(c.args, &out, &err), kExitBadInput) << c.message;
    EXPECT_NE(err.find(c.message), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
    EXPECT_TRUE(out.empty()) << out;
  }
}

}  // namespace
}  // namespace naobox::scenarios
