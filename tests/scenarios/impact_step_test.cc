// The impact impulse does not depend on the numerics: every bundled strike
// measured at physics steps of 1, 0.5 and 0.25 ms (10 solver iterations) and
// at 1 ms with 50 iterations (docs/measurements.md, "Independent of the step").
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"
#include "naobox/robots/robot_model.h"

namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;

// A direct blow (closing along the contact normal at kDirectFraction or more
// of the striking point's speed): the impact impulse within 10%.
constexpr double kDirectFraction = 0.6;
constexpr double kDirectTolerance = 0.10;
// A glancing blow (the fist grazes the underside of the head on its way up
// from under the guard, 50-70 degrees off the normal): the contact point
// moves by millimetres with the numerics (the whole robot's sway under the
// punch's reaction differs by up to 1 mm at 0.18 s between steps), and the
// closing speed along the normal with it (0.14-0.41 m/s). Measured spreads:
// 21% (guard.yaml) and 36% (Bezier + potential field); a 0.1 mm change of
// the start distance moves the figure by 6%.
constexpr double kGlancingTolerance = 0.40;
// A push (the report's raw timing: the fist at 0.025 m/s) is no blow: its
// "impact" is the first millinewton-seconds of the servo leaning in (0.005 to
// 0.017 N s with the numerics), held below a bound instead of compared.
constexpr double kPushClosing_m_s = 0.1;
constexpr double kPushImpact_n_s = 0.02;
// A blow on a standing leg (the low kick on the thigh), between 10 and 50
// iterations: a robot standing on both feet is a closed chain through the
// floor, whose internal torques the solver leaves unconverged at 10
// iterations; they set how close the struck leg's servos are to their torque
// limits, and so how much of the leg the blow meets (measured on the shin,
// before the kick reached the torso: 0.119-0.124 N s at 10 iterations, 0.108
// at 50; low_kick.yaml on the thigh, by hand: 0.277-0.305 at 10, 0.304 at 50).
constexpr double kStandingLegIterationsTolerance = 0.15;

struct Numerics {
  double step_s;
  int iterations;
};
constexpr Numerics kNumerics[] = {{0.001, 10}, {0.0005, 10}, {0.00025, 10}, {0.001, 50}};

struct Blow {
  bool contact = false;
  std::string struck;
  bool on_leg = false;  // the struck link is one of the opponent's legs'
  double impact_n_s = 0.0, closing_m_s = 0.0, point_speed_m_s = 0.0;
};

// Runs until every strike has landed and its impact is final (or the
// scenario ends): what follows does not change the figures compared here.
std::vector<Blow> Measure(Scenario scenario, const Numerics& n) {
  scenario.physics.step_s = n.step_s;
  scenario.physics.solver_iterations = n.iterations;
  Simulation sim(scenario);
  const double margin_s = 0.02;  // the push baseline and the impact cap, with room
  double settled_at = -1.0;
  while (!sim.done()) {
    EXPECT_TRUE(sim.Step().ok);
    const auto& strikes = sim.strikes();
    const bool all = !strikes.empty() && strikes.size() == static_cast<size_t>(std::count_if(
        scenario.actions.begin(), scenario.actions.end(), [](const Action& a) { return a.kind != Action::Kind::kPose; }));
    bool landed = all;
    for (const StrikeRecord& s : strikes) landed = landed && s.contact;
    if (landed && settled_at < 0) settled_at = sim.arena().time_s();
    if (settled_at >= 0 && sim.arena().time_s() > settled_at + margin_s) break;
  }
  std::vector<Blow> out;
  for (const StrikeRecord& s : sim.strikes()) {
    const robots::RobotModel& them = sim.arena().model(1 - s.robot);
    const int link = them.FindLink(s.struck_link);
    bool on_leg = false;
    for (robots::LimbId leg : {robots::LimbId::kLLeg, robots::LimbId::kRLeg}) {
      const auto& links = them.limb(leg).links;
      on_leg = on_leg || std::find(links.begin(), links.end(), link) != links.end();
    }
    out.push_back({s.contact, s.struck_link, on_leg, s.impact_impulse_W.norm(), s.closing_speed_m_s, s.fist_speed_m_s});
  }
  return out;
}

class ImpactStepTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ImpactStepTest, ImpactImpulseHoldsAcrossStepsAndIterations) {
  const Scenario scenario = LoadScenario(fs::path(NAOBOX_SOURCE_DIR) / "scenarios" / GetParam());
  std::vector<std::vector<Blow>> runs;
  for (const Numerics& n : kNumerics) runs.push_back(Measure(scenario, n));
  const std::vector<Blow>& base = runs.front();
  ASSERT_FALSE(base.empty());
  for (size_t i = 0; i < base.size(); ++i) {
    ASSERT_TRUE(base[i].contact) << "strike " << i;
    const bool push = base[i].closing_m_s < kPushClosing_m_s;
    const bool glancing = !push && base[i].closing_m_s < kDirectFraction * base[i].point_speed_m_s;
    // Across the steps (10 iterations), and between 10 and 50 iterations (1 ms).
    double lo = base[i].impact_n_s, hi = lo;
    for (size_t k = 0; k < runs.size(); ++k) {
      ASSERT_EQ(runs[k].size(), base.size());
      const Blow& b = runs[k][i];
      ASSERT_TRUE(b.contact) << "strike " << i << " at step " << kNumerics[k].step_s;
      EXPECT_EQ(b.struck, base[i].struck) << "strike " << i << " at step " << kNumerics[k].step_s;
      if (kNumerics[k].iterations == kNumerics[0].iterations) {
        lo = std::min(lo, b.impact_n_s);
        hi = std::max(hi, b.impact_n_s);
      } else if (!base[i].on_leg || push || glancing) {
        lo = std::min(lo, b.impact_n_s);
        hi = std::max(hi, b.impact_n_s);
      } else {
        EXPECT_NEAR(b.impact_n_s, base[i].impact_n_s, kStandingLegIterationsTolerance * base[i].impact_n_s);
      }
      std::printf("%s strike %zu (%s): step %.2f ms, %d iterations: impact %.4f N s, closing %.3f m/s\n",
                  GetParam().c_str(), i, push ? "push" : (glancing ? "glancing" : "direct"), 1e3 * kNumerics[k].step_s,
                  kNumerics[k].iterations, b.impact_n_s, b.closing_m_s);
    }
    if (push) {
      EXPECT_LT(hi, kPushImpact_n_s) << "strike " << i;
    } else {
      EXPECT_LE(hi - lo, (glancing ? kGlancingTolerance : kDirectTolerance) * hi) << "strike " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Bundled, ImpactStepTest,
                         // default.yaml's first strike is step_strike.yaml's, bit
                         // for bit; its second, blue's counter planned from where
                         // red stands after its step, reaches red's guard or stops
                         // a millimetre short of it with the numerics.
                         ::testing::Values("guard.yaml", "step_strike.yaml", "kick.yaml",
                                           "table1/straight.yaml", "table1/straight_bezier.yaml",
                                           "table1/potential_field.yaml", "table1/bezier_potential_field.yaml"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string name = param_info.param.substr(0, param_info.param.find('.'));
                           std::replace(name.begin(), name.end(), '/', '_');
                           return name;
                         });

}  // namespace
}  // namespace naobox::scenarios
