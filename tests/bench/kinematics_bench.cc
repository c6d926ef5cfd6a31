// Forward kinematics of the whole body and the arm Jacobian.
#include <benchmark/benchmark.h>

#include "naobox/robots/kinematics.h"
#include "naobox/robots/poses.h"
#include "naobox/robots/robot_model.h"

namespace {

using naobox::robots::LimbId;
using naobox::robots::RobotModel;

const RobotModel& Nao() {
  static const RobotModel model =
      RobotModel::LoadFile(std::string(NAOBOX_SOURCE_DIR) + "/robots/nao/nao.urdf");
  return model;
}

Eigen::VectorXd Guard() {
  Eigen::VectorXd q;
  naobox::robots::NamedPose(Nao(), "guard", &q);
  return q;
}

void BM_ForwardKinematicsWholeBody(benchmark::State& state) {
  const Eigen::VectorXd q = Guard();
  naobox::robots::Kinematics kin;
  for (auto _ : state) {
    naobox::robots::ForwardKinematics(Nao(), Eigen::Isometry3d::Identity(), q, &kin);
    benchmark::DoNotOptimize(kin.X_WL.back());
  }
}
BENCHMARK(BM_ForwardKinematicsWholeBody);

void BM_ArmPointJacobian(benchmark::State& state) {
  const Eigen::VectorXd q = Guard();
  const auto kin = naobox::robots::ForwardKinematics(Nao(), q);
  const auto& arm = Nao().limb(LimbId::kRArm);
  for (auto _ : state) {
    Eigen::MatrixXd J = naobox::robots::SelectColumns(
        naobox::robots::PointJacobian(Nao(), kin, arm.tip_link, Eigen::Vector3d::Zero()), arm.dofs);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_ArmPointJacobian);

void BM_CenterOfMassJacobian(benchmark::State& state) {
  const Eigen::VectorXd q = Guard();
  const auto kin = naobox::robots::ForwardKinematics(Nao(), q);
  for (auto _ : state) {
    Eigen::Matrix3Xd J = naobox::robots::CenterOfMassJacobian(Nao(), kin);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_CenterOfMassJacobian);

}  // namespace
