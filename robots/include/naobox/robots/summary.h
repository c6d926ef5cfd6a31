// Whole-model figures: bounds, standing height, reach.
#pragma once

#include <Eigen/Core>

#include "naobox/robots/kinematics.h"
#include "naobox/robots/robot_model.h"

namespace naobox::robots {

// Axis-aligned bounds in world (m).
struct Aabb {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-1e300);
  void Extend(const Eigen::Vector3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
};

// Exact world bounds of one shape placed at X_WS.
Aabb ShapeBounds(const Shape& shape, const Eigen::Isometry3d& X_WS);

// Bounds of every collision shape of the model in configuration `kin`.
Aabb CollisionBounds(const RobotModel& model, const Kinematics& kin);

// Height from the soles (l_sole, r_sole) to the top of the highest collision
// shape, legs straight (zero pose).
double StandingHeight(const RobotModel& model);

// Distance from the limb's first joint to its tip frame in the zero pose.
double LimbReach(const RobotModel& model, LimbId limb);

}  // namespace naobox::robots
