// Internal to scenarios: the render::Scene snapshot of an arena.
#pragma once

#include "naobox/arena/arena.h"
#include "naobox/render/scene.h"

namespace naobox::scenarios {

// Robots' visual shapes at their link poses, coloured per robot and role
// (shell, joint, fist), the ring, and a marker on each recent hit.
render::Scene BuildScene(const arena::Arena& arena, const std::string& title);

}  // namespace naobox::scenarios
