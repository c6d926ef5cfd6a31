// ZMP preview control (Kajita et al. 2003) on the cart-table model, and the
// walk it plans for the Nao: the model's ZMP follows a step of the reference
// with the controller looking ahead; the walk keeps its planned ZMP on the
// soles, every tick within the servo limit, each foot landing at its goal.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "naobox/planner/gait.h"
#include "naobox/robots/kinematics.h"
#include "test_setup.h"

namespace naobox::planner {
namespace {

using testing::Nao;
using testing::Pose;

constexpr double kTick_s = 0.02;
constexpr double kComHeight_m = 0.26;

TEST(PreviewControl, TheZmpFollowsAStepAndTheCentreOfMassComesToRestOverIt) {
  const PreviewGains gains = ComputePreviewGains(kTick_s, kComHeight_m, 1.6);
  ASSERT_EQ(gains.Gp.size(), 80);
  // The preview gains fade with distance ahead: the far future matters little.
  EXPECT_LT(std::abs(gains.Gp[79]), 0.01 * std::abs(gains.Gp[0]));
  // 1 s at 0, then 5 cm: the centre of mass starts moving before the step
  // (it looks ahead), the ZMP ends on the reference and the CoM over it.
  std::vector<Eigen::Vector2d> ref(200, Eigen::Vector2d::Zero());
  for (size_t k = 50; k < ref.size(); ++k) ref[k] = Eigen::Vector2d(0.05, -0.03);
  const PreviewResult r = PreviewCom(gains, ref, Eigen::Vector2d::Zero());
  ASSERT_EQ(r.com.size(), ref.size());
  EXPECT_GT(r.com[49].x(), 0.001);  // before the step
  EXPECT_LT(r.com[49].x(), 0.05);
  EXPECT_NEAR(r.zmp.back().x(), 0.05, 1e-4);
  EXPECT_NEAR(r.zmp.back().y(), -0.03, 1e-4);
  EXPECT_NEAR(r.com.back().x(), 0.05, 1e-3);
  // The ZMP leaves the old reference for the new one without overshooting far.
  for (const Eigen::Vector2d& p : r.zmp) EXPECT_LT(p.x(), 0.06);
  EXPECT_THROW(ComputePreviewGains(0.0, kComHeight_m, 1.6), std::invalid_argument);
}

Eigen::Isometry3d SoleOf(const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q, robots::LimbId leg) {
  robots::Kinematics kin;
  robots::ForwardKinematics(Nao(), X_WB, q, &kin);
  return kin.X_WL[static_cast<size_t>(Nao().limb(leg).tip_link)];
}

TEST(PlanGait, WalksWithTheZmpOnTheSolesWithinTheServoLimit) {
  const Eigen::VectorXd q = Pose("guard");
  const Eigen::Isometry3d X_WB = testing::RedPose();
  const Eigen::Isometry3d left0 = SoleOf(X_WB, q, robots::LimbId::kLLeg);
  const Eigen::Isometry3d right0 = SoleOf(X_WB, q, robots::LimbId::kRLeg);
  for (const auto& [forward, turn_deg] : {std::pair{0.2, 0.0}, std::pair{0.0, 60.0}}) {
    SCOPED_TRACE(::testing::Message() << forward << " m, " << turn_deg << " deg");
    WalkDef walk;
    walk.forward_m = forward;
    walk.turn_rad = turn_deg * M_PI / 180;
    const std::vector<WalkStep> steps = PlanWalk(left0, right0, Eigen::Vector3d::UnitX(), walk);
    GaitDef def;
    const GaitPlan plan = PlanGait(Nao(), X_WB, q, steps, def);
    ASSERT_EQ(plan.status, StepStatus::kOk) << plan.message;
    EXPECT_GE(plan.min_zmp_margin_m, 0.0);
    ASSERT_EQ(plan.landed_s.size(), steps.size());
    // A step every 0.4 s once walking.
    for (size_t k = 1; k < plan.landed_s.size(); ++k) EXPECT_NEAR(plan.landed_s[k] - plan.landed_s[k - 1], 0.4, 1e-9);
    const std::vector<Eigen::VectorXd>& samples = plan.trajectory.samples;
    ASSERT_EQ(samples.size(), plan.X_WB.size());
    const double limit = 10.0 * M_PI / 180;
    for (size_t k = 1; k < samples.size(); ++k) {
      EXPECT_LE((samples[k] - samples[k - 1]).cwiseAbs().maxCoeff(), limit + 1e-9) << k;
    }
    // Each foot ends at its last goal.
    for (robots::LimbId leg : {robots::LimbId::kLLeg, robots::LimbId::kRLeg}) {
      const Side side = leg == robots::LimbId::kLLeg ? Side::kLeft : Side::kRight;
      const WalkStep& last = steps[steps.size() - (steps.back().foot == side ? 1 : 2)];
      const Eigen::Isometry3d end = SoleOf(plan.X_WB.back(), samples.back(), leg);
      EXPECT_LT((end.translation() - last.X_WSole.translation()).norm(), 1e-4);
    }
    // The centre of mass ends at rest between the feet.
    const Eigen::Vector2d between = 0.5 * (steps[steps.size() - 1].X_WSole.translation() +
                                           steps[steps.size() - 2].X_WSole.translation()).head<2>();
    EXPECT_LT((plan.com_W.back() - between).norm(), 0.03);
    EXPECT_LT((plan.com_W.back() - plan.com_W[plan.com_W.size() - 2]).norm(), 1e-3);
  }
}

// Too quick for the pendulum (the centre of mass cannot swing from sole to
// sole with the ZMP on them) or for the servos: refused, nothing to execute.
TEST(PlanGait, RefusesAWalkTooFastForThePendulumOrTheServos) {
  const Eigen::VectorXd q = Pose("guard");
  const Eigen::Isometry3d X_WB = testing::RedPose();
  WalkDef walk;
  walk.forward_m = 0.2;
  const std::vector<WalkStep> steps = PlanWalk(SoleOf(X_WB, q, robots::LimbId::kLLeg),
                                               SoleOf(X_WB, q, robots::LimbId::kRLeg), Eigen::Vector3d::UnitX(), walk);
  GaitDef fast;  // a step every 0.12 s
  fast.single_support_s = 0.1;
  fast.double_support_s = 0.02;
  const GaitPlan off = PlanGait(Nao(), X_WB, q, steps, fast);
  EXPECT_EQ(off.status, StepStatus::kOutsideSupport) << off.message;
  EXPECT_NE(off.message.find("planned ZMP"), std::string::npos) << off.message;
  EXPECT_TRUE(off.trajectory.samples.empty());
  GaitDef slow_servos;  // 1 degree per tick
  slow_servos.max_step_deg = 1.0;
  const GaitPlan too_fast = PlanGait(Nao(), X_WB, q, steps, slow_servos);
  EXPECT_EQ(too_fast.status, StepStatus::kTooFast) << too_fast.message;
  EXPECT_NE(too_fast.message.find("in one tick"), std::string::npos) << too_fast.message;
  EXPECT_TRUE(too_fast.trajectory.samples.empty());
}

}  // namespace
}  // namespace naobox::planner
