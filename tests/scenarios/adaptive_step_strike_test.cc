// Regression on measured impact momentum for the report's adaptive IK step
// (PunchRequest::adaptive_step_max_m): scenarios/adaptive_step.yaml's
// potential-field right round blue's guard to the body, against the same
// punch with the report's fixed 0.5 mm step. Fewer feature waypoints, the
// same blow (stored figures), landing in half the time, within the servo limit.
#include <gtest/gtest.h>

#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

const std::string kScenario = std::string(NAOBOX_SOURCE_DIR) + "/scenarios/adaptive_step.yaml";

// Stored expectations, measured on this build (Release, GCC 12, x86-64).
constexpr double kImpactAdaptive_n_s = 0.203, kImpactFixed_n_s = 0.202;
constexpr double kContactAdaptive_s = 0.265, kContactFixed_s = 0.545;
constexpr int kFeatureWaypointsAdaptive = 5, kFeatureWaypointsFixed = 19;
// One binary gives the same bits; the tolerance covers another compiler or flags.
constexpr double kRegressionTolerance = 0.10;
constexpr double kServoLimitSlack = 1.02;  // as the other regression tests

StrikeRecord RunWith(double adaptive_step_m, double* max_speed_ratio) {
  Scenario scenario = LoadScenario(kScenario);
  scenario.actions.at(0).punch.request.adaptive_step_max_m = adaptive_step_m;
  Simulation sim(scenario);
  EXPECT_TRUE(sim.RunToEnd().ok);
  EXPECT_FALSE(sim.arena().stats(0).fell);
  *max_speed_ratio = sim.arena().stats(0).max_speed_ratio;
  return sim.strikes().at(0);
}

TEST(AdaptiveStepStrike, LandsTheSameBlowInHalfTheTime) {
  double adaptive_ratio = 0.0, fixed_ratio = 0.0;
  const StrikeRecord adaptive = RunWith(0.004, &adaptive_ratio);
  const StrikeRecord fixed = RunWith(0.0, &fixed_ratio);
  for (const StrikeRecord* s : {&adaptive, &fixed}) {
    ASSERT_TRUE(s->planned) << s->plan_status << ": " << s->note;
    EXPECT_TRUE(s->hit);
    EXPECT_EQ(s->struck_link, "torso");
  }
  EXPECT_EQ(adaptive.feature_waypoints, kFeatureWaypointsAdaptive);
  EXPECT_EQ(fixed.feature_waypoints, kFeatureWaypointsFixed);
  EXPECT_NEAR(adaptive.impact_impulse_W.norm(), kImpactAdaptive_n_s, kRegressionTolerance * kImpactAdaptive_n_s);
  EXPECT_NEAR(fixed.impact_impulse_W.norm(), kImpactFixed_n_s, kRegressionTolerance * kImpactFixed_n_s);
  EXPECT_NEAR(adaptive.t_contact_s, kContactAdaptive_s, 0.02);
  EXPECT_NEAR(fixed.t_contact_s, kContactFixed_s, 0.02);
  EXPECT_LT(adaptive.t_contact_s, 0.6 * fixed.t_contact_s);
  EXPECT_LE(adaptive_ratio, kServoLimitSlack);
  EXPECT_LE(fixed_ratio, kServoLimitSlack);
}

}  // namespace
}  // namespace naobox::scenarios
