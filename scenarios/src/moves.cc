#include "moves.h"

namespace naobox::scenarios {

const Eigen::Isometry3d& SolePose(const arena::Arena& arena, int robot, planner::Side side) {
  const int sole = arena.model(robot).limb(planner::LegOf(side)).tip_link;
  return arena.state(robot).kin.X_WL[static_cast<size_t>(sole)];
}

Eigen::Vector3d SoleMidpoint(const arena::Arena& arena, int robot) {
  return 0.5 * (SolePose(arena, robot, planner::Side::kLeft).translation() +
                SolePose(arena, robot, planner::Side::kRight).translation());
}

MoveFootsteps PlanMoveFootsteps(const arena::Arena& arena, int robot, const planner::WalkDef& walk) {
  MoveFootsteps out;
  Eigen::Vector3d forward = arena.state(robot).X_WB.linear().col(0);
  forward.z() = 0.0;
  if (forward.norm() > 1e-6) out.forward_W = forward.normalized();
  out.footsteps = planner::PlanWalk(SolePose(arena, robot, planner::Side::kLeft),
                                    SolePose(arena, robot, planner::Side::kRight), out.forward_W, walk);
  return out;
}

planner::GaitPlan PlanMoveGait(const arena::Arena& arena, int robot, const MoveAction& move,
                               const std::vector<planner::WalkStep>& footsteps) {
  const arena::RobotState& me = arena.state(robot);
  planner::GaitDef def = move.gait;
  def.tick_s = arena.def().servo.tick_s;
  def.max_step_deg = arena.def().servo.max_step_deg;
  def.speed_limit_rad_s = arena.servo(robot).limit_rad_s();
  return planner::PlanGait(arena.model(robot), me.X_WB, me.q, footsteps, def);
}

}  // namespace naobox::scenarios
