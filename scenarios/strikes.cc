#include "strikes.h"

#include <algorithm>

namespace naobox::scenarios {
namespace {

bool InLimb(const robots::RobotModel& model, robots::LimbId id, int link) {
  const auto& links = model.limb(id).links;
  return std::find(links.begin(), links.end(), link) != links.end();
}

}  // namespace

void StrikeTracker::Start(const Action& action, arena::Arena* arena) {
  StrikeRecord record;
  record.action = &action;
  record.robot = action.robot;
  record.t_start_s = arena->time_s();
  switch (action.kind) {
    case Action::Kind::kPunch:
      record.kind = "punch";
      record.limb = action.punch.limb;
      record.target = action.punch.target;
      record.planner = action.punch.planner;
      record.timing = action.punch.timing;
      break;
    case Action::Kind::kStepStrike:
      record.kind = "step_strike";
      record.limb = action.step_strike.limb;
      record.target = action.step_strike.target;
      record.planner = action.step_strike.planner;
      record.timing = action.step_strike.timing;
      break;
    case Action::Kind::kKick:
      record.kind = "kick";
      record.limb = action.kick.limb;
      record.target = action.kick.target;
      record.timing = action.kick.timing;
      break;
    case Action::Kind::kPose:
      return;
  }
  throw ScenarioError(record.kind + " actions need the planner, which this build does not have yet");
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
