// The standing balance (robots.*.balance, scenarios/src/balance.h) in
// physics: a lateral shove of 3 N s on the torso topples a Nao in guard
// without it and is recovered with it; 30 s of standing with it keeps the
// soles within 2 mm and the centre of mass well inside the soles; a shove
// mid-walk that topples it open loop is recovered with it; the same run
// twice gives the same report; a bad value is located.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

std::string BalanceScenario(bool balance, const std::string& impulse, double duration_s) {
  return "name: balance\nduration_s: " + std::to_string(duration_s) +
         "\nrobots: {distance_m: 0.6, red: {pose: guard, balance: " + (balance ? "true" : "false") +
         "}, blue: {pose: guard}}\n"
         "actions:\n  - {at_s: 0.3, robot: red, push: {impulse_n_s: " +
         impulse + "}}\noutput: {frames: false}\n";
}

std::string RunReport(bool balance, const std::string& impulse, double duration_s) {
  Simulation sim(ParseScenario(BalanceScenario(balance, impulse, duration_s), "balance.yaml"));
  EXPECT_TRUE(sim.RunToEnd().ok);
  return sim.ReportJson();
}

// Measured (docs/scenarios.md, "balance"): without the balance 2.9 N s to
// either side stands and 3 N s falls; with it 3 N s stands.
TEST(Balance, ALateralPushThatTopplesTheRobotWithoutItIsRecoveredWithIt) {
  for (const char* impulse : {"[0, 3.0, 0]", "[0, -3.0, 0]"}) {
    SCOPED_TRACE(impulse);
    const nlohmann::json off =
        nlohmann::json::parse(RunReport(false, impulse, 2.5))["robots"]["red"];
    EXPECT_TRUE(off["fell"].get<bool>()) << off.dump();
    EXPECT_FALSE(off.contains("balance"));  // reports without the balance are as they were
    const nlohmann::json on = nlohmann::json::parse(RunReport(true, impulse, 2.5))["robots"]["red"];
    SCOPED_TRACE(on.dump());
    EXPECT_FALSE(on["fell"].get<bool>());
    EXPECT_FALSE(on.contains("first_floor_link"));
    EXPECT_LT(on["max_tilt_deg"].get<double>(), 30.0);
    const nlohmann::json& balance = on["balance"];
    // The hips and legs took over, and at the end the CoM is back inside the soles.
    EXPECT_GT(balance["strategy_ticks"].get<int>(), 0);
    EXPECT_GT(balance["final_com_margin_m"].get<double>(), 0.03);
  }
}

TEST(Balance, ThirtySecondsOfStandingKeepTheSolesWithinTwoMillimetres) {
  Simulation sim(ParseScenario(
      "name: stand\nduration_s: 30\n"
      "robots: {distance_m: 0.6, red: {pose: guard, balance: true}, blue: {pose: guard}}\n"
      "output: {frames: false}\n",
      "stand.yaml"));
  const robots::RobotModel& model = sim.arena().model(0);
  const int soles[2] = {model.limb(robots::LimbId::kLLeg).tip_link,
                        model.limb(robots::LimbId::kRLeg).tip_link};
  Eigen::Vector3d start[2];
  for (int k = 0; k < 2; ++k)
    start[k] = sim.arena().state(0).kin.X_WL[static_cast<size_t>(soles[k])].translation();
  ASSERT_TRUE(sim.RunToEnd().ok);
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d end =
        sim.arena().state(0).kin.X_WL[static_cast<size_t>(soles[k])].translation();
    EXPECT_LT((end - start[k]).head<2>().norm(), 0.002) << "sole " << k;
  }
  const nlohmann::json red = nlohmann::json::parse(sim.ReportJson())["robots"]["red"];
  SCOPED_TRACE(red.dump());
  EXPECT_FALSE(red["fell"].get<bool>());
  const nlohmann::json& balance = red["balance"];
  EXPECT_LT(balance["max_sole_drift_m"].get<double>(), 0.002);
  EXPECT_EQ(balance["strategy_ticks"].get<int>(), 0);  // standing needs only the ankles
  // The guard's CoM starts 1.3 cm behind the soles' centre (6.7 cm inside
  // their back edge); the ankles bring it over the centre (8 cm inside).
  EXPECT_GT(balance["min_com_margin_m"].get<double>(), 0.06);
  EXPECT_GT(balance["final_com_margin_m"].get<double>(), 0.075);
}

// A walk (red's move of 0.31 m in guard, the ZMP gait) shoved 1.5 N s to
// its right at 1.45 s, in its third step. Measured (docs/scenarios.md,
// "balance"): open loop red falls (87 degrees); with the balance leaning
// both legs against the capture point's offset from the plan's, it stands
// (7.4 degrees) and the walk ends 1.2 cm from its place.
std::string PushedWalk(bool balance) {
  Simulation sim(ParseScenario(
      std::string("name: pushed_walk\nduration_s: 6.0\n"
                  "robots: {distance_m: 0.6, red: {pose: guard, balance: ") +
          (balance ? "true" : "false") +
          "}, blue: {pose: guard}}\n"
          "actions:\n"
          "  - {at_s: 0.2, robot: red, move: {forward_m: 0.31}}\n"
          "  - {at_s: 1.45, robot: red, push: {impulse_n_s: [0, -1.5, 0]}}\n"
          "output: {frames: false}\n",
          "pushed_walk.yaml"));
  EXPECT_TRUE(sim.RunToEnd().ok);
  return sim.ReportJson();
}

TEST(Balance, APushMidWalkThatTopplesItOpenLoopIsRecoveredWithIt) {
  const nlohmann::json off = nlohmann::json::parse(PushedWalk(false));
  EXPECT_TRUE(off["robots"]["red"]["fell"].get<bool>()) << off["robots"]["red"].dump();
  const nlohmann::json on = nlohmann::json::parse(PushedWalk(true));
  const nlohmann::json& red = on["robots"]["red"];
  SCOPED_TRACE(red.dump());
  EXPECT_FALSE(red["fell"].get<bool>());
  EXPECT_LT(red["max_tilt_deg"].get<double>(), 20.0);
  ASSERT_EQ(on["moves"].size(), 1u);
  const nlohmann::json& move = on["moves"][0];
  EXPECT_EQ(move["status"], "ok") << move.dump();
  EXPECT_LT(move["place_error_m"].get<double>(), 0.03) << move.dump();
  // It balanced through the walk (246 ticks), within its lean limit.
  const nlohmann::json& balance = red["balance"];
  EXPECT_GT(balance["step_ticks"].get<int>(), 200);
  EXPECT_GT(balance["step_max_lean_deg"].get<double>(), 1.0);
  EXPECT_LE(balance["step_max_lean_deg"].get<double>(), 10.0 + 1e-9);
  EXPECT_LE(red["servo"]["max_speed_ratio"].get<double>(), 1.02);
}

TEST(Balance, TheSameRunGivesTheSameReport) {
  EXPECT_EQ(RunReport(true, "[1.5, 2.0, 0]", 1.5), RunReport(true, "[1.5, 2.0, 0]", 1.5));
}

TEST(Balance, ABadValueIsLocated) {
  const std::string yaml = "name: bad\nrobots:\n  red: {pose: guard, balance: maybe}\n";
  try {
    ParseScenario(yaml, "balance.yaml");
    ADD_FAILURE() << "balance: maybe was accepted";
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("balance.yaml:3:"), std::string::npos) << what;
    EXPECT_NE(what.find("robots.red.balance"), std::string::npos) << what;
    EXPECT_NE(what.find("expected true or false"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace naobox::scenarios
