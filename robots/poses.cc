#include "naobox/robots/poses.h"

#include <utility>

#include "naobox/robots/kinematics.h"

namespace naobox::robots {
namespace {

using JointAngles = std::vector<std::pair<std::string_view, double>>;

JointAngles Legs(double bend) {
  return {{"LHipPitch", -bend}, {"LKneePitch", 2 * bend}, {"LAnklePitch", -bend},
          {"RHipPitch", -bend}, {"RKneePitch", 2 * bend}, {"RAnklePitch", -bend}};
}

JointAngles PoseAngles(std::string_view name) {
  if (name == "zero") return {};
  if (name == "stand") {
    // Arms hanging at the sides, legs straight.
    return {{"LShoulderPitch", 1.5}, {"RShoulderPitch", 1.5}, {"LShoulderRoll", 0.15},
            {"RShoulderRoll", -0.15}, {"LElbowRoll", -0.05}, {"RElbowRoll", 0.05}};
  }
  if (name == "guard") {
    // Fists up in front of the face, forearms near vertical, knees bent.
    JointAngles a = Legs(kGuardKneeBendRad);
    const JointAngles arms = {
        {"LShoulderPitch", -0.36}, {"LShoulderRoll", 0.0},  {"LElbowYaw", -0.95},
        {"LElbowRoll", -1.50},     {"LWristYaw", 0.0},      {"RShoulderPitch", -0.36},
        {"RShoulderRoll", 0.0},    {"RElbowYaw", 0.95},     {"RElbowRoll", 1.50},
        {"RWristYaw", 0.0}};
    a.insert(a.end(), arms.begin(), arms.end());
    return a;
  }
  return {{"<unknown>", 0.0}};
}

}  // namespace

const std::vector<std::string>& PoseNames() {
  static const std::vector<std::string> names{"zero", "stand", "guard"};
  return names;
}

bool NamedPose(const RobotModel& model, std::string_view name, Eigen::VectorXd* q) {
  bool known = false;
  for (const auto& n : PoseNames()) known = known || n == name;
  if (!known) return false;
  Eigen::VectorXd out = Eigen::VectorXd::Zero(model.num_dofs());
  for (const auto& [joint, angle] : PoseAngles(name)) {
    const int dof = model.FindDof(joint);
    if (dof >= 0) out[dof] = angle;
  }
  ApplyMimic(model, &out);
  *q = ClampToLimits(model, out);
  return true;
}

}  // namespace naobox::robots
