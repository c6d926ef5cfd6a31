// The swing planner (planner/swing.h): a posture whose first touch is the
// target, every joint at its own limit on the way in, the servo limit held
// per tick, the same plan for the same seed, and a clear refusal where the
// guard covers the target.
#include <gtest/gtest.h>

#include "naobox/planner/collision.h"
#include "naobox/planner/momentum_bound.h"
#include "naobox/planner/punch.h"
#include "naobox/robots/kinematics.h"
#include "test_setup.h"

namespace naobox::planner {
namespace {

using testing::Blue;
using testing::Nao;
using testing::Pose;
using testing::RedPose;

PunchRequest SwingRequest(Target target) {
  PunchRequest request;
  request.limb = robots::LimbId::kRArm;
  request.target = target;
  request.planner = PathPlanner::kSwing;
  request.speed_limit_rad_s = robots::JointSpeedLimits(Nao(), request.max_step_deg * M_PI / 180.0 / request.tick_s,
                                                       /*use_urdf_velocity=*/true);
  return request;
}

TEST(Swing, FirstTouchIsTheTorsoWithTheJointsAtTheirLimits) {
  const PunchRequest request = SwingRequest(Target::kTorso);
  const PunchPlan plan = PlanPunch(Nao(), RedPose(), Pose("guard"), Blue(), request);
  ASSERT_EQ(plan.status, PlanStatus::kReachedTarget) << plan.message;
  ASSERT_EQ(plan.raw_waypoints.size(), 3u);  // start, wind-up, first touch
  ASSERT_EQ(plan.follow_through.size(), 1u);
  const Eigen::VectorXd& touch = plan.raw_waypoints.back();

  // At the touch, the attacking links touch blue's torso and nothing else of blue.
  CollisionScene scene(Nao(), plan.limb_links, Nao(), Blue().X_WB, Blue().q);
  scene.SetMoving(RedPose(), touch);
  EXPECT_TRUE(scene.Touches(plan.target_link));
  EXPECT_EQ(scene.FirstTouchedExcept({plan.target_link}), -1);

  // The score (the vertex speeds of the joints still driving a margin after
  // the touch) is positive and cannot pass the bound there.
  EXPECT_GT(plan.swing_bound_kg_m_s, 0.1);
  EXPECT_GT(plan.swing_momentum_kg_m_s, 0.0);
  EXPECT_LE(plan.swing_momentum_kg_m_s, plan.swing_bound_kg_m_s + 1e-12);
  robots::Kinematics kin;
  robots::ForwardKinematics(Nao(), RedPose(), touch, &kin);
  const MomentumBound bound =
      LimbMomentumBound(Nao(), kin, request.limb, plan.attack_direction_W, request.speed_limit_rad_s);
  EXPECT_NEAR(bound.bound_kg_m_s, plan.swing_bound_kg_m_s, 1e-12);

  // From the wind-up, the touch is along the vertex direction of the
  // contact posture's bound: every limb joint moved with the sign of g_j.
  const Eigen::VectorXd& windup = plan.raw_waypoints[1];
  const robots::Limb& limb = Nao().limb(request.limb);
  int along = 0;
  for (int d : limb.dofs) {
    const double moved = touch[d] - windup[d];
    if (std::abs(moved) > 1e-9) along += (moved > 0) == (bound.g[d] > 0) ? 1 : 0;
  }
  EXPECT_GE(along, static_cast<int>(limb.dofs.size()) - 1);

  // The servo limit per tick holds on every sample, to rounding.
  const auto& samples = plan.trajectory.samples;
  ASSERT_GT(samples.size(), 5u);
  for (size_t k = 1; k < samples.size(); ++k) {
    for (size_t i = 0; i < limb.dofs.size(); ++i) {
      const double step = std::abs(samples[k][static_cast<Eigen::Index>(i)] - samples[k - 1][static_cast<Eigen::Index>(i)]);
      EXPECT_LE(step, request.speed_limit_rad_s[limb.dofs[i]] * request.tick_s * (1.0 + 1e-9))
          << "sample " << k << " joint " << Nao().dof_name(limb.dofs[i]);
    }
  }
  // The swing ends where the retract starts, past the touch.
  ASSERT_LT(plan.retract_start, samples.size());
  ASSERT_GT(plan.retract_start, 0u);
}

TEST(Swing, SameSeedSamePlanAnotherSeedAnotherSearch) {
  PunchRequest request = SwingRequest(Target::kTorso);
  const PunchPlan a = PlanPunch(Nao(), RedPose(), Pose("guard"), Blue(), request);
  const PunchPlan b = PlanPunch(Nao(), RedPose(), Pose("guard"), Blue(), request);
  ASSERT_EQ(a.status, PlanStatus::kReachedTarget);
  ASSERT_EQ(a.trajectory.samples.size(), b.trajectory.samples.size());
  for (size_t k = 0; k < a.trajectory.samples.size(); ++k) {
    EXPECT_EQ(a.trajectory.samples[k], b.trajectory.samples[k]);
  }
  request.swing.seed = 7;
  const PunchPlan c = PlanPunch(Nao(), RedPose(), Pose("guard"), Blue(), request);
  if (c.ok()) {
    EXPECT_NE(c.raw_waypoints.back(), a.raw_waypoints.back());
  }
}

TEST(Swing, TheGuardCoveringTheHeadIsRefusedWithTheReason) {
  // In guard at the Table I distance every swing at the head meets blue's
  // hands (or its torso) first.
  const PunchPlan plan = PlanPunch(Nao(), RedPose(), Pose("guard"), Blue(), SwingRequest(Target::kHead));
  EXPECT_EQ(plan.status, PlanStatus::kIkStuck);
  EXPECT_NE(plan.message.find("no swing of RArm touches head first"), std::string::npos) << plan.message;
  EXPECT_TRUE(plan.trajectory.samples.empty());
}

}  // namespace
}  // namespace naobox::planner
