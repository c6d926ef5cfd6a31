#include "naobox/scenarios/names.h"

#include "naobox/planner/punch.h"
#include "naobox/render/camera.h"

namespace naobox::scenarios {

const std::vector<std::string>& PunchLimbNames() {
  static const std::vector<std::string> names{"LArm", "RArm"};
  return names;
}

const std::vector<std::string>& KickLimbNames() {
  static const std::vector<std::string> names{"LLeg", "RLeg"};
  return names;
}

const std::vector<std::string>& TargetNames() {
  static const std::vector<std::string> names{std::string(planner::TargetName(planner::Target::kHead)),
                                              std::string(planner::TargetName(planner::Target::kTorso))};
  return names;
}

const std::vector<std::string>& PlannerNames() {
  static const std::vector<std::string> names{
      std::string(planner::PathPlannerName(planner::PathPlanner::kStraight)),
      std::string(planner::PathPlannerName(planner::PathPlanner::kPotentialField))};
  return names;
}

const std::vector<std::string>& TimingNames() {
  static const std::vector<std::string> names{std::string(planner::TimingName(planner::Timing::kNone)),
                                              std::string(planner::TimingName(planner::Timing::kBezier))};
  return names;
}

const std::vector<std::string>& CameraNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (std::string_view n : render::CameraPresetNames()) out.emplace_back(n);
    return out;
  }();
  return names;
}

}  // namespace naobox::scenarios
