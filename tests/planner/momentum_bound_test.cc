// The limb-momentum bound under the joint-speed limits (planner/momentum_bound.h):
// its gradient against finite differences of the limb's mass-weighted centre
// of mass, its value against every vertex of the speed box, and the search
// over configurations against a grid.
#include <cmath>

#include <gtest/gtest.h>

#include "naobox/planner/momentum_bound.h"
#include "naobox/robots/kinematics.h"
#include "test_setup.h"

namespace naobox::planner {
namespace {

using testing::Nao;
using testing::Pose;

// The servo's default limits: 10 deg per 20 ms, or the URDF's own where lower.
Eigen::VectorXd Limits() { return robots::JointSpeedLimits(Nao(), (10.0 * M_PI / 180.0) / 0.02, true); }

// sum_i m_i c_i of the limb's links, root at the origin.
Eigen::Vector3d MassMoment(const robots::RobotModel& model, const Eigen::VectorXd& q, robots::LimbId limb) {
  double mass = 0.0;
  const Eigen::Vector3d c = robots::CenterOfMassOf(model, robots::ForwardKinematics(model, q), model.limb(limb).links, &mass);
  return mass * c;
}

TEST(LimbMomentumBound, GradientMatchesFiniteDifferences) {
  const Eigen::Vector3d d = Eigen::Vector3d(1.0, 0.2, -0.1).normalized();
  for (const robots::LimbId limb : {robots::LimbId::kRArm, robots::LimbId::kLArm, robots::LimbId::kRLeg}) {
    const Eigen::VectorXd q = Pose("guard");
    const MomentumBound b = LimbMomentumBound(Nao(), robots::ForwardKinematics(Nao(), q), limb, d, Limits());
    const double h = 1e-6;
    for (int j : Nao().limb(limb).dofs) {
      Eigen::VectorXd plus = q, minus = q;
      plus[j] += h;
      minus[j] -= h;
      const double fd = d.dot(MassMoment(Nao(), plus, limb) - MassMoment(Nao(), minus, limb)) / (2 * h);
      EXPECT_NEAR(b.g[j], fd, 1e-6) << Nao().dof_name(j);
    }
  }
}

TEST(LimbMomentumBound, EqualsTheBestVertexOfTheSpeedBox) {
  const robots::LimbId limb = robots::LimbId::kRArm;
  const std::vector<int>& dofs = Nao().limb(limb).dofs;
  const Eigen::VectorXd limits = Limits();
  const Eigen::Vector3d d = Eigen::Vector3d::UnitX();
  for (const char* pose : {"guard", "stand", "zero"}) {
    const Eigen::VectorXd q = Pose(pose);
    const robots::Kinematics kin = robots::ForwardKinematics(Nao(), q);
    const MomentumBound b = LimbMomentumBound(Nao(), kin, limb, d, limits);
    // A linear function's maximum over a box is at a vertex: try them all.
    double best = -1.0;
    for (unsigned mask = 0; mask < (1u << dofs.size()); ++mask) {
      Eigen::VectorXd qdot = Eigen::VectorXd::Zero(Nao().num_dofs());
      for (size_t i = 0; i < dofs.size(); ++i) qdot[dofs[i]] = (mask >> i & 1u) ? limits[dofs[i]] : -limits[dofs[i]];
      const double p = d.dot(robots::LinearMomentum(Nao(), kin, Nao().limb(limb).links, Eigen::Vector3d::Zero(),
                                                    Eigen::Vector3d::Zero(), qdot));
      best = std::max(best, p);
    }
    EXPECT_NEAR(b.bound_kg_m_s, best, 1e-12) << pose;
    const double attained = d.dot(robots::LinearMomentum(Nao(), kin, Nao().limb(limb).links, Eigen::Vector3d::Zero(),
                                                         Eigen::Vector3d::Zero(), b.qdot));
    EXPECT_NEAR(attained, b.bound_kg_m_s, 1e-12) << pose;
    // Straight ahead (zero), the arm can hardly move along its own length.
    EXPECT_GT(b.bound_kg_m_s, std::string(pose) == "zero" ? 0.01 : 0.1) << pose;
  }
}

TEST(LimbMomentumBound, RefusesAZeroDirection) {
  const robots::Kinematics kin = robots::ForwardKinematics(Nao(), Pose("guard"));
  EXPECT_THROW(LimbMomentumBound(Nao(), kin, robots::LimbId::kRArm, Eigen::Vector3d::Zero(), Limits()),
               std::invalid_argument);
}

TEST(MaximizeLimbMomentumBound, BeatsAGridAndKeepsTheTipAhead) {
  const robots::LimbId limb = robots::LimbId::kRArm;
  const Eigen::Vector3d d = Eigen::Vector3d::UnitX();
  const Eigen::VectorXd q_rest = Pose("guard");
  const BoundSearchResult best = MaximizeLimbMomentumBound(Nao(), limb, d, Limits(), q_rest);
  ASSERT_TRUE(best.found);
  // The same seed, the same answer.
  EXPECT_EQ(MaximizeLimbMomentumBound(Nao(), limb, d, Limits(), q_rest).q, best.q);
  const robots::Kinematics kin = robots::ForwardKinematics(Nao(), best.q);
  const Eigen::Vector3d shoulder = kin.p_WJ[static_cast<size_t>(Nao().limb(limb).dofs.front())];
  EXPECT_GT(best.p_tip_B.x(), shoulder.x());
  EXPECT_NEAR(LimbMomentumBound(Nao(), kin, limb, d, Limits()).bound_kg_m_s, best.bound_kg_m_s, 1e-12);
  // No point of a 5-per-joint grid over the limits, tip ahead, does better.
  const std::vector<int>& dofs = Nao().limb(limb).dofs;
  double grid_best = 0.0;
  std::vector<int> index(dofs.size(), 0);
  for (;;) {
    Eigen::VectorXd q = q_rest;
    for (size_t i = 0; i < dofs.size(); ++i) {
      const robots::Joint& joint = Nao().dof_joint(dofs[i]);
      q[dofs[i]] = joint.lower_rad + (joint.upper_rad - joint.lower_rad) * index[i] / 4.0;
    }
    const robots::Kinematics k = robots::ForwardKinematics(Nao(), q);
    const double ahead = (k.X_WL[static_cast<size_t>(Nao().limb(limb).tip_link)].translation() -
                          k.p_WJ[static_cast<size_t>(dofs.front())]).x();
    if (ahead > 0.0) grid_best = std::max(grid_best, LimbMomentumBound(Nao(), k, limb, d, Limits()).bound_kg_m_s);
    size_t i = 0;
    while (i < index.size() && ++index[i] == 5) index[i++] = 0;
    if (i == index.size()) break;
  }
  EXPECT_GE(best.bound_kg_m_s, grid_best - 1e-9);
}

}  // namespace
}  // namespace naobox::planner
