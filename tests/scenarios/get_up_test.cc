// Getting up after a fall (the get_up action, robots.*.get_up;
// scenarios/src/get_up.h) in physics: a Nao shoved onto its front gets up
// by itself before the referee's ten, by the bundled knockdown and by an
// action after another shove, its side measured from the torso; every goal
// the get-up commands, and every servo setpoint, within the joint's speed
// limit; the same run twice gives the same report. Shoved onto its back it
// rolls over onto its front and gets up from there, after the count. A
// get-up asked of a robot standing does nothing; bad values are located.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

using Json = nlohmann::json;

Json RunReport(const Scenario& scenario, std::string* text = nullptr) {
  Simulation sim(scenario);
  EXPECT_TRUE(sim.RunToEnd().ok);
  const std::string report = sim.ReportJson();
  if (text) *text = report;
  return Json::parse(report);
}

Scenario Bundled(const std::string& name) {
  Scenario scenario = LoadScenario(std::string(NAOBOX_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  scenario.output.frames = false;
  return scenario;
}

// What every get-up that stood must show: the torso within 30 deg of
// vertical and above 0.8 of its start height, both soles flat on the floor
// a stance apart, and the commanded goals and setpoints within the limits.
void ExpectStanding(const Json& get_up, const Json& robot) {
  SCOPED_TRACE(get_up.dump());
  ASSERT_EQ(get_up["status"], "up");
  EXPECT_LE(get_up["final_tilt_deg"].get<double>(), 30.0);
  EXPECT_GE(get_up["final_torso_height_m"].get<double>(), 0.8 * robot["start_torso_height_m"].get<double>());
  const Json& soles = get_up["soles_m"];
  for (int s = 0; s < 2; ++s) {
    EXPECT_GE(soles[s][2].get<double>(), -0.002);
    EXPECT_LE(soles[s][2].get<double>(), 0.01);
  }
  const double apart = std::hypot(soles[0][0].get<double>() - soles[1][0].get<double>(),
                                  soles[0][1].get<double>() - soles[1][1].get<double>());
  EXPECT_GT(apart, 0.08);  // the guard's stance is 0.10 m; feet crossed or together would be less
  EXPECT_LT(apart, 0.25);
  // Up before the verdict, after the motion began, held since.
  EXPECT_GT(get_up["up_at_s"].get<double>(), get_up["at_s"].get<double>());
  EXPECT_LE(get_up["up_at_s"].get<double>(), get_up["judged_at_s"].get<double>() - 0.5 + 1e-9);
  EXPECT_LE(get_up["max_commanded_step_ratio"].get<double>(), 1.0 + 1e-9);
  EXPECT_LE(get_up["max_setpoint_speed_ratio"].get<double>(), 1.0 + 1e-6);
  // The balance on the soles ran.
  EXPECT_GT(get_up["balance_ticks"].get<int>(), 50);
}

// scenarios/knockdown.yaml: shoved forward, down on the front, up by itself
// before the count of ten, so no KO; and the same report twice.
TEST(GetUp, FromTheFrontTheKnockedDownRobotGetsUpBeforeTen) {
  std::string first, second;
  const Json report = RunReport(Bundled("knockdown"), &first);
  const Json& blue = report["robots"]["blue"];
  SCOPED_TRACE(blue.dump());
  EXPECT_TRUE(blue["fell"].get<bool>());
  EXPECT_EQ(blue["fell_toward"], "front");
  ASSERT_EQ(report["get_ups"].size(), 1u);
  const Json& g = report["get_ups"][0];
  EXPECT_EQ(g["robot"], "blue");
  EXPECT_EQ(g["trigger"], "auto");
  EXPECT_EQ(g["side"], "front");
  EXPECT_EQ(g["side_from"], "measured");
  // It waited until it lay still, a little after the fall.
  EXPECT_GT(g["at_s"].get<double>(), blue["fell_at_s"].get<double>());
  EXPECT_LT(g["at_s"].get<double>(), blue["fell_at_s"].get<double>() + 1.5);
  ExpectStanding(g, blue);
  EXPECT_LT(g["time_to_stand_s"].get<double>(), 9.0);
  // Still standing at the end of the run.
  EXPECT_GE(blue["final_torso_height_m"].get<double>(), 0.8 * blue["start_torso_height_m"].get<double>());
  // The referee saw it get up within the count: no KO.
  const Json& match = report["match"];
  EXPECT_NE(match["result"]["method"], "KO");
  bool got_up = false;
  for (const Json& e : match["events"]) {
    if (e["kind"] == "get_up" && e["robot"] == "blue") {
      got_up = true;
      EXPECT_LT(e["count_s"].get<double>(), 10.0);
      // The referee's hold of 0.5 s after the get-up's own "up".
      EXPECT_NEAR(e["t_s"].get<double>(), g["up_at_s"].get<double>() + 0.5, 0.01);
    }
  }
  EXPECT_TRUE(got_up) << match["events"].dump();
  // Deterministic: the same scenario gives the same report, to the byte.
  RunReport(Bundled("knockdown"), &second);
  EXPECT_EQ(first, second);
}

// Another fall (a harder shove) and the get-up as an action: the side is
// measured from the torso, and it stands.
TEST(GetUp, AnActionAfterAHarderShoveMeasuresTheSideAndStands) {
  const Scenario scenario = ParseScenario(
      "name: front\nduration_s: 12.5\n"
      "robots: {distance_m: 1.5, red: {pose: guard}, blue: {pose: guard}}\n"
      "actions:\n"
      "  - {at_s: 0.5, robot: blue, push: {impulse_n_s: [4.0, 0, 0]}}\n"
      "  - {at_s: 2.0, robot: blue, get_up: {}}\n"
      "output: {frames: false}\n",
      "front.yaml");
  const Json report = RunReport(scenario);
  ASSERT_EQ(report["get_ups"].size(), 1u);
  const Json& g = report["get_ups"][0];
  EXPECT_EQ(g["trigger"], "action");
  EXPECT_EQ(g["action"], 1);
  EXPECT_EQ(g["side"], "front");
  EXPECT_EQ(g["side_from"], "measured");
  EXPECT_DOUBLE_EQ(g["at_s"].get<double>(), 2.0);
  ExpectStanding(g, report["robots"]["blue"]);
}

// Shoved backwards (scenarios/knockdown_back.yaml): down on the back, the
// get-up from the back rolls the robot onto its front and, once it lies
// still there, runs the get-up from the front; it stands, within the servo
// limits, in less than kBackStandBound_s from its start; and the same run
// twice gives the same report.
TEST(GetUp, FromTheBackTheRobotRollsOverAndGetsUp) {
  constexpr double kBackStandBound_s = 18.5;  // measured 17.3
  std::string first, second;
  const Json report = RunReport(Bundled("knockdown_back"), &first);
  const Json& blue = report["robots"]["blue"];
  SCOPED_TRACE(blue.dump());
  EXPECT_EQ(blue["fell_toward"], "back");
  ASSERT_GE(report["get_ups"].size(), 1u);
  const Json& g = report["get_ups"][0];
  EXPECT_EQ(g["trigger"], "auto");
  EXPECT_EQ(g["side"], "back");
  EXPECT_EQ(g["side_from"], "measured");
  ExpectStanding(g, blue);
  EXPECT_LT(g["time_to_stand_s"].get<double>(), kBackStandBound_s);
  // It rolled over, then got up from the front.
  EXPECT_NE(g["note"].get<std::string>().find("rolled onto the front"), std::string::npos);
  // Still standing at the end of the run; too late for the count.
  EXPECT_GE(blue["final_torso_height_m"].get<double>(), 0.8 * blue["start_torso_height_m"].get<double>());
  EXPECT_EQ(report["match"]["result"]["method"], "KO");
  RunReport(Bundled("knockdown_back"), &second);
  EXPECT_EQ(first, second);
}

// Asked of a robot standing, a get-up commands nothing and says so.
TEST(GetUp, ARobotStandingIsNotDownAndNothingMoves) {
  const Json report = RunReport(ParseScenario(
      "name: up\nduration_s: 1.0\nrobots: {red: {pose: guard}, blue: {pose: guard}}\n"
      "actions:\n  - {at_s: 0.2, robot: red, get_up: {side: back}}\noutput: {frames: false}\n",
      "up.yaml"));
  ASSERT_EQ(report["get_ups"].size(), 1u);
  const Json& g = report["get_ups"][0];
  EXPECT_EQ(g["status"], "not_down");
  EXPECT_EQ(g["side"], "back");
  EXPECT_EQ(g["side_from"], "given");
  EXPECT_TRUE(g["motion_s"].is_null());
  EXPECT_LT(report["robots"]["red"]["max_tilt_deg"].get<double>(), 2.0);
}

// A report without get-ups has no get_ups section (others' are unchanged).
TEST(GetUp, WithoutGetUpsTheReportHasNoSection) {
  const Json report = RunReport(ParseScenario(
      "name: none\nduration_s: 0.2\nrobots: {red: {pose: guard}, blue: {pose: guard, get_up: true}}\n"
      "output: {frames: false}\n",
      "none.yaml"));
  EXPECT_FALSE(report.contains("get_ups"));
}

TEST(GetUp, BadFieldsAreLocated) {
  struct Case {
    const char* line;  // the fourth line of the file
    const char* message;
  };
  for (const Case& c : {Case{"  - {at_s: 0.1, robot: red, get_up: {side: sideways}}", "unknown side 'sideways'"},
                        Case{"  - {at_s: 0.1, robot: red, get_up: {side: fron}}", "did you mean 'front'"},
                        Case{"  - {at_s: 0.1, robot: red, get_up: {sides: front}}", "actions[0].get_up"},
                        Case{"  - {at_s: 0.1, robot: red, get_up: 3}", "expected a mapping"},
                        Case{"  - {at_s: 0.1, robot: red, get_up: {}, pose: guard}", "exactly one of"}}) {
    const std::string yaml = std::string("name: bad\nrobots: {red: {pose: guard}, blue: {pose: guard}}\nactions:\n") +
                             c.line + "\n";
    try {
      ParseScenario(yaml, "get_up.yaml");
      ADD_FAILURE() << c.line << " was accepted";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("get_up.yaml:4:", 0), 0u) << e.what();
    }
  }
  try {
    ParseScenario("name: bad\nrobots:\n  blue: {pose: guard, get_up: maybe}\n", "get_up.yaml");
    ADD_FAILURE() << "get_up: maybe was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("get_up.yaml:3:", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("robots.blue.get_up"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace naobox::scenarios
