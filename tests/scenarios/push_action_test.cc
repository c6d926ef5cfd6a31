// The push action in physics: a Nao standing in guard takes a lateral shove
// of 2 N s on its torso and stays up; one of 4 N s topples it, and the report
// says when, which way and which link met the floor first. Measured with no
// balance controller (docs/scenarios.md, "push"): 2.5 N s to either side is
// the largest recovered, 3 N s falls. The bundled knockdown backwards, counted out. And
// the action's bad input.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

std::string PushScenario(const std::string& impulse) {
  return "name: push\nduration_s: 2.5\n"
         "robots: {distance_m: 0.6, red: {pose: guard}, blue: {pose: guard}}\n"
         "actions:\n  - {at_s: 0.3, robot: red, push: {impulse_n_s: " +
         impulse + "}}\noutput: {frames: false}\n";
}

nlohmann::json RunPush(const std::string& impulse) {
  Simulation sim(ParseScenario(PushScenario(impulse), "push.yaml"));
  EXPECT_TRUE(sim.RunToEnd().ok);
  return nlohmann::json::parse(sim.ReportJson())["robots"];
}

TEST(PushAction, ARecoverableShoveRocksTheRobotAndItStands) {
  const nlohmann::json robots = RunPush("[0, 2.0, 0]");
  const nlohmann::json& red = robots["red"];
  SCOPED_TRACE(red.dump());
  EXPECT_FALSE(red["fell"].get<bool>());
  EXPECT_FALSE(red.contains("first_floor_link"));
  // It did move: 2 N s on 5.3 kg is 0.38 m/s, a tip of about 5 degrees.
  EXPECT_GT(red["max_tilt_deg"].get<double>(), 2.0);
  EXPECT_LT(red["max_tilt_deg"].get<double>(), 15.0);
  // The other robot felt nothing.
  EXPECT_LT(robots["blue"]["max_tilt_deg"].get<double>(), 1.0);
}

TEST(PushAction, AHarderShoveTopplesItAndTheFallIsReported) {
  for (const auto& [impulse, toward] : {std::pair{"[0, 4.0, 0]", "left"}, std::pair{"[0, -4.0, 0]", "right"}}) {
    const nlohmann::json red = RunPush(impulse)["red"];
    SCOPED_TRACE(red.dump());
    ASSERT_TRUE(red["fell"].get<bool>());
    EXPECT_EQ(red["fell_toward"], toward);
    EXPECT_GT(red["fell_at_s"].get<double>(), 0.3);
    ASSERT_TRUE(red.contains("first_floor_link"));
    // Its side comes down first: an arm link of that side (l_ or r_).
    EXPECT_EQ(red["first_floor_link"].get<std::string>().substr(0, 2), std::string(toward).substr(0, 1) + "_");
    EXPECT_GT(red["first_floor_link_at_s"].get<double>(), 0.3);
  }
}

// scenarios/knockdown_back.yaml: blue shoved over backwards, counted out
// (its get-up from the back stands only after the count: get_up_test.cc).
TEST(PushAction, TheBundledKnockdownEndsInAKnockOut) {
  Scenario scenario = LoadScenario(std::string(NAOBOX_SOURCE_DIR) + "/scenarios/knockdown_back.yaml");
  scenario.output.frames = false;
  Simulation sim(scenario);
  ASSERT_TRUE(sim.RunToEnd().ok);
  const nlohmann::json report = nlohmann::json::parse(sim.ReportJson());
  const nlohmann::json& blue = report["robots"]["blue"];
  SCOPED_TRACE(blue.dump());
  EXPECT_EQ(blue["fell_toward"], "back");
  EXPECT_EQ(blue["first_floor_link"], "head");
  EXPECT_FALSE(report["robots"]["red"]["fell"].get<bool>());
  const nlohmann::json& result = report["match"]["result"];
  EXPECT_EQ(result["winner"], "red");
  EXPECT_EQ(result["method"], "KO");
  // The count of 10 s from the knockdown.
  EXPECT_NEAR(result["end_s"].get<double>(), blue["fell_at_s"].get<double>() + 10.0, 0.05);
}

TEST(PushAction, BadFieldsAreLocated) {
  struct Case {
    const char* push;
    const char* message;
  };
  for (const Case& c : {Case{"{impulse_n_s: [1, 2]}", "impulse_n_s"},
                        Case{"{impulse_n_s: [0, .nan, 0]}", "impulse_n_s[1]"},
                        Case{"{impulse_n_s: [0, 50, 0]}", "impulse_n_s[1]"},
                        Case{"{impulse_n_s: [0, 1, 0], link: torsoo}", "did you mean 'torso'"},
                        Case{"{force_n: [0, 1, 0]}", "force_n"}}) {
    const std::string yaml = std::string("name: bad\nrobots: {red: {pose: guard}, blue: {pose: guard}}\nactions:\n") +
                             "  - {at_s: 0.1, robot: red, push: " + c.push + "}\n";
    try {
      ParseScenario(yaml, "push.yaml");
      ADD_FAILURE() << c.push << " was accepted";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("push.yaml:4:"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace naobox::scenarios
