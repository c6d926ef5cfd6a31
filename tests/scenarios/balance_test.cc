// The standing balance (robots.*.balance, scenarios/src/balance.h) in
// physics: a lateral shove of 3 N s on the torso topples a Nao in guard
// without it and is recovered with it; 30 s of standing with it keeps the
// soles within 2 mm and the centre of mass well inside the soles; the same
// run twice gives the same report; a bad value is located.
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
