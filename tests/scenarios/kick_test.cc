// The kicks in physics, against stored figures: scenarios/kick.yaml lands
// the foot on blue's torso over its guard's bent knees, scenarios/low_kick.yaml
// on blue's thigh in line with the kicking leg. Each time the stance sole
// stays flat and in place, the kicker stands 2 s after the blow and ends on
// both flat soles, upright, and every joint stays within the servo limit.
// A jittered start that the open-loop kick misses and falls from lands on
// the torso, the kicker up, with the balance on the stance foot.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "naobox/planner/whole_body.h"
#include "naobox/robots/kinematics.h"
#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

const std::string kKick = std::string(NAOBOX_SOURCE_DIR) + "/scenarios/kick.yaml";
const std::string kLowKick = std::string(NAOBOX_SOURCE_DIR) + "/scenarios/low_kick.yaml";

// Stored expectations, measured on this build (Release, GCC 12, x86-64).
struct Expected {
  const char* struck_link;
  double t_contact_s;
  double impact_n_s;      // the impact impulse on the opponent
  double foot_speed_m_s;  // the striking point (the sole frame) at contact
  double limb_momentum_kg_m_s;
};
constexpr Expected kTorsoKick = {"torso", 2.565, 0.4032, 0.7396, 0.1994};
constexpr Expected kThighKick = {"l_thigh", 2.549, 0.2962, 0.6398, 0.2208};
// The physics is bit-identical for one binary; the tolerance covers another
// compiler or flags, whose 1e-15 differences grow through a 2.4 s one-legged
// motion (across physics steps of 1, 0.5 and 0.25 ms and 50 solver
// iterations the impact impulse took 0.400-0.419 N s, the low kick's
// 0.286-0.296).
constexpr double kRegressionTolerance = 0.10;
constexpr double kContactTolerance_s = 0.02;
// Well above a push (the kick that met blue's shin gave 0.12 N s): a blow.
constexpr double kMinImpact_n_s = 0.25;
// The stance sole stays flat and in place from the weight shift to the end
// (its frame within 1 mm of the floor, sliding at most 3 mm).
constexpr double kSoleLift_m = 0.001;
constexpr double kStanceSlide_m = 0.003;
// The kicking sole's frame this high: the foot is in the air.
constexpr double kAirborne_m = 0.005;
// On one foot the CoM and the capture point stay this far inside the
// stance sole (measured: 2.5 and 2.1 cm for the kick, 2.8 and 2.3 for the
// low kick; the plan's own bound is 5 mm).
constexpr double kMinComMargin_m = 0.015;
constexpr double kMinCaptureMargin_m = 0.01;
// 2 s after the blow the kicker stands on the stance sole, the torso within
// 8 degrees of vertical: the kick's 20-degree lean back is still being
// undone as the kicking foot comes down (5.6 degrees measured). At the end,
// 0.4 s after the motion, both soles are flat and the torso within 1 degree.
constexpr double kStandAfter_s = 2.0;
constexpr double kTiltAfter_deg = 8.0;
constexpr double kFinalTilt_deg = 1.0;
// A servo-driven joint may run 2% past its own limit (report servo.within_limit).
constexpr double kServoLimitSlack = 1.02;
// The jittered kick with the balance on: the torso well short of a fall
// (60 degrees; measured 25), the balance on the stance foot for most of the
// 2.7 s kick (at 50 ticks a second).
constexpr double kJitterMaxTilt_deg = 40.0;
constexpr long long kJitterMinKickTicks = 100;

double TiltDeg(const Eigen::Isometry3d& X_WB) {
  return std::acos(std::clamp(X_WB.linear()(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
}

void CheckKick(const std::string& file, const char* target, const Expected& e) {
  Simulation sim(LoadScenario(file));
  const robots::RobotModel& model = sim.arena().model(0);
  const size_t stance = static_cast<size_t>(model.limb(robots::LimbId::kLLeg).tip_link);
  const size_t kicking = static_cast<size_t>(model.limb(robots::LimbId::kRLeg).tip_link);
  const Eigen::Vector3d stance0 = sim.arena().state(0).kin.X_WL[stance].translation();
  double tilt_after = -1.0, stance_lift_after = -1.0, stance_lift = 0.0, stance_slide = 0.0;
  // With the kicking foot in the air: how far inside the stance sole the
  // CoM and the capture point (CoM + v / omega, Pratt et al. 2006) stay.
  double com_margin = 1e9, capture_margin = 1e9;
  std::vector<int> links(model.links().size());
  for (size_t i = 0; i < links.size(); ++i) links[i] = static_cast<int>(i);
  while (!sim.done()) {
    ASSERT_TRUE(sim.Step().ok);
    const arena::RobotState& red = sim.arena().state(0);
    const Eigen::Vector3d p = red.kin.X_WL[stance].translation();
    stance_lift = std::max(stance_lift, std::abs(p.z()));
    stance_slide = std::max(stance_slide, (p - stance0).head<2>().norm());
    if (red.kin.X_WL[kicking].translation().z() > kAirborne_m) {
      const Eigen::Vector3d com = robots::CenterOfMass(model, red.kin);
      const Eigen::Vector3d v =
          robots::LinearMomentum(model, red.kin, links, red.v_WB, red.w_WB, red.qdot) / model.total_mass_kg();
      const Eigen::Vector2d capture = com.head<2>() + v.head<2>() / std::sqrt(9.81 / (com.z() - p.z()));
      const std::vector<Eigen::Isometry3d> X_WS = {red.kin.X_WL[stance]};
      com_margin = std::min(com_margin, planner::SupportMargin(model, {planner::Side::kLeft}, X_WS, com.head<2>()));
      capture_margin = std::min(capture_margin, planner::SupportMargin(model, {planner::Side::kLeft}, X_WS, capture));
    }
    const auto& strikes = sim.strikes();
    if (tilt_after >= 0.0 || strikes.empty() || !strikes[0].contact) continue;
    if (sim.arena().time_s() < strikes[0].t_contact_s + kStandAfter_s) continue;
    tilt_after = TiltDeg(red.X_WB);
    stance_lift_after = std::abs(p.z());
  }
  ASSERT_EQ(sim.strikes().size(), 1u);
  const StrikeRecord& k = sim.strikes()[0];
  ASSERT_TRUE(k.planned) << k.plan_status << ": " << k.note;
  ASSERT_TRUE(k.contact);
  const arena::RobotState& red = sim.arena().state(0);
  const double final_tilt = TiltDeg(red.X_WB);
  const double final_lift = std::max(std::abs(red.kin.X_WL[stance].translation().z()),
                                     std::abs(red.kin.X_WL[kicking].translation().z()));
  std::printf("%s: %s at %.3f s, impact %.4f N s, foot %.3f m/s, limb %.4f kg m/s; stance sole within %.4f m "
              "of the floor, slid %.4f m; on one foot the CoM at least %.4f m inside it, the capture point %.4f m; "
              "2 s later tilt %.2f deg; at the end tilt %.2f deg, soles within %.4f m\n",
              file.c_str(), k.struck_link.c_str(), k.t_contact_s, k.impact_impulse_W.norm(), k.fist_speed_m_s,
              k.limb_momentum_kg_m_s, stance_lift, stance_slide, com_margin, capture_margin, tilt_after, final_tilt,
              final_lift);
  EXPECT_EQ(k.limb, "RLeg");
  EXPECT_EQ(k.target, target);
  EXPECT_EQ(k.struck_link, e.struck_link);
  EXPECT_TRUE(k.hit);
  EXPECT_NEAR(k.t_contact_s, e.t_contact_s, kContactTolerance_s);
  EXPECT_GT(k.impact_impulse_W.norm(), kMinImpact_n_s);
  EXPECT_NEAR(k.impact_impulse_W.norm(), e.impact_n_s, kRegressionTolerance * e.impact_n_s);
  EXPECT_NEAR(k.fist_speed_m_s, e.foot_speed_m_s, kRegressionTolerance * e.foot_speed_m_s);
  EXPECT_NEAR(k.limb_momentum_kg_m_s, e.limb_momentum_kg_m_s, kRegressionTolerance * e.limb_momentum_kg_m_s);
  EXPECT_GT(com_margin, kMinComMargin_m);
  EXPECT_GT(capture_margin, kMinCaptureMargin_m);
  EXPECT_LT(stance_lift, kSoleLift_m);
  EXPECT_LT(stance_slide, kStanceSlide_m);
  ASSERT_GE(tilt_after, 0.0) << "the run ended before " << kStandAfter_s << " s after the blow";
  EXPECT_LT(tilt_after, kTiltAfter_deg);
  EXPECT_LT(stance_lift_after, kSoleLift_m);
  EXPECT_LT(final_tilt, kFinalTilt_deg);
  EXPECT_LT(final_lift, kSoleLift_m);
  EXPECT_FALSE(sim.arena().stats(0).fell);
  EXPECT_FALSE(sim.arena().stats(1).fell);
  for (int r = 0; r < 2; ++r) {
    EXPECT_LE(sim.arena().stats(r).max_speed_ratio, kServoLimitSlack) << sim.arena().stats(r).max_speed_ratio_joint;
  }
}

TEST(Kick, PlansRunsAndTheKickerStands) {
  // The torso kick: the heel rises over blue's bent knees onto the torso.
  CheckKick(kKick, "torso", kTorsoKick);
}

TEST(Kick, TheLowKickLandsOnTheThighInLine) {
  // Red's right leg faces blue's left: the low kick lands on blue's l_thigh.
  CheckKick(kLowKick, "thigh", kThighKick);
}

// A jittered start (start_jitter: 5 mm and 0.5 degrees, seed 9) that the
// open-loop kick misses: the kicker sways past 60 degrees (falls) and the
// foot drops onto blue's thigh. With robots.red.balance the stance foot's
// balance lands it on the torso and the kicker stays up.
std::string JitteredKick(bool balance) {
  return std::string("name: kick_jitter_9\nduration_s: 4.0\nseed: 9\n"
                     "start_jitter: {distance_m: 0.005, joints_deg: 0.5}\n"
                     "robots:\n  distance_m: 0.34\n  red: {pose: guard") +
         (balance ? ", balance: true" : "") +
         "}\n  blue: {pose: guard}\n"
         "actions:\n  - at_s: 0.2\n    robot: red\n    kick: {limb: RLeg, target: torso, timing: bezier}\n";
}

struct JitterRun {
  std::string struck_link;
  bool hit = false, fell = false;
  double impact_n_s = 0.0, max_tilt_deg = 0.0, max_speed_ratio = 0.0;
  double kick_max_lean_deg = 0.0;
  long long kick_ticks = 0;
};

JitterRun RunJittered(bool balance) {
  Simulation sim(ParseScenario(JitteredKick(balance), kKick));
  while (!sim.done()) {
    if (!sim.Step().ok) break;
  }
  JitterRun run;
  EXPECT_EQ(sim.strikes().size(), 1u);
  if (sim.strikes().empty()) return run;
  const StrikeRecord& k = sim.strikes()[0];
  run.struck_link = k.struck_link;
  run.hit = k.hit;
  run.impact_n_s = k.impact_impulse_W.norm();
  run.fell = sim.arena().stats(0).fell;
  run.max_tilt_deg = sim.arena().stats(0).max_tilt_rad * 180.0 / M_PI;
  run.max_speed_ratio = std::max(sim.arena().stats(0).max_speed_ratio, sim.arena().stats(1).max_speed_ratio);
  if (balance) {
    const nlohmann::json report = nlohmann::json::parse(sim.ReportJson());
    run.kick_ticks = report["robots"]["red"]["balance"]["kick_ticks"].get<long long>();
    run.kick_max_lean_deg = report["robots"]["red"]["balance"]["kick_max_lean_deg"].get<double>();
  }
  std::printf("seed 9, balance %s: %s (hit %d) impact %.4f N s, red fell %d, max tilt %.1f deg, "
              "kick ticks %lld, max lean %.2f deg, max speed ratio %.4f\n",
              balance ? "on" : "off", run.struck_link.c_str(), run.hit, run.impact_n_s, run.fell, run.max_tilt_deg,
              run.kick_ticks, run.kick_max_lean_deg, run.max_speed_ratio);
  return run;
}

TEST(Kick, OpenLoopAJitteredStartFallsAndMisses) {
  // Measured: r_thigh, red falls (max tilt 112 degrees).
  const JitterRun off = RunJittered(false);
  EXPECT_NE(off.struck_link, "torso");
  EXPECT_TRUE(off.fell);
  EXPECT_GT(off.max_tilt_deg, 60.0);
}

TEST(Kick, TheStanceFootBalanceLandsAJitteredStartAndStands) {
  // Measured: torso, 0.4 N s, red up (max tilt 25 degrees, the kick's own
  // 20-degree lean back and its sway); the balance ran on one foot for the
  // whole kick. Tolerances: the impact within the torso kick's regression
  // band of a blow, the tilt well short of a fall (60 degrees).
  const JitterRun on = RunJittered(true);
  EXPECT_EQ(on.struck_link, "torso");
  EXPECT_TRUE(on.hit);
  EXPECT_FALSE(on.fell);
  EXPECT_LT(on.max_tilt_deg, kJitterMaxTilt_deg);
  EXPECT_GT(on.impact_n_s, kMinImpact_n_s);
  EXPECT_GT(on.kick_ticks, kJitterMinKickTicks);
  EXPECT_LE(on.kick_max_lean_deg, 10.0 + 1e-9);
  EXPECT_LE(on.max_speed_ratio, kServoLimitSlack);
}

}  // namespace
}  // namespace naobox::scenarios
