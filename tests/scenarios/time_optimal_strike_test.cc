// Regression on measured impact momentum for time-optimal timing (TOPP-RA,
// planner/time_optimal.h): scenarios/time_optimal.yaml's potential-field
// right round blue's guard to the body, against the same scenario with
// Bezier timing. The time-optimal strike lands on the same link with the
// same blow (stored figures) and much sooner, within the servo limit.
#include <gtest/gtest.h>

#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

const std::string kScenario = std::string(NAOBOX_SOURCE_DIR) + "/scenarios/time_optimal.yaml";

// Stored expectations, measured on this build (Release, GCC 12, x86-64).
constexpr double kImpactTopp_n_s = 0.182, kImpactBezier_n_s = 0.202;
constexpr double kContactTopp_s = 0.364, kContactBezier_s = 0.545;
// One binary gives the same bits; the tolerance covers another compiler or flags.
constexpr double kRegressionTolerance = 0.10;
constexpr double kServoLimitSlack = 1.02;  // as the other regression tests

StrikeRecord RunWith(planner::Timing timing, double* max_speed_ratio) {
  Scenario scenario = LoadScenario(kScenario);
  scenario.actions.at(0).punch.request.timing = timing;
  Simulation sim(scenario);
  EXPECT_TRUE(sim.RunToEnd().ok);
  EXPECT_FALSE(sim.arena().stats(0).fell);
  *max_speed_ratio = sim.arena().stats(0).max_speed_ratio;
  return sim.strikes().at(0);
}

TEST(TimeOptimalStrike, LandsTheSameBlowSoonerThanBezierTiming) {
  double topp_ratio = 0.0, bezier_ratio = 0.0;
  const StrikeRecord topp = RunWith(planner::Timing::kTimeOptimal, &topp_ratio);
  const StrikeRecord bezier = RunWith(planner::Timing::kBezier, &bezier_ratio);
  for (const StrikeRecord* s : {&topp, &bezier}) {
    ASSERT_TRUE(s->planned) << s->plan_status << ": " << s->note;
    EXPECT_TRUE(s->hit);
    EXPECT_EQ(s->struck_link, "torso");
  }
  EXPECT_EQ(topp.timing, "topp");
  EXPECT_NEAR(topp.impact_impulse_W.norm(), kImpactTopp_n_s, kRegressionTolerance * kImpactTopp_n_s);
  EXPECT_NEAR(bezier.impact_impulse_W.norm(), kImpactBezier_n_s, kRegressionTolerance * kImpactBezier_n_s);
  EXPECT_NEAR(topp.t_contact_s, kContactTopp_s, 0.02);
  EXPECT_NEAR(bezier.t_contact_s, kContactBezier_s, 0.02);
  // The point of it: about the same blow (0.9 of it), at least 30% sooner (0.36 s against 0.55 s).
  EXPECT_LT(topp.t_contact_s, 0.7 * bezier.t_contact_s);
  EXPECT_LE(topp_ratio, kServoLimitSlack);
  EXPECT_LE(bezier_ratio, kServoLimitSlack);
}

}  // namespace
}  // namespace naobox::scenarios
