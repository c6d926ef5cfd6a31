// The limb's inverse dynamics against quantities computed another way: the
// gravity torques as the gradient of the potential energy, the mass matrix
// from the links' Jacobians, and the power balance d/dt(kinetic energy) =
// qd . (tau - g) along a motion.
#include <random>

#include <gtest/gtest.h>

#include "naobox/robots/dynamics.h"
#include "naobox/robots/kinematics.h"
#include "naobox/robots/robot_model.h"

namespace naobox::robots {
namespace {

const std::string kNaoUrdf = std::string(NAOBOX_SOURCE_DIR) + "/robots/nao/nao.urdf";

class DynamicsTest : public ::testing::TestWithParam<LimbId> {
 protected:
  static void SetUpTestSuite() { model_ = new RobotModel(RobotModel::LoadFile(kNaoUrdf)); }
  static void TearDownTestSuite() { delete model_; }
  const RobotModel& m() const { return *model_; }
  const Limb& limb() const { return m().limb(GetParam()); }
  Eigen::VectorXd RandomQ(unsigned seed) const {
    std::mt19937 rng(seed);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(m().num_dofs());
    for (int d : limb().dofs) {
      const Joint& j = m().dof_joint(d);
      q[d] = std::uniform_real_distribution<double>(j.lower_rad, j.upper_rad)(rng);
    }
    return q;
  }
  Eigen::VectorXd Random(unsigned seed, double scale) const {
    std::mt19937 rng(seed);
    Eigen::VectorXd v(static_cast<Eigen::Index>(limb().dofs.size()));
    for (Eigen::Index k = 0; k < v.size(); ++k) v[k] = std::uniform_real_distribution<double>(-scale, scale)(rng);
    return v;
  }
  Eigen::VectorXd WithLimb(Eigen::VectorXd q, const Eigen::VectorXd& limb_q) const {
    for (size_t k = 0; k < limb().dofs.size(); ++k) q[limb().dofs[k]] = limb_q[static_cast<Eigen::Index>(k)];
    return q;
  }
  Eigen::VectorXd LimbOf(const Eigen::VectorXd& q) const {
    Eigen::VectorXd out(static_cast<Eigen::Index>(limb().dofs.size()));
    for (size_t k = 0; k < limb().dofs.size(); ++k) out[static_cast<Eigen::Index>(k)] = q[limb().dofs[k]];
    return out;
  }
  // The base pose: tilted, so that gravity is not along a model axis.
  static Eigen::Isometry3d Base() {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    X.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
    return X;
  }
  double Potential(const Eigen::VectorXd& q) const {
    Kinematics kin;
    ForwardKinematics(m(), Base(), q, &kin);
    double mass = 0.0;
    const Eigen::Vector3d c = CenterOfMassOf(m(), kin, limb().links, &mass);
    return -mass * kGravity_W.dot(c);
  }
  // M from the links' CoM Jacobians: sum of m Jv^T Jv + Jw^T I Jw, plus the armature.
  Eigen::MatrixXd MassMatrix(const Kinematics& kin) const {
    const auto n = static_cast<Eigen::Index>(limb().dofs.size());
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
    for (int link : limb().links) {
      const Link& l = m().link(link);
      const Eigen::MatrixXd J = SelectColumns(FrameJacobian(m(), kin, link, l.p_LCom), limb().dofs);
      const Eigen::Matrix3d R = kin.X_WL[static_cast<size_t>(link)].linear();
      const Eigen::Matrix3d I_W = R * l.I_Com_L * R.transpose();
      M += l.mass_kg * J.bottomRows(3).transpose() * J.bottomRows(3) + J.topRows(3).transpose() * I_W * J.topRows(3);
    }
    for (Eigen::Index k = 0; k < n; ++k) M(k, k) += m().dof_joint(limb().dofs[static_cast<size_t>(k)]).armature_kg_m2();
    return M;
  }
  static RobotModel* model_;
};
RobotModel* DynamicsTest::model_ = nullptr;

// Central differences of an energy of order 1 J with step 1e-6: truncation
// ~1e-12, rounding ~1e-16 / 1e-6 = 1e-10 N m.
constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-7;

TEST_P(DynamicsTest, HoldingTorqueIsTheGradientOfThePotentialEnergy) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::VectorXd q = RandomQ(seed);
    Kinematics kin;
    ForwardKinematics(m(), Base(), q, &kin);
    const auto n = static_cast<Eigen::Index>(limb().dofs.size());
    const Eigen::VectorXd g = LimbInverseDynamics(m(), kin, limb(), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
    for (Eigen::Index k = 0; k < n; ++k) {
      Eigen::VectorXd hi = q, lo = q;
      hi[limb().dofs[static_cast<size_t>(k)]] += kStep;
      lo[limb().dofs[static_cast<size_t>(k)]] -= kStep;
      EXPECT_NEAR(g[k], (Potential(hi) - Potential(lo)) / (2 * kStep), kTolerance) << "seed " << seed << " dof " << k;
    }
  }
}

TEST_P(DynamicsTest, AccelerationTermIsTheMassMatrixWithArmature) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    Kinematics kin;
    ForwardKinematics(m(), Base(), RandomQ(seed), &kin);
    const auto n = static_cast<Eigen::Index>(limb().dofs.size());
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const Eigen::VectorXd qdd = Random(seed + 100, 50.0);
    const Eigen::VectorXd tau = LimbInverseDynamics(m(), kin, limb(), zero, qdd) -
                                LimbInverseDynamics(m(), kin, limb(), zero, zero);
    EXPECT_LT((tau - MassMatrix(kin) * qdd).norm(), 1e-12 * (1.0 + tau.norm())) << "seed " << seed;
  }
}

// Along q(t) = q0 + qd0 t + qdd t^2 / 2, the rate of change of the kinetic
// energy 1/2 qd^T M(q) qd at t = 0 equals the power of the joint torques
// less gravity's: qd0 . (tau(q0, qd0, qdd) - g(q0)). The velocity terms
// (Coriolis, centrifugal) do no work but must be right for this to hold.
TEST_P(DynamicsTest, PowerBalanceHoldsAlongAMotion) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::VectorXd q0 = RandomQ(seed);
    const Eigen::VectorXd qd0 = Random(seed + 200, 5.0), qdd = Random(seed + 300, 50.0);
    auto kinetic = [&](double t) {
      const Eigen::VectorXd q = WithLimb(q0, LimbOf(q0) + qd0 * t + 0.5 * qdd * t * t);
      const Eigen::VectorXd qd = qd0 + qdd * t;
      Kinematics kin;
      ForwardKinematics(m(), Base(), q, &kin);
      return 0.5 * qd.dot(MassMatrix(kin) * qd);
    };
    const double h = 1e-5;
    const double dT = (kinetic(h) - kinetic(-h)) / (2 * h);
    Kinematics kin;
    ForwardKinematics(m(), Base(), q0, &kin);
    const auto n = static_cast<Eigen::Index>(limb().dofs.size());
    const Eigen::VectorXd tau = LimbInverseDynamics(m(), kin, limb(), qd0, qdd) -
                                LimbInverseDynamics(m(), kin, limb(), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
    EXPECT_NEAR(qd0.dot(tau), dT, 1e-6 * (1.0 + std::abs(dT))) << "seed " << seed;
    // And the velocity terms are not zero (so the test can fail on them).
    const Eigen::VectorXd velocity_terms =
        LimbInverseDynamics(m(), kin, limb(), qd0, Eigen::VectorXd::Zero(n)) -
        LimbInverseDynamics(m(), kin, limb(), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
    EXPECT_GT(velocity_terms.norm(), 1e-4);
  }
}

// The velocity terms from Lagrange's equations: C(q, qd) qd = (dM/dt) qd -
// 1/2 d/dq (qd^T M qd), with M from the Jacobians and both derivatives by
// central differences. (The gyroscopic terms do no work: the power balance
// above cannot see them; this can.)
TEST_P(DynamicsTest, VelocityTermsFollowLagrangesEquations) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::VectorXd q0 = RandomQ(seed);
    const Eigen::VectorXd qd = Random(seed + 400, 5.0);
    const auto n = static_cast<Eigen::Index>(limb().dofs.size());
    auto M = [&](const Eigen::VectorXd& limb_q) {
      Kinematics kin;
      ForwardKinematics(m(), Base(), WithLimb(q0, limb_q), &kin);
      return MassMatrix(kin);
    };
    const double h = 1e-6;
    const Eigen::VectorXd q = LimbOf(q0);
    const Eigen::MatrixXd M_dot = (M(q + h * qd) - M(q - h * qd)) / (2 * h);
    Eigen::VectorXd expected = M_dot * qd;
    for (Eigen::Index k = 0; k < n; ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, k) * h;
      expected[k] -= 0.5 * (qd.dot(M(q + e) * qd) - qd.dot(M(q - e) * qd)) / (2 * h);
    }
    Kinematics kin;
    ForwardKinematics(m(), Base(), q0, &kin);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const Eigen::VectorXd velocity_terms =
        LimbInverseDynamics(m(), kin, limb(), qd, zero) - LimbInverseDynamics(m(), kin, limb(), zero, zero);
    EXPECT_GT(velocity_terms.norm(), 1e-4) << "seed " << seed;
    EXPECT_LT((velocity_terms - expected).norm(), 1e-6 * (1.0 + expected.norm())) << "seed " << seed;
  }
}

TEST_P(DynamicsTest, WrongSizesThrow) {
  Kinematics kin;
  ForwardKinematics(m(), Base(), RandomQ(1), &kin);
  EXPECT_THROW(LimbInverseDynamics(m(), kin, limb(), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)),
               std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Limbs, DynamicsTest, ::testing::Values(LimbId::kRArm, LimbId::kLArm, LimbId::kRLeg),
                         [](const ::testing::TestParamInfo<LimbId>& p) { return std::string(LimbName(p.param)); });

}  // namespace
}  // namespace naobox::robots
