// The move action in physics, with either gait (zmp: planned whole by ZMP
// preview control, a step every 0.4 s; static: the step action's
// quasi-static 2 s steps): five steps forward and five back, a quarter turn
// and a sidestep, each foot landing where it was sent and the robot where it
// was sent; a move cut short by a later pose, and one a fallen robot cannot
// make; the bundled footwork (walk in from 0.6 m, jab and cross, walk out);
// the action's bad input.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

using Json = nlohmann::json;

// As the step action's (tests/scenarios/step_action_test.cc). Measured: each
// footstep within 1.3 mm (static) and 1.6 mm (zmp), each move's end place
// within 1.1 and 1.5 mm; in the bundled footwork, after the blows, 4.3 mm
// and 4.1 mm.
constexpr double kStepPlacement_m = 0.01;
// Where a move ends against where it was sent (the footwork issue's bound).
constexpr double kPlace_m = 0.03;
// One binary gives the same bits; the tolerance covers another compiler or flags.
constexpr double kRegressionTolerance = 0.15;

Json RunYaml(const std::string& yaml) {
  Simulation sim(ParseScenario(yaml, "move.yaml"));
  EXPECT_TRUE(sim.RunToEnd().ok);
  return Json::parse(sim.ReportJson());
}

void ExpectFootstepsLanded(const Json& report) {
  for (const Json& step : report["footsteps"]) {
    SCOPED_TRACE(step.dump());
    EXPECT_EQ(step["plan_status"], "ok");
    ASSERT_FALSE(step["landing_error_m"].is_null());
    EXPECT_LT(step["landing_error_m"].get<double>(), kStepPlacement_m);
  }
}

class MoveGaitTest : public ::testing::TestWithParam<const char*> {};

TEST_P(MoveGaitTest, FiveStepsForwardAndFiveBackEndWhereSent) {
  const std::string gait = GetParam();
  const Json report = RunYaml(R"(name: walk
duration_s: 22.0
robots: {distance_m: 0.8, red: {pose: guard}, blue: {pose: guard}}
actions:
  - {at_s: 0.2, robot: red, move: {forward_m: 0.2, gait: )" + gait + R"(}}
  - {at_s: 10.5, robot: red, move: {forward_m: -0.2, gait: )" + gait + R"(}}
output: {frames: false}
)");
  ASSERT_EQ(report["moves"].size(), 2u);
  ASSERT_EQ(report["footsteps"].size(), 10u);
  ExpectFootstepsLanded(report);
  // The feet pass: half a stride first, then strides of 10 cm, then the
  // other foot closes half a stride; the lead (left) first, then alternating.
  const double expected_m[] = {0.05, 0.1, 0.1, 0.1, 0.05};
  for (int i = 0; i < 10; ++i) {
    const Json& step = report["footsteps"][static_cast<size_t>(i)];
    EXPECT_EQ(step["move"], i / 5);
    EXPECT_EQ(step["foot"], i % 5 % 2 == 0 ? "left" : "right") << i;  // each move from level feet
    EXPECT_NEAR(step["forward_m"].get<double>(), (i < 5 ? 1 : -1) * expected_m[i % 5], 0.005) << i;
  }
  for (const Json& move : report["moves"]) {
    SCOPED_TRACE(move.dump());
    EXPECT_EQ(move["status"], "ok");
    EXPECT_EQ(move["footsteps"], 5);
    EXPECT_EQ(move["footsteps_taken"], 5);
    ASSERT_FALSE(move["place_error_m"].is_null());
    EXPECT_LT(move["place_error_m"].get<double>(), kPlace_m);
  }
  // Forward 20 cm, then back to the start.
  const Json& out = report["moves"][0];
  const Json& back = report["moves"][1];
  EXPECT_NEAR(back["reached_place_m"][0].get<double>() - out["reached_place_m"][0].get<double>(), -0.2, kPlace_m);
  // 5 static steps take 10 s; 5 zmp steps 1.9 s (0.3 s in the air, then
  // 4 x 0.4 s), with 1.4 s to start, stop and settle.
  const double took_s = out["end_s"].get<double>() - out["at_s"].get<double>();
  EXPECT_NEAR(took_s, gait == "static" ? 10.0 : 3.3, 0.03);
  EXPECT_FALSE(report["robots"]["red"]["fell"].get<bool>());
  EXPECT_LT(report["robots"]["red"]["max_tilt_deg"].get<double>(), 3.0);
  EXPECT_TRUE(report["servo"]["within_limit"].get<bool>()) << report["servo"].dump();
}

// A quarter turn on the spot (5 pairs of 18-degree footsteps), then 6 cm to
// the new left (2 pairs of 3 cm), each ending where it was sent.
TEST_P(MoveGaitTest, TurnsOnTheSpotAndSidesteps) {
  const std::string gait = GetParam();
  const Json report = RunYaml(R"(name: turn
duration_s: 29.0
robots: {distance_m: 0.8, red: {pose: guard}, blue: {pose: guard}}
actions:
  - {at_s: 0.2, robot: red, move: {turn_deg: 90, gait: )" + gait + R"(}}
  - {at_s: 20.5, robot: red, move: {left_m: 0.06, gait: )" + gait + R"(}}
output: {frames: false}
)");
  ExpectFootstepsLanded(report);
  ASSERT_EQ(report["moves"].size(), 2u);
  const Json& turn = report["moves"][0];
  const Json& side = report["moves"][1];
  for (const Json& move : report["moves"]) {
    SCOPED_TRACE(move.dump());
    EXPECT_EQ(move["status"], "ok");
    EXPECT_LT(move["place_error_m"].get<double>(), kPlace_m);
  }
  EXPECT_EQ(turn["footsteps_taken"], 10);
  // Measured: 89.95 (static) and 89.80 degrees (zmp), the place within 1.3 mm.
  EXPECT_NEAR(turn["turned_deg"].get<double>(), 90.0, 2.0);
  EXPECT_EQ(side["footsteps_taken"], 4);
  EXPECT_NEAR(side["turned_deg"].get<double>(), 0.0, 2.0);
  // Red faced +x; turned a quarter to +y, its left is -x.
  EXPECT_NEAR(side["reached_place_m"][0].get<double>() - turn["reached_place_m"][0].get<double>(), -0.06, kPlace_m / 3);
  EXPECT_FALSE(report["robots"]["red"]["fell"].get<bool>());
  EXPECT_TRUE(report["servo"]["within_limit"].get<bool>()) << report["servo"].dump();
}

INSTANTIATE_TEST_SUITE_P(Gaits, MoveGaitTest, ::testing::Values("zmp", "static"));

TEST(MoveAction, ALaterLegMotionEndsIt) {
  for (const char* gait : {"static", "zmp"}) {
    SCOPED_TRACE(gait);
    const Json report = RunYaml(std::string(R"(name: cut
duration_s: 5.0
robots: {distance_m: 0.8, red: {pose: guard}, blue: {pose: guard}}
actions:
  - {at_s: 0.2, robot: red, move: {forward_m: 0.2, gait: )") + gait + R"(}}
  - {at_s: 1.0, robot: red, joints_deg: {HeadYaw: 10}}
  - {at_s: 3.0, robot: red, pose: guard}
output: {frames: false}
)");
    const Json& move = report["moves"][0];
    SCOPED_TRACE(move.dump());
    // The head alone leaves the legs walking; the pose stops them: in the
    // second static footstep, or after the fifth of the zmp walk's (its
    // landings at 1.1, 1.5, 1.9, 2.3 and 2.7 s).
    EXPECT_EQ(move["status"], "interrupted");
    EXPECT_EQ(move["note"], "by actions[2]");
    EXPECT_EQ(move["footsteps_taken"], std::string(gait) == "static" ? 2 : 5);
    EXPECT_DOUBLE_EQ(move["end_s"].get<double>(), 3.0);
    EXPECT_TRUE(move["reached_place_m"].is_null());
  }
}

TEST(MoveAction, AFallenRobotCannotMove) {
  for (const char* gait : {"static", "zmp"}) {
    SCOPED_TRACE(gait);
    const Json report = RunYaml(std::string(R"(name: fallen
duration_s: 3.0
robots: {distance_m: 0.8, red: {pose: guard}, blue: {pose: guard}}
actions:
  - {at_s: 0.2, robot: red, push: {impulse_n_s: [0, 4.0, 0]}}
  - {at_s: 2.5, robot: red, move: {forward_m: 0.1, gait: )") + gait + R"(}}
output: {frames: false}
)");
    const Json& move = report["moves"][0];
    SCOPED_TRACE(move.dump());
    EXPECT_EQ(move["status"], "step_failed");
    EXPECT_EQ(move["footsteps_taken"], 0);
    // On its side: the first static footstep is refused (its centre of mass
    // far outside the soles); the zmp walk sees the torso down.
    const std::string note = move["note"];
    EXPECT_EQ(note.rfind(std::string(gait) == "static" ? "footstep 1 of 3: " : "gait: the robot is not upright", 0), 0u)
        << note;
  }
}

// Red walks 31 cm in from 0.6 m (8 zmp steps), its jab meets blue's guard,
// its cross lands on the head, and it walks back to where it started.
TEST(MoveAction, BundledFootworkWalksInStrikesAndWalksOut) {
  Scenario scenario = LoadScenario(std::string(NAOBOX_SOURCE_DIR) + "/scenarios/footwork.yaml");
  scenario.output.frames = false;
  Simulation sim(scenario);
  ASSERT_TRUE(sim.RunToEnd().ok);
  const Json report = Json::parse(sim.ReportJson());
  ExpectFootstepsLanded(report);
  ASSERT_EQ(report["moves"].size(), 2u);
  for (const Json& move : report["moves"]) {
    SCOPED_TRACE(move.dump());
    EXPECT_EQ(move["status"], "ok");
    // 8 in; out, 8 or 9 (the blows leave the feet staggered, and from a
    // staggered stance the front foot goes back first).
    EXPECT_GE(move["footsteps_taken"], 8);
    EXPECT_EQ(move["footsteps_taken"], move["footsteps"]);
    EXPECT_LT(move["place_error_m"].get<double>(), kPlace_m);
  }
  const Json& in = report["moves"][0];
  const Json& out = report["moves"][1];
  const double start_x = in["planned_place_m"][0].get<double>() - 0.31;
  EXPECT_NEAR(out["reached_place_m"][0].get<double>(), start_x, kPlace_m);  // back where it started
  ASSERT_EQ(report["strikes"].size(), 2u);
  EXPECT_EQ(report["strikes"][0]["result"], "blocked");
  const Json& cross = report["strikes"][1];
  SCOPED_TRACE(cross.dump());
  EXPECT_EQ(cross["result"], "hit");
  EXPECT_EQ(cross["struck_link"], "head");
  // Measured: 0.115 N s.
  EXPECT_NEAR(cross["impact_impulse_kg_m_s"].get<double>(), 0.115, kRegressionTolerance * 0.115);
  for (const char* robot : {"red", "blue"}) EXPECT_FALSE(report["robots"][robot]["fell"].get<bool>()) << robot;
}

TEST(MoveAction, BadFieldsAreLocated) {
  struct Case {
    const char* move;
    const char* message;
  };
  for (const Case& c : {Case{"{}", "give forward_m, left_m or turn_deg"}, Case{"{forward_m: 0}", "less than 1 mm"},
                        Case{"{forward_m: 2}", "forward_m"}, Case{"{forward_m: .nan}", "forward_m"},
                        Case{"{left_m: 0.5}", "left_m"}, Case{"{turn_deg: 200}", "turn_deg"},
                        Case{"{forward_m: 0.1, stride_m: 0}", "stride_m"},
                        Case{"{forward_m: 0.1, stride_m: 0.2}", "stride_m"},
                        Case{"{forward_m: 0.1, lead: middle}", "lead"}, Case{"{forward_m: 0.1, gait: run}", "gait"},
                        Case{"{forward_m: 0.1, step_s: 0.1}", "step_s"},
                        Case{"{forward_m: 0.1, gait: static, step_s: 1}", "step_s"}, Case{"{forward_m: 0.1, right_m: 0.1}", "right_m"}}) {
    const std::string yaml = std::string("name: bad\nrobots: {red: {pose: guard}, blue: {pose: guard}}\nactions:\n") +
                             "  - {at_s: 0.1, robot: red, move: " + c.move + "}\n";
    try {
      ParseScenario(yaml, "move.yaml");
      ADD_FAILURE() << c.move << " was accepted";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("actions[0].move"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace naobox::scenarios
