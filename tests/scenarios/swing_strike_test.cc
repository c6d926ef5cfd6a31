// Regression on measured impact momentum for the swing (planner/swing.h):
// scenarios/swing.yaml's two blows land on the torso, the first carries at
// least 70% of its limb's momentum bound at first contact, the servos hold
// their limits, and the figures match the stored ones.
#include <gtest/gtest.h>

#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

const std::string kSwing = std::string(NAOBOX_SOURCE_DIR) + "/scenarios/swing.yaml";

struct Expected {
  const char* robot;
  double impact_impulse_n_s, fist_speed_m_s, limb_momentum_kg_m_s;
};
// Stored expectations, measured on this build (Release, GCC 12, x86-64).
// Blue's blow lands while its body still moves from red's: its limb carries
// more than the bound, which holds the base still.
constexpr Expected kExpected[] = {
    {"red", 0.3389, 2.643, 0.2034},
    {"blue", 0.5402, 3.105, 0.4116},
};
// One binary gives the same bits; the tolerance covers another compiler or
// flags (the posture search compares scores, so a near tie could flip).
constexpr double kRegressionTolerance = 0.10;
constexpr double kLeastPercentOfBound = 70.0;  // issue 11's goal for a stationary arm strike
constexpr double kServoLimitSlack = 1.02;      // as the other regression tests

TEST(SwingStrike, BothBlowsLandOnTheTorsoNearTheMomentumBound) {
  Simulation sim(LoadScenario(kSwing));
  ASSERT_TRUE(sim.RunToEnd().ok);
  ASSERT_EQ(sim.strikes().size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const StrikeRecord& s = sim.strikes()[i];
    const Expected& e = kExpected[i];
    SCOPED_TRACE(e.robot);
    EXPECT_EQ(s.planner, "swing");
    EXPECT_EQ(s.timing, "speed_limit");
    ASSERT_TRUE(s.planned) << s.plan_status << ": " << s.note;
    EXPECT_TRUE(s.hit);
    EXPECT_EQ(s.struck_link, "torso");
    EXPECT_NEAR(s.impact_impulse_W.norm(), e.impact_impulse_n_s, kRegressionTolerance * e.impact_impulse_n_s);
    EXPECT_NEAR(s.fist_speed_m_s, e.fist_speed_m_s, kRegressionTolerance * e.fist_speed_m_s);
    EXPECT_NEAR(s.limb_momentum_kg_m_s, e.limb_momentum_kg_m_s, kRegressionTolerance * e.limb_momentum_kg_m_s);
  }
  const StrikeRecord& red = sim.strikes()[0];
  ASSERT_GT(red.limb_momentum_bound_kg_m_s, 0.0);
  EXPECT_GE(100.0 * red.limb_momentum_kg_m_s / red.limb_momentum_bound_kg_m_s, kLeastPercentOfBound);
  const arena::Arena& a = sim.arena();
  for (int r = 0; r < 2; ++r) {
    EXPECT_FALSE(a.stats(r).fell);
    EXPECT_LE(a.stats(r).max_speed_ratio, kServoLimitSlack) << a.stats(r).max_speed_ratio_joint;
  }
}

// scenarios/step_swing.yaml: the swing thrown during a 6 cm step from 0.30 m
// against the stationary swing from the same start (1.46 times it) and the
// best stationary swing at the body (0.28 m, over 0.26-0.30 m; 1.03 times
// it): docs/results.md, "Step-and-strike with the swing".
TEST(SwingStrike, AStepAddsToTheSwingFromTheSameStart) {
  constexpr double kStepSwing_n_s = 0.585, kSameStartSwing_n_s = 0.401, kBestStationarySwing_n_s = 0.568;
  Scenario step = LoadScenario(std::string(NAOBOX_SOURCE_DIR) + "/scenarios/step_swing.yaml");
  Simulation step_sim(step);
  ASSERT_TRUE(step_sim.RunToEnd().ok);
  ASSERT_EQ(step_sim.strikes().size(), 1u);
  const StrikeRecord& s = step_sim.strikes()[0];
  ASSERT_TRUE(s.planned) << s.plan_status << ": " << s.note;
  EXPECT_EQ(s.struck_link, "torso");
  EXPECT_NEAR(s.impact_impulse_W.norm(), kStepSwing_n_s, kRegressionTolerance * kStepSwing_n_s);
  EXPECT_FALSE(step_sim.arena().stats(0).fell);
  EXPECT_LE(step_sim.arena().stats(0).max_speed_ratio, kServoLimitSlack);

  // The same swing without the step, from the same start.
  Scenario still = step;
  Action& a = still.actions.at(0);
  a.kind = Action::Kind::kPunch;
  a.punch.request = a.step_strike.punch;
  Simulation still_sim(still);
  ASSERT_TRUE(still_sim.RunToEnd().ok);
  const StrikeRecord& same_start = still_sim.strikes().at(0);
  EXPECT_EQ(same_start.struck_link, "torso");
  EXPECT_NEAR(same_start.impact_impulse_W.norm(), kSameStartSwing_n_s, kRegressionTolerance * kSameStartSwing_n_s);
  EXPECT_GT(s.impact_impulse_W.norm(), 1.3 * same_start.impact_impulse_W.norm());

  // From 0.28 m, the best stationary swing at the body.
  still.distance_m = 0.28;
  Simulation near_sim(still);
  ASSERT_TRUE(near_sim.RunToEnd().ok);
  const StrikeRecord& n = near_sim.strikes().at(0);
  EXPECT_EQ(n.struck_link, "torso");
  EXPECT_NEAR(n.impact_impulse_W.norm(), kBestStationarySwing_n_s, kRegressionTolerance * kBestStationarySwing_n_s);
}

}  // namespace
}  // namespace naobox::scenarios
