#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "naobox/robots/kinematics.h"
#include "naobox/robots/poses.h"
#include "naobox/robots/robot_model.h"

namespace naobox::robots {
namespace {

const std::string kNaoUrdf = std::string(NAOBOX_SOURCE_DIR) + "/robots/nao/nao.urdf";

// Zero-pose positions hand-worked from the fact sheet's named offsets agree to
// 0.1 mm (the bound); they are sums of exact decimals, so far tighter.
constexpr double kOffsetTolerance = 1e-4;
// Central differences with step h have truncation error ~h^2 |d3p| (< 1e-12 m
// for these lengths) and rounding error ~eps |p| / h (~1e-11): 1e-8 covers both.
constexpr double kFiniteDifferenceStep = 1e-6;
constexpr double kFiniteDifferenceTolerance = 1e-8;
// Mirror images are computed through the same arithmetic with signs flipped.
constexpr double kMirrorTolerance = 1e-12;

class KinematicsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = new RobotModel(RobotModel::LoadFile(kNaoUrdf)); }
  static void TearDownTestSuite() { delete model_; }
  const RobotModel& m() const { return *model_; }
  Eigen::Vector3d Origin(const Kinematics& kin, const char* link) const {
    return kin.X_WL[static_cast<size_t>(m().FindLink(link))].translation();
  }
  // A reproducible random configuration inside the limits.
  Eigen::VectorXd RandomQ(unsigned seed) const {
    std::mt19937 rng(seed);
    Eigen::VectorXd q(m().num_dofs());
    for (int d = 0; d < m().num_dofs(); ++d) {
      const Joint& j = m().dof_joint(d);
      q[d] = std::uniform_real_distribution<double>(j.lower_rad, j.upper_rad)(rng);
    }
    return q;
  }
  static RobotModel* model_;
};
RobotModel* KinematicsTest::model_ = nullptr;

TEST_F(KinematicsTest, ZeroPoseMatchesTheNamedOffsets) {
  const Kinematics kin = ForwardKinematics(m(), Eigen::VectorXd::Zero(m().num_dofs()));
  // mm: the named offsets of Aldebaran's "H25 - Links" documentation (NeckOffsetZ, ShoulderOffsetY, ...).
  const double neck_z = 126.5, shoulder_y = 98, shoulder_z = 100, upper_arm = 105, elbow_y = 15,
               lower_arm = 55.95, hand_x = 57.75, hand_z = 12.31, hip_y = 50, hip_z = 85,
               thigh = 100, tibia = 102.9, foot = 45.19;
  auto mm = [](double x, double y, double z) -> Eigen::Vector3d {
    return Eigen::Vector3d(x, y, z) / 1000.0;
  };
  const std::vector<std::pair<const char*, Eigen::Vector3d>> expected = {
      {"torso", mm(0, 0, 0)},
      {"head", mm(0, 0, neck_z)},
      {"l_shoulder", mm(0, shoulder_y, shoulder_z)},
      {"l_elbow", mm(upper_arm, shoulder_y + elbow_y, shoulder_z)},
      {"l_hand", mm(upper_arm + lower_arm, shoulder_y + elbow_y, shoulder_z)},
      {"l_fist", mm(upper_arm + lower_arm + hand_x, shoulder_y + elbow_y, shoulder_z - hand_z)},
      {"r_fist", mm(upper_arm + lower_arm + hand_x, -shoulder_y - elbow_y, shoulder_z - hand_z)},
      {"l_hip", mm(0, hip_y, -hip_z)},
      {"l_tibia", mm(0, hip_y, -hip_z - thigh)},
      {"l_ankle", mm(0, hip_y, -hip_z - thigh - tibia)},
      {"l_sole", mm(0, hip_y, -hip_z - thigh - tibia - foot)},
      {"r_sole", mm(0, -hip_y, -hip_z - thigh - tibia - foot)},
  };
  for (const auto& [link, p] : expected) {
    EXPECT_LT((Origin(kin, link) - p).norm(), kOffsetTolerance) << link;
  }
  // Fact sheet section 7: hand point (0.21870, 0.11300, 0.08769) in the torso frame.
  EXPECT_LT((Origin(kin, "l_fist") - Eigen::Vector3d(0.2187, 0.113, 0.08769)).norm(),
            kOffsetTolerance);
}

TEST_F(KinematicsTest, ZeroPoseCentreOfMass) {
  const Kinematics kin = ForwardKinematics(m(), Eigen::VectorXd::Zero(m().num_dofs()));
  // Fact sheet section 7: (0.021, 0, 0.2975) m with the soles on z = 0, i.e.
  // 35.6 mm below the torso origin (0.33309 m above the soles).
  const Eigen::Vector3d com = CenterOfMass(m(), kin);
  EXPECT_NEAR(com.x(), 0.02118, 1e-4);
  EXPECT_NEAR(com.y(), 0.0, 1e-9);
  EXPECT_NEAR(com.z() + 0.33309, 0.29754, 1e-4);
}

TEST_F(KinematicsTest, PointJacobianMatchesFiniteDifferences) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Eigen::VectorXd q = RandomQ(seed);
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.translation() << 0.1, -0.2, 0.3;
    X_WB.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    Kinematics kin;
    ForwardKinematics(m(), X_WB, q, &kin);
    for (const char* link : {"l_fist", "r_sole", "head", "l_forearm"}) {
      const int l = m().FindLink(link);
      const Eigen::Vector3d p_L(0.01, -0.02, 0.03);
      const Eigen::Matrix3Xd J = PointJacobian(m(), kin, l, p_L);
      for (int d = 0; d < m().num_dofs(); ++d) {
        Eigen::VectorXd qp = q, qm = q;
        qp[d] += kFiniteDifferenceStep;
        qm[d] -= kFiniteDifferenceStep;
        Kinematics kp, km;
        ForwardKinematics(m(), X_WB, qp, &kp);
        ForwardKinematics(m(), X_WB, qm, &km);
        const Eigen::Vector3d fd = (PointPosition(kp, l, p_L) - PointPosition(km, l, p_L)) /
                                   (2 * kFiniteDifferenceStep);
        EXPECT_LT((J.col(d) - fd).norm(), kFiniteDifferenceTolerance)
            << link << " dof " << m().dof_name(d) << " seed " << seed;
      }
    }
  }
}

TEST_F(KinematicsTest, FrameJacobianAngularRowsMatchFiniteDifferences) {
  const Eigen::VectorXd q = RandomQ(7);
  const Kinematics kin = ForwardKinematics(m(), q);
  const int l = m().FindLink("l_hand");
  const auto J = FrameJacobian(m(), kin, l, Eigen::Vector3d::Zero());
  for (int d = 0; d < m().num_dofs(); ++d) {
    Eigen::VectorXd qp = q, qm = q;
    qp[d] += kFiniteDifferenceStep;
    qm[d] -= kFiniteDifferenceStep;
    const Eigen::Matrix3d Rp = ForwardKinematics(m(), qp).X_WL[static_cast<size_t>(l)].linear();
    const Eigen::Matrix3d Rm = ForwardKinematics(m(), qm).X_WL[static_cast<size_t>(l)].linear();
    const Eigen::AngleAxisd delta(Rp * Rm.transpose());
    const Eigen::Vector3d w = delta.axis() * delta.angle() / (2 * kFiniteDifferenceStep);
    EXPECT_LT((J.block<3, 1>(0, d) - w).norm(), kFiniteDifferenceTolerance) << m().dof_name(d);
  }
}

TEST_F(KinematicsTest, CentreOfMassJacobianMatchesFiniteDifferences) {
  const Eigen::VectorXd q = RandomQ(11);
  const Kinematics kin = ForwardKinematics(m(), q);
  const Eigen::Matrix3Xd J = CenterOfMassJacobian(m(), kin);
  for (int d = 0; d < m().num_dofs(); ++d) {
    Eigen::VectorXd qp = q, qm = q;
    qp[d] += kFiniteDifferenceStep;
    qm[d] -= kFiniteDifferenceStep;
    const Eigen::Vector3d fd = (CenterOfMass(m(), ForwardKinematics(m(), qp)) -
                                CenterOfMass(m(), ForwardKinematics(m(), qm))) /
                               (2 * kFiniteDifferenceStep);
    EXPECT_LT((J.col(d) - fd).norm(), kFiniteDifferenceTolerance) << m().dof_name(d);
  }
}

TEST_F(KinematicsTest, LimbMomentumIsMassTimesCentreOfMassVelocity) {
  // d/dt (m c) over the limb's links, by finite differences along qdot.
  const Eigen::VectorXd q = RandomQ(5);
  Eigen::VectorXd qdot = Eigen::VectorXd::Zero(m().num_dofs());
  for (int d = 0; d < m().num_dofs(); ++d) qdot[d] = std::sin(1.0 + d);
  const Eigen::Vector3d v_WB(0.3, -0.1, 0.05), w_WB(0.2, 0.4, -0.3);
  const auto& links = m().limb(LimbId::kRArm).links;
  const Kinematics kin = ForwardKinematics(m(), q);
  const Eigen::Vector3d p = LinearMomentum(m(), kin, links, v_WB, w_WB, qdot);
  auto mass_times_com = [&](double t) {
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.translation() = v_WB * t;
    X_WB.linear() = Eigen::AngleAxisd(w_WB.norm() * t, w_WB.normalized()).toRotationMatrix();
    Kinematics k;
    ForwardKinematics(m(), X_WB, q + qdot * t, &k);
    double mass = 0;
    const Eigen::Vector3d c = CenterOfMassOf(m(), k, links, &mass);
    return Eigen::Vector3d(mass * c);
  };
  const double h = kFiniteDifferenceStep;
  const Eigen::Vector3d fd = (mass_times_com(h) - mass_times_com(-h)) / (2 * h);
  EXPECT_LT((p - fd).norm(), kFiniteDifferenceTolerance);
}

TEST_F(KinematicsTest, LeftAndRightAreMirrorImages) {
  // Mirror in the x-z plane: y -> -y. A joint's mirrored angle keeps its sign
  // when the right axis is the mirrored left axis as an axial vector (pitch,
  // HipYawPitch) and flips otherwise (roll, yaw).
  const Eigen::Matrix3d M = Eigen::Vector3d(1, -1, 1).asDiagonal();
  for (unsigned seed : {3u, 4u}) {
    const Eigen::VectorXd q = RandomQ(seed);
    Eigen::VectorXd q_mirror = q;
    for (int d = 0; d < m().num_dofs(); ++d) {
      const std::string& name = m().dof_name(d);
      if (name[0] != 'L' && name[0] != 'R') {
        // Head: yaw flips, pitch keeps.
        q_mirror[d] = name == "HeadYaw" ? -q[d] : q[d];
        continue;
      }
      std::string other = name;
      other[0] = name[0] == 'L' ? 'R' : 'L';
      const int od = m().FindDof(other);
      const Eigen::Vector3d axial = -(M * m().dof_joint(od).axis_J);
      const double sign = axial.dot(m().dof_joint(d).axis_J) > 0 ? 1.0 : -1.0;
      q_mirror[d] = sign * q[od];
    }
    const Kinematics a = ForwardKinematics(m(), q);
    const Kinematics b = ForwardKinematics(m(), q_mirror);
    for (size_t l = 0; l < m().links().size(); ++l) {
      std::string name = m().links()[l].name;
      if (name.rfind("l_", 0) == 0) name[0] = 'r';
      else if (name.rfind("r_", 0) == 0) name[0] = 'l';
      const Eigen::Vector3d mirrored = M * b.X_WL[static_cast<size_t>(m().FindLink(name))].translation();
      EXPECT_LT((a.X_WL[l].translation() - mirrored).norm(), kMirrorTolerance)
          << m().links()[l].name << " seed " << seed;
    }
  }
}

TEST_F(KinematicsTest, GuardPoseKeepsTheSolesFlatAndTheFistsUp) {
  Eigen::VectorXd q;
  ASSERT_TRUE(NamedPose(m(), "guard", &q));
  const Kinematics kin = ForwardKinematics(m(), q);
  for (const char* sole : {"l_sole", "r_sole"}) {
    const Eigen::Matrix3d R = kin.X_WL[static_cast<size_t>(m().FindLink(sole))].linear();
    EXPECT_LT((R - Eigen::Matrix3d::Identity()).norm(), 1e-12) << sole;
  }
  const Eigen::Vector3d head = Origin(kin, "head");
  for (const char* fist : {"l_fist", "r_fist"}) {
    const Eigen::Vector3d p = Origin(kin, fist);
    EXPECT_GT(p.x(), 0.06) << fist;          // in front of the face (the head sphere's front)
    EXPECT_GT(p.z(), head.z()) << fist;      // above the neck joint
    EXPECT_LT(std::abs(p.y()), 0.08) << fist;
  }
}

}  // namespace
}  // namespace naobox::robots
