// Internal to scenarios: a move action's ZMP walk planned from the arena's
// state now, as the simulation starts it and a boxer checks it before it
// chooses to walk (docs/scenarios.md, "move"; docs/fight.md).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "naobox/arena/arena.h"
#include "naobox/planner/whole_body.h"
#include "naobox/scenarios/scenario.h"

namespace naobox::scenarios {

// A robot's sole frame (world), and its place: the midpoint of its soles.
const Eigen::Isometry3d& SolePose(const arena::Arena& arena, int robot, planner::Side side);
Eigen::Vector3d SoleMidpoint(const arena::Arena& arena, int robot);

struct MoveFootsteps {
  // The torso's heading on the floor, in which the move's forward_m and
  // left_m are taken; +x when the torso is level with the floor's vertical
  // (a fallen robot's first footstep then fails to plan, and says so).
  Eigen::Vector3d forward_W = Eigen::Vector3d::UnitX();
  std::vector<planner::WalkStep> footsteps;
};
MoveFootsteps PlanMoveFootsteps(const arena::Arena& arena, int robot, const planner::WalkDef& walk);

// The ZMP preview gait through `footsteps` from the robot's state now, under
// the servo's tick and speed limit.
planner::GaitPlan PlanMoveGait(const arena::Arena& arena, int robot, const MoveAction& move,
                               const std::vector<planner::WalkStep>& footsteps);

}  // namespace naobox::scenarios
