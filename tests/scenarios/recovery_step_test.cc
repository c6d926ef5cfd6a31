// The recovery step (robots.*.recovery_step, scenarios/src/recovery_step.h)
// in physics: a forward shove of 3 N s on the torso topples a Nao in guard
// with the standing balance alone and is caught by a step with it; the
// same run twice gives the same report; a bad value is located, and the
// step cannot go with the balance turned off.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

std::string PushScenario(const std::string& robot_fields, const std::string& impulse, double duration_s) {
  return "name: push_recovery\nduration_s: " + std::to_string(duration_s) +
         "\nrobots: {distance_m: 0.6, red: {pose: guard, " + robot_fields +
         "}, blue: {pose: guard}}\n"
         "actions:\n  - {at_s: 0.3, robot: red, push: {impulse_n_s: " +
         impulse + "}}\noutput: {frames: false}\n";
}

std::string RunReport(const std::string& robot_fields, const std::string& impulse, double duration_s) {
  Simulation sim(ParseScenario(PushScenario(robot_fields, impulse, duration_s), "push_recovery.yaml"));
  EXPECT_TRUE(sim.RunToEnd().ok);
  return sim.ReportJson();
}

// Measured (docs/scenarios.md, "recovery_step"): with the balance alone a
// forward 3 N s falls; with the step it stands, the right foot landing
// ahead of the left with the capture point within its sole.
TEST(RecoveryStep, AForwardPushThatTopplesTheBalancedRobotIsCaughtByAStep) {
  const nlohmann::json off =
      nlohmann::json::parse(RunReport("balance: true", "[3.0, 0, 0]", 2.5))["robots"]["red"];
  EXPECT_TRUE(off["fell"].get<bool>()) << off.dump();
  EXPECT_FALSE(off.contains("recovery_steps"));  // reports without the step are as they were

  const nlohmann::json on =
      nlohmann::json::parse(RunReport("recovery_step: true", "[3.0, 0, 0]", 2.5))["robots"]["red"];
  SCOPED_TRACE(on.dump());
  EXPECT_FALSE(on["fell"].get<bool>());
  EXPECT_TRUE(on.contains("balance"));  // the step turns the balance on
  const nlohmann::json& steps = on["recovery_steps"];
  ASSERT_GE(steps.size(), 1u);
  const nlohmann::json& first = steps[0];
  EXPECT_EQ(first["status"], "landed");
  EXPECT_LT(first["at_s"].get<double>(), 0.45);  // within a few ticks of the push
  EXPECT_LT(first["capture_margin_m"].get<double>(), 0.0);
  // Landed forward of where the soles stood (x from about 0), with the
  // capture point between the heel (5 cm back) and the toes (11 cm on).
  EXPECT_GT(first["landed_m"][0].get<double>(), 0.08);
  const double ahead = first["capture_from_sole_m"][0].get<double>();
  EXPECT_GT(ahead, -0.05);
  EXPECT_LT(ahead, 0.11);
  EXPECT_GE(on["recovery_step_max_step_ratio"].get<double>(), 1.0);  // the servo clamped the goals
  EXPECT_LE(on["servo"]["max_speed_ratio"].get<double>(), 1.02);
}

TEST(RecoveryStep, TheSameRunGivesTheSameReport) {
  EXPECT_EQ(RunReport("recovery_step: true", "[3.0, 0, 0]", 1.2),
            RunReport("recovery_step: true", "[3.0, 0, 0]", 1.2));
}

TEST(RecoveryStep, ABadValueIsLocated) {
  struct Case {
    std::string fields, expected;
  };
  for (const Case& c : {Case{"recovery_step: maybe", "expected true or false"},
                        Case{"balance: false, recovery_step: true", "needs robots.red.balance: true"}}) {
    SCOPED_TRACE(c.fields);
    const std::string yaml = "name: bad\nrobots:\n  red: {pose: guard, " + c.fields + "}\n";
    try {
      ParseScenario(yaml, "push_recovery.yaml");
      ADD_FAILURE() << c.fields << " was accepted";
    } catch (const ScenarioError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("push_recovery.yaml:3:"), std::string::npos) << what;
      EXPECT_NE(what.find("robots.red.recovery_step"), std::string::npos) << what;
      EXPECT_NE(what.find(c.expected), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace naobox::scenarios
