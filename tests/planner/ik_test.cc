#include "naobox/planner/ik.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/SVD>

#include <gtest/gtest.h>

#include "test_setup.h"

namespace naobox::planner {
namespace {

using testing::Nao;
using testing::Pose;
using testing::RedPose;

// Central differences with h = 1e-6 rad are exact to ~1e-10 m/rad for a
// 0.22 m arm; 1e-7 leaves room for the subtraction's rounding.
constexpr double kJacobianTolerance = 1e-7;
// One IK step of 0.1 mm: the second-order error of a first-order step is
// ~|dq|^2 * 0.22 m, far below a micrometre.
constexpr double kFirstOrderTolerance_m = 1e-6;

Eigen::Vector3d Tip(const Eigen::VectorXd& q, robots::LimbId limb = robots::LimbId::kRArm) {
  robots::Kinematics kin;
  robots::ForwardKinematics(Nao(), RedPose(), q, &kin);
  return StrikingPoint(Nao(), kin, limb);
}

TEST(IkTest, StrikingPointJacobianMatchesFiniteDifferences) {
  for (robots::LimbId limb : {robots::LimbId::kRArm, robots::LimbId::kLArm, robots::LimbId::kLLeg}) {
    const Eigen::VectorXd q = Pose("guard");
    robots::Kinematics kin;
    robots::ForwardKinematics(Nao(), RedPose(), q, &kin);
    const Eigen::MatrixXd J = StrikingPointJacobian(Nao(), kin, limb);
    const auto& dofs = Nao().limb(limb).dofs;
    ASSERT_EQ(J.cols(), static_cast<Eigen::Index>(dofs.size()));
    for (size_t i = 0; i < dofs.size(); ++i) {
      const double h = 1e-6;
      Eigen::VectorXd qp = q, qm = q;
      qp[dofs[i]] += h;
      qm[dofs[i]] -= h;
      const Eigen::Vector3d fd = (Tip(qp, limb) - Tip(qm, limb)) / (2 * h);
      EXPECT_LT((J.col(static_cast<Eigen::Index>(i)) - fd).norm(), kJacobianTolerance)
          << Nao().dof_name(dofs[i]);
    }
  }
}

TEST(IkTest, OneStepMovesTheFistByTheRequestedDelta) {
  const Eigen::VectorXd q = Pose("guard");
  robots::Kinematics kin;
  robots::ForwardKinematics(Nao(), RedPose(), q, &kin);
  for (IkMethod method : {IkMethod::kPseudoInverseSvd, IkMethod::kDampedLeastSquares}) {
    IkOptions options;
    options.method = method;
    for (const Eigen::Vector3d& dp : {Eigen::Vector3d(1e-4, 0, 0), Eigen::Vector3d(0, -1e-4, 0),
                                     Eigen::Vector3d(0, 0, 1e-4)}) {
      const IkStepResult r = IkStep(Nao(), kin, robots::LimbId::kRArm, q, dp, options);
      EXPECT_EQ(r.skipped_joints, 0);
      // DLS trades accuracy for damping: lambda^2 / sigma^2 of the step.
      const double tolerance = method == IkMethod::kPseudoInverseSvd ? kFirstOrderTolerance_m : 0.05 * dp.norm();
      EXPECT_LT((Tip(r.q) - Tip(q) - dp).norm(), tolerance) << dp.transpose();
      // Only the arm moved.
      for (int d = 0; d < Nao().num_dofs(); ++d) {
        const auto& arm = Nao().limb(robots::LimbId::kRArm).dofs;
        if (std::find(arm.begin(), arm.end(), d) == arm.end()) {
          EXPECT_EQ(r.q[d], q[d]);
        }
      }
    }
  }
}

TEST(IkTest, AJointCommandPastItsLimitIsNotExecutedTheOthersAre) {
  // RElbowRoll at its lower limit (straight arm): stretching the fist forward
  // asks it to go below; the rule leaves it there and moves the others.
  Eigen::VectorXd q = Pose("guard");
  const int elbow = Nao().FindDof("RElbowRoll");
  q[elbow] = Nao().dof_joint(elbow).lower_rad;
  robots::Kinematics kin;
  robots::ForwardKinematics(Nao(), RedPose(), q, &kin);
  // Away from the shoulder along the upper arm + forearm direction.
  const Eigen::Vector3d p_shoulder = kin.p_WJ[static_cast<size_t>(Nao().FindDof("RShoulderPitch"))];
  const Eigen::Vector3d out = (Tip(q) - p_shoulder).normalized() * 1e-3;
  const IkStepResult r = IkStep(Nao(), kin, robots::LimbId::kRArm, q, out);
  EXPECT_GE(r.skipped_joints, 1);
  EXPECT_EQ(r.q[elbow], q[elbow]);
  EXPECT_GT((r.q - q).norm(), 0.0);  // the others moved
  IkOptions clamp;
  clamp.skip_joints_past_limits = false;
  const IkStepResult c = IkStep(Nao(), kin, robots::LimbId::kRArm, q, out, clamp);
  EXPECT_GE(c.q[elbow], Nao().dof_joint(elbow).lower_rad);
  for (int d = 0; d < Nao().num_dofs(); ++d) {
    EXPECT_GE(c.q[d], Nao().dof_joint(d).lower_rad);
    EXPECT_LE(c.q[d], Nao().dof_joint(d).upper_rad);
  }
}

TEST(IkTest, StepsAreThePseudoInverseAndTheDampedSolution) {
  // Checked against Eigen's complete orthogonal decomposition (an independent
  // pseudo-inverse) and the damped normal equations.
  const Eigen::VectorXd q = Pose("guard");
  robots::Kinematics kin;
  robots::ForwardKinematics(Nao(), RedPose(), q, &kin);
  const Eigen::MatrixXd J = StrikingPointJacobian(Nao(), kin, robots::LimbId::kRArm);
  const Eigen::Vector3d dp(3e-4, -2e-4, 4e-4);
  const auto& dofs = Nao().limb(robots::LimbId::kRArm).dofs;
  auto limb_step = [&](const IkStepResult& r) {
    Eigen::VectorXd dq(static_cast<Eigen::Index>(dofs.size()));
    for (size_t i = 0; i < dofs.size(); ++i) dq[static_cast<Eigen::Index>(i)] = r.q[dofs[i]] - q[dofs[i]];
    return dq;
  };
  const Eigen::VectorXd pinv = J.completeOrthogonalDecomposition().pseudoInverse() * dp;
  EXPECT_LT((limb_step(IkStep(Nao(), kin, robots::LimbId::kRArm, q, dp)) - pinv).norm(), 1e-12);
  IkOptions dls;
  dls.method = IkMethod::kDampedLeastSquares;
  const Eigen::VectorXd damped =
      (J.transpose() * J + dls.damping_m * dls.damping_m * Eigen::MatrixXd::Identity(5, 5)).ldlt().solve(J.transpose() * dp);
  EXPECT_LT((limb_step(IkStep(Nao(), kin, robots::LimbId::kRArm, q, dp, dls)) - damped).norm(), 1e-12);
}

TEST(IkTest, StepsHaveTheDynamicSizeSvdsBits) {
  // The step on stack-sized matrices against JacobiSVD<MatrixXd>, the
  // planner's step before: plans depend on these bits (docs/planner.md,
  // "Performance"). Random arm poses, some with a straight elbow.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const IkOptions options;
  for (robots::LimbId limb : {robots::LimbId::kRArm, robots::LimbId::kLArm, robots::LimbId::kLLeg}) {
    const auto& dofs = Nao().limb(limb).dofs;
    for (int n = 0; n < 500; ++n) {
      Eigen::VectorXd q = Pose("guard");
      for (int d : dofs) {
        const robots::Joint& j = Nao().dof_joint(d);
        q[d] = j.lower_rad + unit(rng) * (j.upper_rad - j.lower_rad);
      }
      if (n % 5 == 0) q[dofs[3]] = 0.0;
      robots::Kinematics kin;
      robots::ForwardKinematics(Nao(), RedPose(), q, &kin);
      const Eigen::Vector3d dp = 5e-4 * Eigen::Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
      const Eigen::MatrixXd J = StrikingPointJacobian(Nao(), kin, limb);
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
      const Eigen::VectorXd& s = svd.singularValues();
      Eigen::VectorXd s_inv = Eigen::VectorXd::Zero(s.size());
      for (Eigen::Index i = 0; i < s.size(); ++i) {
        if (s[i] > options.singular_value_floor_m) s_inv[i] = 1.0 / s[i];
      }
      const Eigen::VectorXd dq = svd.matrixV() * s_inv.asDiagonal() * (svd.matrixU().transpose() * dp);
      IkOptions clamp = options;
      clamp.skip_joints_past_limits = false;
      const IkStepResult r = IkStep(Nao(), kin, limb, q, dp, clamp);
      Eigen::VectorXd expected = q;
      for (size_t i = 0; i < dofs.size(); ++i) {
        const robots::Joint& j = Nao().dof_joint(dofs[i]);
        expected[dofs[i]] = std::clamp(q[dofs[i]] + dq[static_cast<Eigen::Index>(i)], j.lower_rad, j.upper_rad);
      }
      robots::ApplyMimic(Nao(), &expected);
      for (int d = 0; d < Nao().num_dofs(); ++d) EXPECT_EQ(r.q[d], expected[d]) << Nao().dof_name(d) << " " << n;
    }
  }
}

TEST(IkTest, NearASingularityDampingBoundsTheStep) {
  // The zero pose: the arm straight along +x, the elbow at its limit; motion
  // along the arm is (nearly) singular. DLS keeps |dq| <= |dp| / (2 lambda).
  const Eigen::VectorXd q = Pose("zero");
  robots::Kinematics kin;
  robots::ForwardKinematics(Nao(), RedPose(), q, &kin);
  const Eigen::Vector3d along(1e-3, 0, 0);
  IkOptions dls;
  dls.method = IkMethod::kDampedLeastSquares;
  const IkStepResult r = IkStep(Nao(), kin, robots::LimbId::kRArm, q, along, dls);
  EXPECT_LE((r.q - q).norm(), along.norm() / (2 * dls.damping_m) + 1e-12);
  // Neither method moves the fist backwards.
  for (IkMethod method : {IkMethod::kPseudoInverseSvd, IkMethod::kDampedLeastSquares}) {
    IkOptions options;
    options.method = method;
    const IkStepResult s = IkStep(Nao(), kin, robots::LimbId::kRArm, q, along, options);
    EXPECT_GE((Tip(s.q) - Tip(q)).dot(along), -1e-9) << static_cast<int>(method);
  }
}

TEST(IkTest, LimbLengthBoundIsTheSumOfTheChainOffsets) {
  // Shoulder -> elbow (0.105, 0.015, 0), elbow -> wrist 0.05595, wrist -> fist (0.05775, 0, -0.01231).
  const double expected = std::hypot(0.105, 0.015) + 0.05595 + std::hypot(0.05775, 0.01231);
  EXPECT_NEAR(LimbLengthBound(Nao(), robots::LimbId::kRArm), expected, 1e-12);
  EXPECT_NEAR(LimbLengthBound(Nao(), robots::LimbId::kLArm), expected, 1e-12);
}

TEST(IkTest, SolveReachesAPointInFrontOfTheFist) {
  const Eigen::VectorXd q = Pose("guard");
  const Eigen::Vector3d goal = Tip(q) + Eigen::Vector3d(0.05, 0.01, -0.03);
  for (IkMethod method : {IkMethod::kPseudoInverseSvd, IkMethod::kDampedLeastSquares}) {
    IkSolveDef def;
    def.options.method = method;
    const IkResult r = SolveIk(Nao(), RedPose(), q, robots::LimbId::kRArm, goal, def);
    EXPECT_EQ(r.status, IkStatus::kConverged) << r.message;
    EXPECT_LE(r.residual_m, def.tolerance_m);
    EXPECT_LT((Tip(r.q) - goal).norm(), def.tolerance_m);
    EXPECT_TRUE(r.message.empty());
    // About one iteration per step of the 0.06 m path.
    EXPECT_NEAR(r.iterations, 0.0592 / def.step_m, 20);
  }
}

TEST(IkTest, ExpectedFailuresAreStatusesWithTheResidual) {
  const Eigen::VectorXd q = Pose("guard");
  // A metre away: beyond any reach, nothing tried.
  const IkResult far = SolveIk(Nao(), RedPose(), q, robots::LimbId::kRArm, Eigen::Vector3d(1.0, 0, 0.4));
  EXPECT_EQ(far.status, IkStatus::kUnreachable);
  EXPECT_EQ(far.iterations, 0);
  EXPECT_GT(far.residual_m, 0.5);
  EXPECT_NE(far.message.find("reach"), std::string::npos);
  // Within the reach bound but behind the back, where the joint limits stop
  // the arm: it stalls.
  robots::Kinematics kin;
  robots::ForwardKinematics(Nao(), RedPose(), q, &kin);
  const Eigen::Vector3d p_shoulder = kin.p_WJ[static_cast<size_t>(Nao().FindDof("RShoulderPitch"))];
  const IkResult behind = SolveIk(Nao(), RedPose(), q, robots::LimbId::kRArm,
                                  p_shoulder + Eigen::Vector3d(-0.10, 0.15, 0.0));
  EXPECT_EQ(behind.status, IkStatus::kStuck) << IkStatusName(behind.status) << " " << behind.message;
  EXPECT_GT(behind.residual_m, 0.01);
  // A cap of 10 iterations on a 6 cm move.
  IkSolveDef capped;
  capped.max_iterations = 10;
  const IkResult cap = SolveIk(Nao(), RedPose(), q, robots::LimbId::kRArm,
                               Tip(q) + Eigen::Vector3d(0.05, 0, 0), capped);
  EXPECT_EQ(cap.status, IkStatus::kIterationCap);
  EXPECT_EQ(cap.iterations, 10);
  EXPECT_NEAR(cap.residual_m, 0.05 - 10 * capped.step_m, 1e-4);
}

}  // namespace
}  // namespace naobox::planner
