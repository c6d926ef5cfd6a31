#include "strikes.h"

#include <algorithm>
#include <cmath>

#include "naobox/planner/punch.h"

namespace naobox::scenarios {
namespace {

bool InLimb(const robots::RobotModel& model, robots::LimbId id, int link) {
  const auto& links = model.limb(id).links;
  return std::find(links.begin(), links.end(), link) != links.end();
}

// The first servo tick at or after t: trajectories start on the tick grid.
double NextTick(double t, double tick) { return std::ceil(t / tick - 1e-9) * tick; }

}  // namespace

planner::PunchPlan PlanPunchAction(const Action& action, const arena::Arena& arena) {
  const int r = action.robot;
  planner::PunchRequest request;
  const PunchAction& p = action.punch;
  robots::ParseLimbName(p.limb, &request.limb);
  planner::ParseTarget(p.target, &request.target);
  planner::ParsePlanner(p.planner, &request.planner);
  planner::ParseTiming(p.timing, &request.timing);
  request.tick_s = arena.def().servo.tick_s;
  request.max_step_deg = arena.def().servo.max_step_deg;
  const arena::RobotState& me = arena.state(r);
  const arena::RobotState& them = arena.state(1 - r);
  planner::OpponentGeometry opponent{&arena.model(1 - r), them.X_WB, them.q};
  return planner::PlanPunch(arena.model(r), me.X_WB, me.q, opponent, request);
}

void StrikeTracker::Start(const Action& action, arena::Arena* arena) {
  StrikeRecord record;
  record.action = &action;
  record.robot = action.robot;
  record.t_start_s = arena->time_s();
  switch (action.kind) {
    case Action::Kind::kPunch: {
      record.kind = "punch";
      record.limb = action.punch.limb;
      record.target = action.punch.target;
      record.planner = action.punch.planner;
      record.timing = action.punch.timing;
      const planner::PunchPlan plan = PlanPunchAction(action, *arena);
      record.plan_status = std::string(planner::PlanStatusName(plan.status));
      record.waypoints = static_cast<int>(plan.raw_waypoints.size());
      record.feature_waypoints = static_cast<int>(plan.feature_waypoints.size());
      record.attack_direction_W = plan.attack_direction_W;
      record.note = plan.message;
      if (plan.ok() && !plan.samples.empty()) {
        arena::JointTrajectory trajectory;
        trajectory.t_start_s = NextTick(arena->time_s(), plan.tick_s);
        trajectory.tick_s = plan.tick_s;
        trajectory.dofs = plan.dofs;
        trajectory.samples = plan.samples;
        record.planned = true;
        record.trajectory_ticks = static_cast<int>(plan.samples.size());
        record.t_start_s = trajectory.t_start_s;
        arena->CommandTrajectory(action.robot, std::move(trajectory));
      }
      break;
    }
    case Action::Kind::kStepStrike:
      record.kind = "step_strike";
      record.limb = action.step_strike.limb;
      record.target = action.step_strike.target;
      record.planner = action.step_strike.planner;
      record.timing = action.step_strike.timing;
      record.note = "step_strike is not available in this build";
      break;
    case Action::Kind::kKick:
      record.kind = "kick";
      record.limb = action.kick.limb;
      record.target = action.kick.target;
      record.timing = action.kick.timing;
      record.note = "kick is not available in this build";
      break;
    case Action::Kind::kPose:
      return;
  }
  records_.push_back(record);
}

void StrikeTracker::Update(const arena::Arena& arena) {
  const auto& hits = arena.ledger().hits;
  // New hits: the first contact of a strike's limb with the opponent.
  for (; hits_seen_ < hits.size(); ++hits_seen_) {
    const arena::Hit& hit = hits[hits_seen_];
    if (hit.striker.kind != arena::BodyRef::Kind::kRobot ||
        hit.struck.kind != arena::BodyRef::Kind::kRobot) {
      continue;
    }
    for (StrikeRecord& s : records_) {
      if (s.contact || !s.planned || hit.striker.index != s.robot) continue;
      const robots::RobotModel& attacker = arena.model(s.robot);
      robots::LimbId limb;
      if (!robots::ParseLimbName(s.limb, &limb) || !InLimb(attacker, limb, hit.striker.link)) continue;
      if (hit.t_start_s + 1e-12 < s.t_start_s) continue;
      const robots::RobotModel& defender = arena.model(hit.struck.index);
      s.contact = true;
      s.hit_index = static_cast<int>(hits_seen_);
      s.struck_link = defender.link(hit.struck.link).name;
      s.hit = s.struck_link == s.target;
      s.blocked = InLimb(defender, robots::LimbId::kLArm, hit.struck.link) ||
                  InLimb(defender, robots::LimbId::kRArm, hit.struck.link);
      s.t_contact_s = hit.t_start_s;
      s.fist_speed_m_s = hit.striking_point_speed_m_s;
      s.limb_momentum_kg_m_s = hit.limb_momentum_W.dot(s.attack_direction_W);
      s.body_momentum_kg_m_s = hit.body_momentum_W.dot(s.attack_direction_W);
      break;
    }
  }
  // The impulse of a hit grows while it lasts.
  for (StrikeRecord& s : records_) {
    if (s.hit_index < 0) continue;
    const arena::Hit& hit = hits[static_cast<size_t>(s.hit_index)];
    s.contact_impulse_W = hit.impulse_W;
    s.contact_impulse_n_s = hit.impulse_n_s();
  }
}

}  // namespace naobox::scenarios
