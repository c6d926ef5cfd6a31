// Internal to planner: the IK step without its copies, for loops that take
// thousands of steps (punch.cc). ik.cc's IkStep is this on a copy of q.
#pragma once

#include <Eigen/Core>

#include "naobox/planner/ik.h"
#include "naobox/robots/kinematics.h"
#include "naobox/robots/robot_model.h"

namespace naobox::planner::internal {

// IkStep in place: *q (whose kinematics are `kin`) becomes the step's
// configuration; returns the number of joint commands not executed.
int IkStepInPlace(const robots::RobotModel& model, const robots::Kinematics& kin, robots::LimbId limb,
                  const Eigen::Vector3d& dp_W, const IkOptions& options, Eigen::VectorXd* q);

}  // namespace naobox::planner::internal
