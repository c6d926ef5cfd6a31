// Regression on measured impact momentum for the whole-body motions: the
// step-and-strike scenario against stored figures, the robot standing after
// it, and the ordering against the stationary punch from the same start.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

const std::string kStepStrike = std::string(NAOBOX_SOURCE_DIR) + "/scenarios/step_strike.yaml";

// Stored expectations, measured on this build (Release, GCC 12, x86-64).
constexpr double kStepStrikeImpulse_n_s = 0.1405;  // the impact impulse
constexpr double kStepStrikeFistSpeed_m_s = 1.108;
constexpr double kStepStrikeLimbMomentum_kg_m_s = 0.1836;
// The physics is bit-identical for one binary; the tolerance covers another
// compiler or flags, whose 1e-15 differences grow through a 4.5 s whole-body
// motion with a weight transfer (the impact impulse takes off a push measured
// over 2 ms after the blow).
constexpr double kRegressionTolerance = 0.10;
// A servo-driven joint may run 2% past its own limit (torque limits let
// gravity and coupling push it slightly past its target).
constexpr double kServoLimitSlack = 1.02;
// After the strike the robot stands: torso within 2 cm of its start height,
// upright within 5 degrees; the planted foot slides at most 5 mm and the
// stepped foot lands within 1 cm of its planned place.
constexpr double kStandHeight_m = 0.02;
constexpr double kStandTilt_rad = 5.0 * M_PI / 180.0;
constexpr double kStanceSlide_m = 0.005;
constexpr double kStepPlacement_m = 0.01;

Eigen::Vector3d Sole(const arena::Arena& a, int robot, const char* name) {
  return a.state(robot).kin.X_WL[static_cast<size_t>(a.model(robot).FindLink(name))].translation();
}

TEST(StepStrike, LandsStandsAndBeatsTheStationaryPunch) {
  const Scenario scenario = LoadScenario(kStepStrike);
  ASSERT_EQ(scenario.actions.size(), 1u);
  const StepStrikeAction& ss = scenario.actions[0].step_strike;
  ASSERT_TRUE(ss.lead_same);  // right hand, right foot: the left foot stays planted
  ASSERT_EQ(ss.step.stepping, planner::Side::kRight);

  Simulation sim(scenario);
  const Eigen::Vector3d left0 = Sole(sim.arena(), 0, "l_sole");
  const Eigen::Vector3d right0 = Sole(sim.arena(), 0, "r_sole");
  const double height0 = sim.arena().state(0).X_WB.translation().z();
  ASSERT_TRUE(sim.RunToEnd().ok);

  ASSERT_EQ(sim.strikes().size(), 1u);
  const StrikeRecord& s = sim.strikes()[0];
  EXPECT_EQ(s.kind, "step_strike");
  EXPECT_TRUE(s.planned) << s.plan_status << ": " << s.note;
  EXPECT_TRUE(s.hit) << "struck " << s.struck_link;
  EXPECT_EQ(s.struck_link, "head");
  EXPECT_NEAR(s.impact_impulse_W.norm(), kStepStrikeImpulse_n_s, kRegressionTolerance * kStepStrikeImpulse_n_s);
  EXPECT_NEAR(s.fist_speed_m_s, kStepStrikeFistSpeed_m_s, kRegressionTolerance * kStepStrikeFistSpeed_m_s);
  EXPECT_NEAR(s.limb_momentum_kg_m_s, kStepStrikeLimbMomentum_kg_m_s,
              kRegressionTolerance * kStepStrikeLimbMomentum_kg_m_s);
  // The body moves forward at contact: more than the arm alone carries.
  EXPECT_GT(s.body_momentum_kg_m_s, s.limb_momentum_kg_m_s);

  const arena::Arena& a = sim.arena();
  EXPECT_FALSE(a.stats(0).fell);
  EXPECT_FALSE(a.stats(1).fell);
  EXPECT_LE(a.stats(0).max_speed_ratio, kServoLimitSlack) << a.stats(0).max_speed_ratio_joint;
  // At least 2 s of standing after the strike.
  EXPECT_LT(s.t_contact_s, scenario.duration_s - 2.0);
  const arena::RobotState& end = a.state(0);
  EXPECT_NEAR(end.X_WB.translation().z(), height0, kStandHeight_m);
  EXPECT_LT(std::acos(std::min(1.0, end.X_WB.linear()(2, 2))), kStandTilt_rad);
  EXPECT_LT((Sole(a, 0, "l_sole") - left0).head<2>().norm(), kStanceSlide_m);
  const Eigen::Vector3d stepped = Sole(a, 0, "r_sole") - right0;
  EXPECT_NEAR(stepped.x(), ss.step.step_m, kStepPlacement_m);
  EXPECT_NEAR(stepped.y(), 0.0, kStepPlacement_m);

  // The stationary Bezier punch from the same start, at the same target.
  Scenario stationary = scenario;
  Action& punch = stationary.actions[0];
  punch.kind = Action::Kind::kPunch;
  punch.punch.request = ss.punch;
  Simulation still(stationary);
  ASSERT_TRUE(still.RunToEnd().ok);
  ASSERT_EQ(still.strikes().size(), 1u);
  const StrikeRecord& p = still.strikes()[0];
  ASSERT_TRUE(p.contact);
  std::printf("step-and-strike: impact %.4f N s on %s, fist %.3f m/s; stationary: impact %.4f N s on %s, fist %.3f m/s\n",
              s.impact_impulse_W.norm(), s.struck_link.c_str(), s.fist_speed_m_s, p.impact_impulse_W.norm(),
              p.struck_link.c_str(), p.fist_speed_m_s);
  EXPECT_GT(s.impact_impulse_W.norm(), p.impact_impulse_W.norm());
  EXPECT_GT(s.fist_speed_m_s, p.fist_speed_m_s);
}

// The kicks: tests/scenarios/kick_test.cc.

}  // namespace
}  // namespace naobox::scenarios
