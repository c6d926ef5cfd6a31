// Regression on measured impact momentum for the two ways a strike round
// blue's guard to the body gets there sooner than the report's planner:
// time-optimal timing (TOPP-RA, planner/time_optimal.h;
// scenarios/time_optimal.yaml) and the report's adaptive IK step
// (PunchRequest::adaptive_step_max_m; scenarios/adaptive_step.yaml), each
// against the same punch with Bezier timing and the fixed 0.5 mm step. Each
// lands on the same link with about the same blow (stored figures) and much
// sooner, within the servo limit.
#include <functional>

#include <gtest/gtest.h>

#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

// One binary gives the same bits; the tolerance covers another compiler or flags.
constexpr double kRegressionTolerance = 0.10;
constexpr double kContactTolerance_s = 0.02;
constexpr double kServoLimitSlack = 1.02;  // as the other regression tests

// The scenario's first strike with its punch request changed by `change`;
// checks the run and the servo limit on the way.
StrikeRecord FirstStrike(const char* scenario_file, const std::function<void(planner::PunchRequest*)>& change) {
  Scenario scenario = LoadScenario(std::string(NAOBOX_SOURCE_DIR) + "/scenarios/" + scenario_file);
  change(&scenario.actions.at(0).punch.request);
  Simulation sim(scenario);
  EXPECT_TRUE(sim.RunToEnd().ok);
  EXPECT_FALSE(sim.arena().stats(0).fell);
  EXPECT_LE(sim.arena().stats(0).max_speed_ratio, kServoLimitSlack);
  const StrikeRecord strike = sim.strikes().at(0);
  EXPECT_TRUE(strike.planned) << strike.plan_status << ": " << strike.note;
  EXPECT_TRUE(strike.hit);
  EXPECT_EQ(strike.struck_link, "torso");
  return strike;
}

void ExpectStrike(const StrikeRecord& s, double impact_n_s, double contact_s, int feature_waypoints) {
  EXPECT_NEAR(s.impact_impulse_W.norm(), impact_n_s, kRegressionTolerance * impact_n_s);
  EXPECT_NEAR(s.t_contact_s, contact_s, kContactTolerance_s);
  EXPECT_EQ(s.feature_waypoints, feature_waypoints);
}

// Stored expectations, measured on this build (Release, GCC 12, x86-64).
// The report's planner on this path: Bezier timing, the fixed step.
constexpr double kBezierImpact_n_s = 0.202, kBezierContact_s = 0.545;
constexpr int kFixedStepFeatureWaypoints = 19;

TEST(FastStrike, TimeOptimalTimingLandsNearlyTheSameBlowSooner) {
  const StrikeRecord topp = FirstStrike("time_optimal.yaml", [](planner::PunchRequest*) {});
  const StrikeRecord bezier = FirstStrike("time_optimal.yaml", [](planner::PunchRequest* r) {
    r->timing = planner::Timing::kBezier;
  });
  EXPECT_EQ(topp.timing, "topp");
  ExpectStrike(topp, 0.220, 0.199, kFixedStepFeatureWaypoints);
  ExpectStrike(bezier, kBezierImpact_n_s, kBezierContact_s, kFixedStepFeatureWaypoints);
  // The point of it: as hard a blow (1.09 times), in under half the time
  // (0.20 s against 0.55 s): Bezier's curve A stops at each of the 18 inner
  // waypoints, the time-optimal timing turns them at speed.
  EXPECT_GT(topp.impact_impulse_W.norm(), 0.9 * bezier.impact_impulse_W.norm());
  EXPECT_LT(topp.t_contact_s, 0.5 * bezier.t_contact_s);
}

TEST(FastStrike, AdaptiveStepsLandTheSameBlowInHalfTheTime) {
  const StrikeRecord adaptive = FirstStrike("adaptive_step.yaml", [](planner::PunchRequest*) {});
  const StrikeRecord fixed = FirstStrike("adaptive_step.yaml", [](planner::PunchRequest* r) {
    r->adaptive_step_max_m = 0.0;
  });
  ExpectStrike(adaptive, 0.203, 0.265, 5);
  ExpectStrike(fixed, kBezierImpact_n_s, kBezierContact_s, kFixedStepFeatureWaypoints);
  EXPECT_LT(adaptive.t_contact_s, 0.6 * fixed.t_contact_s);
}

}  // namespace
}  // namespace naobox::scenarios
