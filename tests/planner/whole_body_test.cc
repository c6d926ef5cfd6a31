// The whole-body planner: leg IK with a planted foot, step and kick plans.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "naobox/planner/whole_body.h"
#include "test_setup.h"

namespace naobox::planner {
namespace {

using testing::Nao;
using testing::Pose;

// The IK's own acceptance (0.1 mm, 0.1 mrad) with room for the last step.
constexpr double kIkTolerance = 1e-6;
// The servo limit per tick, 10 degrees, with rounding slack.
constexpr double kMaxStep_rad = 10.0 * M_PI / 180.0 + 1e-9;

Eigen::Isometry3d SolePose(const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q, const char* sole) {
  robots::Kinematics kin;
  robots::ForwardKinematics(Nao(), X_WB, q, &kin);
  return kin.X_WL[static_cast<size_t>(Nao().FindLink(sole))];
}

double AngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle();
}

// Central differences of 1e-6 rad: truncation error ~1e-12, rounding
// ~1e-10 on positions of order 0.3 m.
constexpr double kFdStep_rad = 1e-6;
constexpr double kFdTolerance = 1e-7;

// Rotation from a to b as a rotation vector (world), for small rotations.
Eigen::Vector3d RotationVector(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::AngleAxisd aa(b * a.transpose());
  return aa.angle() * aa.axis();
}

// Largest error, over every dof column, of each planted Jacobian against
// central differences of the re-rooted forward kinematics (TorsoFromStance,
// then ForwardKinematics from that torso): the other sole's origin velocity
// and angular velocity (rotation vector of R(q+h) R(q-h)^T over 2h), the
// torso's angular velocity, the CoM velocity. The stance sole is planted at
// X_WF times where it is with the torso at the origin.
struct PlantedFdErrors {
  double swing_linear = 0.0, swing_angular = 0.0, com_linear = 0.0, torso_angular = 0.0;
  std::string worst;  // "com_linear, RHipRoll": the largest of the four, and its dof
  double Largest() const { return std::max({swing_linear, swing_angular, com_linear, torso_angular}); }
};

PlantedFdErrors PlantedJacobianFdErrors(const Eigen::VectorXd& q, Side stance,
                                        const Eigen::Isometry3d& X_WF = Eigen::Isometry3d::Identity()) {
  const char* swing_sole = stance == Side::kLeft ? "r_sole" : "l_sole";
  const char* stance_sole = stance == Side::kLeft ? "l_sole" : "r_sole";
  const Eigen::Isometry3d X_WS = X_WF * SolePose(Eigen::Isometry3d::Identity(), q, stance_sole);
  auto state = [&](const Eigen::VectorXd& qq, robots::Kinematics* kin) {
    robots::ForwardKinematics(Nao(), TorsoFromStance(Nao(), qq, stance, X_WS), qq, kin);
  };
  robots::Kinematics kin;
  state(q, &kin);
  const StanceJacobians J = PlantedJacobians(Nao(), kin, stance);
  const auto swing = static_cast<size_t>(Nao().FindLink(swing_sole));
  const size_t torso = 0;  // the root link
  PlantedFdErrors e;
  auto record = [&](double* largest, double err, const char* what, int d) {
    if (err > e.Largest()) e.worst = std::string(what) + ", " + Nao().dof_name(d);
    *largest = std::max(*largest, err);
  };
  for (int d = 0; d < Nao().num_dofs(); ++d) {
    Eigen::VectorXd plus = q, minus = q;
    plus[d] += kFdStep_rad;
    minus[d] -= kFdStep_rad;
    robots::Kinematics kp, km;
    state(plus, &kp);
    state(minus, &km);
    const double h2 = 2.0 * kFdStep_rad;
    const Eigen::Vector3d v_swing = (kp.X_WL[swing].translation() - km.X_WL[swing].translation()) / h2;
    const Eigen::Vector3d w_swing = RotationVector(km.X_WL[swing].linear(), kp.X_WL[swing].linear()) / h2;
    const Eigen::Vector3d w_torso = RotationVector(km.X_WL[torso].linear(), kp.X_WL[torso].linear()) / h2;
    const Eigen::Vector3d v_com = (robots::CenterOfMass(Nao(), kp) - robots::CenterOfMass(Nao(), km)) / h2;
    record(&e.swing_linear, (J.swing_linear.col(d) - v_swing).norm(), "swing_linear", d);
    record(&e.swing_angular, (J.swing_angular.col(d) - w_swing).norm(), "swing_angular", d);
    record(&e.torso_angular, (J.torso_angular.col(d) - w_torso).norm(), "torso_angular", d);
    record(&e.com_linear, (J.com_linear.col(d) - v_com).norm(), "com_linear", d);
  }
  return e;
}

TEST(PlantedJacobians, MatchFiniteDifferencesWithTheStanceSoleFixed) {
  // A pose with every leg joint away from zero, so that no column is trivial.
  Eigen::VectorXd q = Pose("guard");
  for (const char* j : {"LHipYawPitch", "LHipRoll", "RHipRoll", "LAnkleRoll", "RAnkleRoll"}) q[Nao().FindDof(j)] += 0.1;
  robots::ApplyMimic(Nao(), &q);
  for (Side stance : {Side::kLeft, Side::kRight}) {
    const PlantedFdErrors e = PlantedJacobianFdErrors(q, stance);
    EXPECT_LT(e.swing_linear, kFdTolerance) << e.worst;
    EXPECT_LT(e.swing_angular, kFdTolerance) << e.worst;
    EXPECT_LT(e.torso_angular, kFdTolerance) << e.worst;
    EXPECT_LT(e.com_linear, kFdTolerance) << e.worst;
  }
}

// Guard + fixed pseudo-random offsets of up to 0.4 rad on every dof (arms and
// head too: they move the CoM), kept 0.01 rad inside the joint limits, mimic
// applied. Raw mt19937 output is fixed by the standard, unlike its
// distributions, so the configuration is the same everywhere.
Eigen::VectorXd PerturbedGuard() {
  std::mt19937 rng(20261215u);
  Eigen::VectorXd q = Pose("guard");
  for (int d = 0; d < Nao().num_dofs(); ++d) {
    const double u = static_cast<double>(rng()) / 4294967296.0;  // [0, 1)
    const robots::Joint& j = Nao().dof_joint(d);
    q[d] = std::clamp(q[d] + 0.4 * (2.0 * u - 1.0), j.lower_rad + 0.01, j.upper_rad - 0.01);
  }
  robots::ApplyMimic(Nao(), &q);
  return q;
}

TEST(PlantedJacobians, MatchFiniteDifferencesInGuardStandAndAPerturbedPose) {
  // The stance sole planted away from the origin, yawed, so that the world
  // frame is neither the torso's nor the sole's.
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();
  X_WF.translation() << 0.3, -0.2, 0.05;
  X_WF.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const std::vector<std::pair<const char*, Eigen::VectorXd>> configurations = {
      {"guard", Pose("guard")}, {"stand", Pose("stand")}, {"perturbed guard", PerturbedGuard()}};
  // Measured (h = 1e-6, printed below): largest column error 1.5e-10 (perturbed
  // guard, left stance, swing_angular, LKneePitch); guard and stand at most
  // 8.2e-11. kFdTolerance (1e-7) leaves a factor of ~600.
  double largest = 0.0;
  for (const auto& [name, q] : configurations) {
    for (Side stance : {Side::kLeft, Side::kRight}) {
      const PlantedFdErrors e = PlantedJacobianFdErrors(q, stance, X_WF);
      const char* side = stance == Side::kLeft ? "left" : "right";
      std::printf("%s, %s stance: largest column error swing_linear %.2e swing_angular %.2e "
                  "torso_angular %.2e com_linear %.2e (worst: %s)\n",
                  name, side, e.swing_linear, e.swing_angular, e.torso_angular, e.com_linear, e.worst.c_str());
      EXPECT_LT(e.swing_linear, kFdTolerance) << name << ", " << side << " stance: " << e.worst;
      EXPECT_LT(e.swing_angular, kFdTolerance) << name << ", " << side << " stance: " << e.worst;
      EXPECT_LT(e.torso_angular, kFdTolerance) << name << ", " << side << " stance: " << e.worst;
      EXPECT_LT(e.com_linear, kFdTolerance) << name << ", " << side << " stance: " << e.worst;
      largest = std::max(largest, e.Largest());
    }
  }
  std::printf("planted Jacobians vs central differences: largest error %.2e\n", largest);
}

TEST(WholeBodyIk, ShiftsTheCentreOfMassWithBothSolesPlantedAndFlat) {
  const Eigen::VectorXd q = Pose("guard");
  const robots::Kinematics kin = robots::ForwardKinematics(Nao(), q);
  WholeBodyGoal goal;
  goal.stance = Side::kLeft;
  goal.X_WStance = kin.X_WL[static_cast<size_t>(Nao().FindLink("l_sole"))];
  goal.X_WSwing = kin.X_WL[static_cast<size_t>(Nao().FindLink("r_sole"))];
  goal.com_xy_W = robots::CenterOfMass(Nao(), kin).head<2>() + Eigen::Vector2d(0.005, 0.03);
  const WholeBodyIkResult r = SolveWholeBody(Nao(), goal, q);
  ASSERT_TRUE(r.converged) << r.Describe();
  // Newton-like convergence means the re-rooted Jacobians are right.
  EXPECT_LE(r.iterations, 6);
  robots::Kinematics out;
  robots::ForwardKinematics(Nao(), r.X_WB, r.q, &out);
  EXPECT_LT((robots::CenterOfMass(Nao(), out).head<2>() - goal.com_xy_W).norm(), kIkTolerance);
  const Eigen::Isometry3d left = SolePose(r.X_WB, r.q, "l_sole");
  const Eigen::Isometry3d right = SolePose(r.X_WB, r.q, "r_sole");
  EXPECT_LT((left.translation() - goal.X_WStance.translation()).norm(), 1e-12);  // by construction
  EXPECT_LT((right.translation() - goal.X_WSwing.translation()).norm(), kIkTolerance);
  EXPECT_LT(AngleBetween(right.linear(), goal.X_WSwing.linear()), kIkTolerance);
  EXPECT_LT(std::acos(std::min(1.0, r.X_WB.linear()(2, 2))), kIkTolerance);  // torso upright
  EXPECT_EQ(r.q[Nao().FindDof("RHipYawPitch")], r.q[Nao().FindDof("LHipYawPitch")]);
  // Arms and head are not the IK's: untouched.
  for (int d : Nao().limb(robots::LimbId::kRArm).dofs) EXPECT_EQ(r.q[d], q[d]);
}

TEST(WholeBodyIk, ReportsWhatStopsIt) {
  // A CoM goal far outside the feet cannot be met: a residual and the joints
  // on their limits, not an exception.
  const Eigen::VectorXd q = Pose("guard");
  const robots::Kinematics kin = robots::ForwardKinematics(Nao(), q);
  WholeBodyGoal goal;
  goal.X_WStance = kin.X_WL[static_cast<size_t>(Nao().FindLink("l_sole"))];
  goal.X_WSwing = kin.X_WL[static_cast<size_t>(Nao().FindLink("r_sole"))];
  goal.com_xy_W = Eigen::Vector2d(0.0, 0.5);
  const WholeBodyIkResult r = SolveWholeBody(Nao(), goal, q);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.residual, 0.1);
  EXPECT_FALSE(r.joints_at_limits.empty());
  EXPECT_NE(r.Describe().find("at limits"), std::string::npos) << r.Describe();
}

TEST(SupportMargin, InsideOutsideAndBetweenTheFeet) {
  const robots::Kinematics kin = robots::ForwardKinematics(Nao(), Pose("guard"));
  const Eigen::Isometry3d l = kin.X_WL[static_cast<size_t>(Nao().FindLink("l_sole"))];
  const Eigen::Isometry3d r = kin.X_WL[static_cast<size_t>(Nao().FindLink("r_sole"))];
  const SoleFootprint f = FootprintOf(Nao(), Side::kLeft);
  EXPECT_NEAR(f.front_m - f.back_m, 0.16, 1e-9);  // the foot box
  EXPECT_NEAR(f.left_m - f.right_m, 0.088, 1e-9);
  // Between the feet: inside the double-support hull, outside either sole.
  const Eigen::Vector2d middle = 0.5 * (l.translation() + r.translation()).head<2>() + Eigen::Vector2d(0.03, 0);
  EXPECT_GT(SupportMargin(Nao(), {Side::kLeft, Side::kRight}, {l, r}, middle), 0.03);
  EXPECT_LT(SupportMargin(Nao(), {Side::kLeft}, {l}, middle), 0.0);
  // 1 cm in front of the left toe is outside by 1 cm.
  const Eigen::Vector2d toe = (l * Eigen::Vector3d(f.front_m + 0.01, 0.0, 0.0)).head<2>();
  EXPECT_NEAR(SupportMargin(Nao(), {Side::kLeft}, {l}, toe), -0.01, 1e-9);
}

TEST(PlanStep, StepsTheFootForwardWithinTheLimitAndTheSupport) {
  const Eigen::VectorXd q = Pose("guard");
  const Eigen::Isometry3d X_WB = testing::RedPose();
  StepDef def;
  def.stepping = Side::kRight;
  def.step_m = 0.04;
  const StepPlan plan = PlanStep(Nao(), X_WB, q, def);
  ASSERT_EQ(plan.status, StepStatus::kOk) << plan.message;
  ASSERT_GT(plan.trajectory.samples.size(), 10u);
  EXPECT_GE(plan.min_support_margin_m, def.com_margin_m);
  const Eigen::Isometry3d left0 = SolePose(X_WB, q, "l_sole");
  const Eigen::Isometry3d right0 = SolePose(X_WB, q, "r_sole");
  for (size_t k = 0; k < plan.trajectory.samples.size(); ++k) {
    if (k > 0) {
      EXPECT_LE((plan.trajectory.samples[k] - plan.trajectory.samples[k - 1]).cwiseAbs().maxCoeff(), kMaxStep_rad) << k;
    }
    // The planted sole never moves.
    EXPECT_LT((SolePose(plan.X_WB[k], plan.trajectory.samples[k], "l_sole").translation() - left0.translation()).norm(), 1e-9) << k;
  }
  const Eigen::Isometry3d right_end = SolePose(plan.X_WB.back(), plan.trajectory.samples.back(), "r_sole");
  EXPECT_NEAR(right_end.translation().x() - right0.translation().x(), def.step_m, 1e-4);
  EXPECT_NEAR(right_end.translation().z(), right0.translation().z(), 1e-4);
  EXPECT_LT(AngleBetween(right_end.linear(), right0.linear()), 1e-4);  // lands flat
  EXPECT_GT(plan.transfer_end_s, plan.transfer_start_s);
}

// Back as forward: the planted sole stays, the stepped one lands flat where
// it was sent, within the servo limit and the support margin. (Sideways, the
// swing leg's hip and ankle roll run out at 1 cm with the CoM over the stance
// foot: a sidestep needs the ZMP-preview gait, not this quasi-static one.)
TEST(PlanStep, StepsBack) {
  const Eigen::VectorXd q = Pose("guard");
  const Eigen::Isometry3d X_WB = testing::RedPose();
  for (const auto& [stepping, back_m] : {std::pair{Side::kRight, 0.04}, std::pair{Side::kLeft, 0.03}}) {
    SCOPED_TRACE(::testing::Message() << (stepping == Side::kLeft ? "left" : "right") << " foot " << back_m << " m back");
    StepDef def;
    def.stepping = stepping;
    def.step_m = -back_m;
    const StepPlan plan = PlanStep(Nao(), X_WB, q, def);
    ASSERT_EQ(plan.status, StepStatus::kOk) << plan.message;
    EXPECT_GE(plan.min_support_margin_m, def.com_margin_m);
    const char* stepped = stepping == Side::kLeft ? "l_sole" : "r_sole";
    const char* planted = stepping == Side::kLeft ? "r_sole" : "l_sole";
    const Eigen::Isometry3d stepped0 = SolePose(X_WB, q, stepped), planted0 = SolePose(X_WB, q, planted);
    for (size_t k = 1; k < plan.trajectory.samples.size(); ++k) {
      EXPECT_LE((plan.trajectory.samples[k] - plan.trajectory.samples[k - 1]).cwiseAbs().maxCoeff(), kMaxStep_rad) << k;
    }
    const Eigen::Isometry3d end = SolePose(plan.X_WB.back(), plan.trajectory.samples.back(), stepped);
    const Eigen::Vector3d moved = end.translation() - stepped0.translation();
    EXPECT_NEAR(moved.x(), -back_m, 1e-4);  // RedPose faces +x
    EXPECT_NEAR(moved.y(), 0.0, 1e-4);
    EXPECT_NEAR(moved.z(), 0.0, 1e-4);
    EXPECT_LT(AngleBetween(end.linear(), stepped0.linear()), 1e-4);
    EXPECT_LT((SolePose(plan.X_WB.back(), plan.trajectory.samples.back(), planted).translation() -
               planted0.translation()).norm(), 1e-9);
  }
}

// A turned step lands turned; a sideways one needs the CoM off the stance
// sole's line: right over it, the swing ankle's roll runs out 1 cm out.
TEST(PlanStep, TurnsAndStepsSideways) {
  const Eigen::VectorXd q = Pose("guard");
  const Eigen::Isometry3d X_WB = testing::RedPose();
  StepDef turn;
  turn.stepping = Side::kLeft;
  turn.step_m = 0.0;
  turn.turn_rad = 0.35;
  const StepPlan turned = PlanStep(Nao(), X_WB, q, turn);
  ASSERT_EQ(turned.status, StepStatus::kOk) << turned.message;
  const Eigen::Isometry3d left0 = SolePose(X_WB, q, "l_sole");
  const Eigen::Isometry3d end = SolePose(turned.X_WB.back(), turned.trajectory.samples.back(), "l_sole");
  EXPECT_NEAR(AngleBetween(end.linear(), left0.linear()), 0.35, 1e-4);
  EXPECT_LT((end.translation() - left0.translation()).norm(), 1e-4);
  StepDef side;
  side.stepping = Side::kLeft;
  side.step_m = 0.0;
  side.left_m = 0.01;
  EXPECT_EQ(PlanStep(Nao(), X_WB, q, side).status, StepStatus::kIkFailed);
  side.left_m = 0.03;
  side.com_inward_m = 0.02;
  const StepPlan sidestep = PlanStep(Nao(), X_WB, q, side);
  ASSERT_EQ(sidestep.status, StepStatus::kOk) << sidestep.message;
  EXPECT_GE(sidestep.min_support_margin_m, side.com_margin_m);
  const Eigen::Isometry3d out = SolePose(sidestep.X_WB.back(), sidestep.trajectory.samples.back(), "l_sole");
  EXPECT_NEAR(out.translation().y() - left0.translation().y(), 0.03, 1e-4);  // RedPose faces +x
}

TEST(PlanStep, RefusesAFallenRobot) {
  Eigen::Isometry3d lying = testing::RedPose();
  lying.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const StepPlan plan = PlanStep(Nao(), lying, Pose("guard"), StepDef{});
  EXPECT_NE(plan.status, StepStatus::kOk);
  EXPECT_TRUE(plan.trajectory.samples.empty());
}

// A walk's footsteps: the feet pass, never split more than the limit, each
// ends where it was sent, and the steps are even.
TEST(PlanFootsteps, FeetPassWithinTheSplitAndEndWhereSent) {
  struct Case {
    double left_m, right_m, move_m;
    Side lead;
    size_t steps;
  };
  for (const Case& c : {Case{0.0, 0.0, 0.2, Side::kLeft, 5}, Case{0.0, 0.0, -0.2, Side::kRight, 5},
                        Case{0.0, 0.0, 0.31, Side::kLeft, 8}, Case{0.0, 0.03, 0.1, Side::kRight, 3},
                        Case{0.0, 0.03, -0.1, Side::kLeft, 3}, Case{0.0, 0.0, 0.01, Side::kLeft, 2}}) {
    SCOPED_TRACE(::testing::Message() << c.left_m << " " << c.right_m << " move " << c.move_m);
    const std::vector<Footstep> steps = PlanFootsteps(c.left_m, c.right_m, c.move_m, 0.05, c.lead);
    ASSERT_EQ(steps.size(), c.steps);
    double at[2] = {c.left_m, c.right_m};
    for (size_t k = 0; k < steps.size(); ++k) {
      const int i = steps[k].foot == Side::kLeft ? 0 : 1;
      if (k > 0) {
        EXPECT_NE(steps[k].foot, steps[k - 1].foot) << k;  // alternating
      }
      EXPECT_GT((steps[k].to_m - at[i]) * c.move_m, 0.0) << k;       // each the way it goes
      at[i] = steps[k].to_m;
      EXPECT_LE(std::abs(at[0] - at[1]), 0.05 + 1e-12) << k;
    }
    EXPECT_NEAR(at[0], c.left_m + c.move_m, 1e-12);
    EXPECT_NEAR(at[1], c.right_m + c.move_m, 1e-12);
  }
  // From level feet the lead goes first; from a staggered stance the foot
  // behind goes first forward (the right, 3 cm ahead, waits).
  EXPECT_EQ(PlanFootsteps(0, 0, 0.2, 0.05, Side::kRight).front().foot, Side::kRight);
  EXPECT_EQ(PlanFootsteps(0, 0.03, 0.1, 0.05, Side::kRight).front().foot, Side::kLeft);
  EXPECT_EQ(PlanFootsteps(0, 0.03, -0.1, 0.05, Side::kLeft).front().foot, Side::kRight);
  // 31 cm in 8 even steps: half strides of 31/7 cm.
  EXPECT_NEAR(PlanFootsteps(0, 0, 0.31, 0.05, Side::kLeft).front().to_m, 0.31 / 7, 1e-12);
  EXPECT_TRUE(PlanFootsteps(0, 0, 0.0, 0.05, Side::kLeft).empty());
  EXPECT_THROW(PlanFootsteps(0, 0, 0.1, 0.0, Side::kLeft), std::invalid_argument);
}

// Sideways and turning, the feet part and close in equal pairs, the foot on
// the side of the move first; each ends at its start pose relative to the
// moved and turned place. Straight, the footsteps are PlanFootsteps'.
TEST(PlanWalk, PartsAndClosesSidewaysAndTurningAndEndsAtThePlace) {
  const Eigen::VectorXd q = Pose("guard");
  const Eigen::Isometry3d X_WB = testing::RedPose();
  const Eigen::Isometry3d left0 = SolePose(X_WB, q, "l_sole"), right0 = SolePose(X_WB, q, "r_sole");
  const Eigen::Vector3d place0 = 0.5 * (left0.translation() + right0.translation());
  struct Case {
    double forward_m, left_m, turn_deg;
    size_t steps;
    Side first;
  };
  for (const Case& c : {Case{0.0, 0.06, 0.0, 4, Side::kLeft}, Case{0.0, -0.07, 0.0, 6, Side::kRight},
                        Case{0.0, 0.0, 90.0, 10, Side::kLeft}, Case{0.0, 0.0, -45.0, 6, Side::kRight},
                        Case{0.1, 0.03, 30.0, 4, Side::kLeft}}) {
    SCOPED_TRACE(::testing::Message() << c.forward_m << " " << c.left_m << " " << c.turn_deg);
    WalkDef def;
    def.forward_m = c.forward_m;
    def.left_m = c.left_m;
    def.turn_rad = c.turn_deg * M_PI / 180;
    const std::vector<WalkStep> steps = PlanWalk(left0, right0, Eigen::Vector3d::UnitX(), def);  // RedPose faces +x
    ASSERT_EQ(steps.size(), c.steps);
    EXPECT_EQ(steps.front().foot, c.first);
    for (size_t k = 1; k < steps.size(); ++k) EXPECT_NE(steps[k].foot, steps[k - 1].foot) << k;
    // Each pair turns a foot by at most 20 degrees and parts the feet by at most 3 cm sideways.
    for (size_t k = 2; k < steps.size(); ++k) {
      EXPECT_LE(AngleBetween(steps[k].X_WSole.linear(), steps[k - 2].X_WSole.linear()), 20 * M_PI / 180 + 1e-9) << k;
      EXPECT_LE(std::abs(steps[k].X_WSole.translation().y() - steps[k - 2].X_WSole.translation().y()), 0.03 + 1e-9);
    }
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(def.turn_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d place = place0 + Eigen::Vector3d(c.forward_m, c.left_m, 0.0);
    for (const auto& [side, X0] : {std::pair{Side::kLeft, left0}, std::pair{Side::kRight, right0}}) {
      const WalkStep& last = steps[steps.size() - (steps.back().foot == side ? 1 : 2)];
      ASSERT_EQ(last.foot, side);
      EXPECT_LT((last.X_WSole.translation() - (place + turn * (X0.translation() - place0))).norm(), 1e-12);
      EXPECT_LT(AngleBetween(last.X_WSole.linear(), turn * X0.linear()), 1e-12);
      EXPECT_GT(last.com_inward_m, 0.0);
    }
  }
  WalkDef straight;
  straight.forward_m = 0.2;
  const std::vector<WalkStep> steps = PlanWalk(left0, right0, Eigen::Vector3d::UnitX(), straight);
  ASSERT_EQ(steps.size(), 5u);
  EXPECT_NEAR(steps[0].X_WSole.translation().x() - left0.translation().x(), 0.05, 1e-12);
  EXPECT_EQ(steps[0].com_inward_m, 0.0);
}

// AimStep: the step that takes a sole to its goal, in the torso's frame.
TEST(AimStep, GivesTheOffsetAndTurnInTheTorsoFrame) {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // facing +y
  Eigen::Isometry3d sole = Eigen::Isometry3d::Identity();
  WalkStep goal{Side::kRight, sole, 0.02};
  goal.X_WSole.translation() = Eigen::Vector3d(0.01, 0.03, 0.0);
  goal.X_WSole.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  StepDef def;
  AimStep(X_WB, sole, goal, &def);
  EXPECT_EQ(def.stepping, Side::kRight);
  EXPECT_NEAR(def.step_m, 0.03, 1e-12);   // world +y is the torso's forward
  EXPECT_NEAR(def.left_m, -0.01, 1e-12);  // world +x is its right
  EXPECT_NEAR(def.turn_rad, 0.2, 1e-12);
  EXPECT_EQ(def.com_inward_m, 0.02);
}

TEST(PlanKick, ReachesPastTheFaceWithinTheLimitOnOneFoot) {
  const Eigen::VectorXd q = Pose("guard");
  const Eigen::Isometry3d X_WB = testing::RedPose();
  // The front of blue's torso box at the Table I distance, less 5 cm.
  const Eigen::Vector3d face = X_WB * Eigen::Vector3d(0.22, 0.0, 0.0);
  const KickPlan plan = PlanKick(Nao(), X_WB, q, face, KickDef{});
  ASSERT_EQ(plan.status, StepStatus::kOk) << plan.message;
  EXPECT_GE(plan.min_support_margin_m, KickDef{}.com_margin_m);
  EXPECT_GT(plan.sole_goal_W.x(), face.x() + KickDef{}.min_penetration_m - 1e-9);
  EXPECT_LT(plan.extend_start_s, plan.extend_end_s);
  for (size_t k = 1; k < plan.trajectory.samples.size(); ++k) {
    EXPECT_LE((plan.trajectory.samples[k] - plan.trajectory.samples[k - 1]).cwiseAbs().maxCoeff(), kMaxStep_rad) << k;
  }
  // It ends where it began: both soles down, arms back in guard.
  const Eigen::Isometry3d right0 = SolePose(X_WB, q, "r_sole");
  const Eigen::Isometry3d right_end = SolePose(plan.X_WB.back(), plan.trajectory.samples.back(), "r_sole");
  EXPECT_LT((right_end.translation() - right0.translation()).norm(), 1e-3);
  for (int d : Nao().limb(robots::LimbId::kLArm).dofs) EXPECT_NEAR(plan.trajectory.samples.back()[d], q[d], 1e-9);
  // Too far: refused with the reason.
  const KickPlan far = PlanKick(Nao(), X_WB, q, X_WB * Eigen::Vector3d(0.5, 0.0, 0.0), KickDef{});
  EXPECT_NE(far.status, StepStatus::kOk);
  EXPECT_NE(far.message.find("cannot reach"), std::string::npos) << far.message;
}

// The knee folds before the thigh rises (a foot swung forward as the thigh
// rises meets the opponent's shins), and the torso leans back for the
// thigh's height; the low kick stands upright with the thigh at its angle.
TEST(PlanKick, FoldsTheKneeFirstAndTheLowKickStaysUpright) {
  const Eigen::VectorXd q = Pose("guard");
  const Eigen::Isometry3d X_WB = testing::RedPose();
  const Eigen::Vector3d face = X_WB * Eigen::Vector3d(0.22, 0.0, 0.0);
  const KickDef def;
  const KickPlan plan = PlanKick(Nao(), X_WB, q, face, def);
  ASSERT_EQ(plan.status, StepStatus::kOk) << plan.message;
  EXPECT_GT(plan.reach_past_face_m, def.min_penetration_m);
  const int hip = Nao().FindDof("RHipPitch"), knee = Nao().FindDof("RKneePitch");
  const auto tick = [&](double t_s) { return static_cast<size_t>(std::lround(t_s / def.tick_s)); };
  const size_t chamber_end = tick(def.shift_s + def.chamber_s), fold_end = tick(def.shift_s + def.chamber_s + def.fold_s);
  const auto& samples = plan.trajectory.samples;
  ASSERT_GT(samples.size(), fold_end);
  EXPECT_NEAR(samples[fold_end][knee], def.cocked_knee_rad, 1e-6);
  EXPECT_NEAR(samples[fold_end][hip], samples[chamber_end][hip], 0.05);  // the thigh waits
  // At the strike the thigh is at the hip's limit and the torso leans back.
  const Eigen::Isometry3d& X_WB_strike = plan.X_WB[tick(plan.extend_end_s)];
  const double pitch_back = std::atan2(-X_WB_strike.linear()(0, 2), X_WB_strike.linear()(2, 2));
  EXPECT_NEAR(pitch_back, def.lean_back_rad, 0.02);
  EXPECT_NEAR(samples[tick(plan.extend_end_s)][hip], Nao().dof_joint(hip).lower_rad, 0.03);

  const KickDef low = LowKick(def);
  const KickPlan low_plan = PlanKick(Nao(), X_WB, q, face, low);
  ASSERT_EQ(low_plan.status, StepStatus::kOk) << low_plan.message;
  const size_t low_strike = tick(low_plan.extend_end_s);
  EXPECT_NEAR(low_plan.trajectory.samples[low_strike][hip], low.extended_hip_pitch_rad, 1e-9);
  EXPECT_LT(std::acos(std::clamp(low_plan.X_WB[low_strike].linear()(2, 2), -1.0, 1.0)), 0.02);
  for (size_t k = 1; k < low_plan.trajectory.samples.size(); ++k) {
    EXPECT_LE((low_plan.trajectory.samples[k] - low_plan.trajectory.samples[k - 1]).cwiseAbs().maxCoeff(), kMaxStep_rad)
        << k;
  }
}

}  // namespace
}  // namespace naobox::planner
