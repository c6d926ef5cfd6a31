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

const std::vector<std::string>& TargetNames() { return planner::TargetNames(); }
const std::vector<std::string>& PlannerNames() { return planner::PlannerNames(); }
const std::vector<std::string>& TimingNames() { return planner::TimingNames(); }

const std::vector<std::string>& CameraNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (std::string_view n : render::CameraPresetNames()) out.emplace_back(n);
    return out;
  }();
  return names;
}

}  // namespace naobox::scenarios
