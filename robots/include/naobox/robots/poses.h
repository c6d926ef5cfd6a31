// Named configurations ("zero", "stand", "guard"), written by joint name so
// that any model with the Aldebaran joint names can use them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "naobox/robots/robot_model.h"

namespace naobox::robots {

// The names NamedPose accepts.
const std::vector<std::string>& PoseNames();

// Fills q (size num_dofs) with the named pose, clamped into the joint limits
// (the straight-arm zero pose lies 2 degrees outside ElbowRoll's range) and
// with mimic joints applied. Returns false for an unknown name.
bool NamedPose(const RobotModel& model, std::string_view name, Eigen::VectorXd* q);

// Knee bend of the guard pose: HipPitch = -a, KneePitch = 2a, AnklePitch = -a
// keeps the torso upright and the soles flat.
inline constexpr double kGuardKneeBendRad = 0.35;

}  // namespace naobox::robots
