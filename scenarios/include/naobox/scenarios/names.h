// The names a scenario may use for limbs, targets, planners, timings and
// cameras: one list each, shared by validation, --help and the docs.
#pragma once

#include <string>
#include <vector>

namespace naobox::scenarios {

const std::vector<std::string>& PunchLimbNames();  // LArm, RArm
const std::vector<std::string>& KickLimbNames();   // LLeg, RLeg
const std::vector<std::string>& TargetNames();     // head, torso
const std::vector<std::string>& PlannerNames();    // straight, potential_field
const std::vector<std::string>& TimingNames();     // none, bezier
const std::vector<std::string>& CameraNames();     // side, front, overhead, attacker, orbit, strike

}  // namespace naobox::scenarios
