// Shared fixtures of the planner tests: the Nao model and the Table I setup
// (docs/planner.md): red at the origin facing +x, blue 0.275 m away facing -x,
// both in guard, torso origins at the guard's standing height.
#pragma once

#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include "naobox/planner/punch.h"
#include "naobox/robots/poses.h"
#include "naobox/robots/robot_model.h"

namespace naobox::planner::testing {

inline const robots::RobotModel& Nao() {
  static const robots::RobotModel model =
      robots::RobotModel::LoadFile(std::string(NAOBOX_SOURCE_DIR) + "/robots/nao/nao.urdf");
  return model;
}

inline Eigen::VectorXd Pose(const char* name) {
  Eigen::VectorXd q;
  robots::NamedPose(Nao(), name, &q);
  return q;
}

// The Table I distance, torso to torso (docs/planner.md, "Table I setup").
inline constexpr double kTableDistance_m = 0.275;
// Torso origin above the floor in guard (the arena computes ~0.32 m); the
// planning tests only need the two robots at the same height.
inline constexpr double kTorsoHeight_m = 0.32;

inline Eigen::Isometry3d RedPose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << 0.0, 0.0, kTorsoHeight_m;
  return X;
}

inline Eigen::Isometry3d BluePose(double distance_m = kTableDistance_m) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << distance_m, 0.0, kTorsoHeight_m;
  X.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

inline OpponentGeometry Blue(const char* pose = "guard", double distance_m = kTableDistance_m) {
  return {&Nao(), BluePose(distance_m), Pose(pose)};
}

}  // namespace naobox::planner::testing
