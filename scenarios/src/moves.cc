#include "moves.h"

namespace naobox::scenarios {

MoveFootsteps PlanMoveFootsteps(const arena::Arena& arena, int robot, const planner::WalkDef& walk) {
  MoveFootsteps out;
  Eigen::Vector3d forward = arena.state(robot).X_WB.linear().col(0);
  forward.z() = 0.0;
  if (forward.norm() > 1e-6) out.forward_W = forward.normalized();
  const robots::RobotModel& model = arena.model(robot);
  const auto sole = [&](planner::Side side) -> const Eigen::Isometry3d& {
    return arena.state(robot).kin.X_WL[static_cast<size_t>(model.limb(planner::LegOf(side)).tip_link)];
  };
  out.footsteps = planner::PlanWalk(sole(planner::Side::kLeft), sole(planner::Side::kRight), out.forward_W, walk);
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
