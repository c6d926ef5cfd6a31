// The step action in physics: back with either foot and forward again, each
// foot landing within 1 cm of its planned place, the robot standing; and the
// action's bad input.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

// As step_strike's stepped foot (tests/scenarios/step_strike_test.cc).
constexpr double kStepPlacement_m = 0.01;

constexpr const char* kSteps = R"(name: steps
duration_s: 7.0
robots: {distance_m: 0.35, red: {pose: guard}, blue: {pose: guard}}
actions:
  - {at_s: 0.2, robot: red, step: {foot: right, forward_m: -0.04}}
  - {at_s: 2.4, robot: red, step: {foot: left, forward_m: -0.04}}
  - {at_s: 4.6, robot: red, step: {foot: right, forward_m: 0.03}}
output: {frames: false}
)";

TEST(StepAction, StepsBackAndForwardAndStands) {
  Simulation sim(ParseScenario(kSteps, "steps.yaml"));
  ASSERT_TRUE(sim.RunToEnd().ok);
  const nlohmann::json report = nlohmann::json::parse(sim.ReportJson());
  ASSERT_EQ(report["footsteps"].size(), 3u);
  for (const auto& step : report["footsteps"]) {
    SCOPED_TRACE(step.dump());
    EXPECT_EQ(step["plan_status"], "ok");
    ASSERT_FALSE(step["landing_error_m"].is_null());
    EXPECT_LT(step["landing_error_m"].get<double>(), kStepPlacement_m);
  }
  EXPECT_FALSE(report["robots"]["red"]["fell"].get<bool>());
  // Each step starts from where the last one left the feet: the right foot
  // ends 3 cm ahead of where its step back put it.
  const double right_back_x = report["footsteps"][0]["landed_sole_m"][0].get<double>();
  const double right_end_x = report["footsteps"][2]["landed_sole_m"][0].get<double>();
  EXPECT_NEAR(right_end_x - right_back_x, 0.03, kStepPlacement_m);
  EXPECT_TRUE(sim.strikes().empty());
}

TEST(StepAction, BadFieldsAreLocated) {
  struct Case {
    const char* step;
    const char* message;
  };
  for (const Case& c : {Case{"{forward_m: 0.2}", "steps.yaml:4:"}, Case{"{forward_m: -0.2}", "forward_m"},
                        Case{"{foot: middle}", "foot"}, Case{"{stride_m: 0.02}", "stride_m"}}) {
    const std::string yaml = std::string("name: bad\nrobots: {red: {pose: guard}, blue: {pose: guard}}\nactions:\n") +
                             "  - {at_s: 0.1, robot: red, step: " + c.step + "}\n";
    try {
      ParseScenario(yaml, "steps.yaml");
      ADD_FAILURE() << c.step << " was accepted";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("actions[0].step"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace naobox::scenarios
