// Internal to scenarios: the render::Scene snapshot of an arena.
#pragma once

#include "naobox/arena/arena.h"
#include "naobox/render/scene.h"

namespace naobox::scenarios {

// Hits last a few milliseconds; a marker stays this long so frames show it.
inline constexpr double kMarkerPersistence_s = 0.3;
// Only blows at least this strong get a marker (touches and pushes are noise).
inline constexpr double kMarkerMinImpulse_n_s = 0.02;

// Robots' visual shapes at their link poses, coloured per robot and role
// (shell, joint, fist), the ring, a marker on each recent blow labelled with
// its final impact impulse, and the strike camera's focus: the fist or sole
// of the last blow landed with the opponent's head and torso, seen from that
// limb's side (before any blow, both upper bodies from red's right), turning
// smoothly to a fist in flight (one reaching 1-3 cm and more ahead of its
// start-pose place). A function of the arena's state alone.
render::Scene BuildScene(const arena::Arena& arena, const std::string& title);

}  // namespace naobox::scenarios
