#include "strikes.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "naobox/planner/momentum_bound.h"
#include "naobox/planner/punch.h"
#include "naobox/planner/whole_body.h"
#include "naobox/robots/kinematics.h"
#include "naobox/robots/summary.h"

namespace naobox::scenarios {
namespace {

bool InLimb(const robots::RobotModel& model, robots::LimbId id, int link) {
  const auto& links = model.limb(id).links;
  return std::find(links.begin(), links.end(), link) != links.end();
}

// A strike's contact counts until this long after its trajectory ends: the
// servos lag their setpoints and the follow-through settles.
constexpr double kStrikeSettle_s = 0.3;

// What a strike's record says of its punch plan.
void RecordPlan(const planner::PunchPlan& plan, StrikeRecord* record) {
  record->plan_status = std::string(planner::PlanStatusName(plan.status));
  record->waypoints = static_cast<int>(plan.raw_waypoints.size());
  record->feature_waypoints = static_cast<int>(plan.feature_waypoints.size());
  record->attack_direction_W = plan.attack_direction_W;
  record->note = plan.message;
}

// The names and ids of what a punch request strikes with, for the record.
void Name(const planner::PunchRequest& request, StrikeRecord* record) {
  record->limb_id = request.limb;
  record->target_id = request.target;
  record->limb = robots::LimbName(request.limb);
  record->target = planner::TargetName(request.target);
  record->planner = planner::PathPlannerName(request.planner);
  record->punch_kind = planner::PunchKindName(request.kind);
  // A swing's timing is its own (every joint at its limit): `timing` is not used.
  record->timing = request.planner == planner::PathPlanner::kSwing ? "speed_limit"
                                                                    : std::string(planner::TimingName(request.timing));
}

// Ticks from a punch's start to the sample nearest its first-contact
// configuration (the last raw waypoint), in the limb's dofs.
// The sample of `tr` from `first` on nearest to the configuration q (the
// largest difference over the trajectory's dofs); `first` when none is.
size_t NearestSample(const robots::JointTrajectory& tr, const Eigen::VectorXd& q, size_t first) {
  size_t best = first;
  double best_distance = std::numeric_limits<double>::infinity();
  for (size_t k = first; k < tr.samples.size(); ++k) {
    double d = 0.0;
    for (size_t i = 0; i < tr.dofs.size(); ++i) {
      d = std::max(d, std::abs(tr.samples[k][static_cast<Eigen::Index>(i)] - q[tr.dofs[i]]));
    }
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  return best;
}

double TicksToContact(const planner::PunchPlan& plan) {
  return static_cast<double>(NearestSample(plan.trajectory, plan.raw_waypoints.back(), 0));
}

}  // namespace

namespace {

// The punch an action asks for, from the arena's current state.
struct PunchSetup {
  planner::PunchRequest request;
  planner::OpponentGeometry opponent;
};

PunchSetup SetUpPunch(const Action& action, const arena::Arena& arena) {
  const int r = action.robot;
  PunchSetup setup;
  planner::PunchRequest& request = setup.request;
  request = action.punch.request;
  request.tick_s = arena.def().servo.tick_s;
  request.max_step_deg = arena.def().servo.max_step_deg;
  request.speed_limit_rad_s = arena.servo(r).limit_rad_s();
  request.torque_limit_n_m = arena.servo(r).torque_limit_n_m();
  const arena::RobotState& them = arena.state(1 - r);
  setup.opponent = {&arena.model(1 - r), them.X_WB, them.q};
  return setup;
}

}  // namespace

planner::PunchPlan PlanPunchAction(const Action& action, const arena::Arena& arena) {
  const PunchSetup setup = SetUpPunch(action, arena);
  const arena::RobotState& me = arena.state(action.robot);
  return planner::PlanPunch(arena.model(action.robot), me.X_WB, me.q, setup.opponent, setup.request);
}

std::optional<planner::PunchPlan> CheckPunchAction(const Action& action, const arena::Arena& arena) {
  const PunchSetup setup = SetUpPunch(action, arena);
  const arena::RobotState& me = arena.state(action.robot);
  return planner::CheckPunch(arena.model(action.robot), me.X_WB, me.q, setup.opponent, setup.request);
}

planner::StepPlan PlanStepOfStepStrike(const Action& action, const arena::Arena& arena) {
  const int r = action.robot;
  const arena::RobotState& me = arena.state(r);
  planner::StepDef step = action.step_strike.step;
  step.tick_s = arena.def().servo.tick_s;
  step.max_step_deg = arena.def().servo.max_step_deg;
  step.speed_limit_rad_s = arena.servo(r).limit_rad_s();
  return planner::PlanStep(arena.model(r), me.X_WB, me.q, step);
}

// Plan the punch from where the body will be when the fist arrives (the
// middle of the transfer): the body moves on while the arm strikes, and it
// is at contact that the path must clear the guard. The punch starts its
// own time to contact earlier.
StepStrikePlan PlanStepStrikeAction(const Action& action, const arena::Arena& arena, const planner::StepPlan* step) {
  const int r = action.robot;
  const robots::RobotModel& model = arena.model(r);
  const arena::RobotState& me = arena.state(r);
  const double tick = arena.def().servo.tick_s;
  const robots::LimbId limb = action.step_strike.punch.limb;
  StepStrikePlan plan;
  plan.step = step ? *step : PlanStepOfStepStrike(action, arena);
  if (plan.step.status != planner::StepStatus::kOk) return plan;
  planner::PunchRequest request = action.step_strike.punch;
  request.tick_s = tick;
  request.max_step_deg = arena.def().servo.max_step_deg;
  request.speed_limit_rad_s = arena.servo(r).limit_rad_s();
  request.torque_limit_n_m = arena.servo(r).torque_limit_n_m();
  const arena::RobotState& them = arena.state(1 - r);
  const planner::OpponentGeometry opponent{&arena.model(1 - r), them.X_WB, them.q};
  const double t_contact = 0.5 * (plan.step.transfer_start_s + plan.step.transfer_end_s);
  plan.k_contact = std::min(plan.step.trajectory.samples.size() - 1, static_cast<size_t>(std::lround(t_contact / tick)));
  Eigen::VectorXd q_at_contact = plan.step.trajectory.samples[plan.k_contact];
  for (int d : model.limb(limb).dofs) q_at_contact[d] = me.q[d];
  plan.punch = planner::PlanPunch(model, plan.step.X_WB[plan.k_contact], q_at_contact, opponent, request);
  if (plan.punch.ok()) {
    const double ticks = TicksToContact(plan.punch);
    plan.k_punch = static_cast<size_t>(std::max(0.0, static_cast<double>(plan.k_contact) - ticks));
  }
  return plan;
}

namespace {

// The CoM at each tick of a step_strike's step with its punching arm's
// motion (from the step's tick k_punch) in it: the step plan's own holds the
// arms still, and the arm thrown forward moves the whole body's CoM by a
// centimetre or two, which the balance would otherwise lean against.
std::vector<Eigen::Vector3d> WholeBodyCom(const robots::RobotModel& model, const planner::StepPlan& step,
                                          const robots::JointTrajectory& arm, size_t k_punch) {
  std::vector<Eigen::Vector3d> com_W;
  robots::Kinematics kin;
  Eigen::VectorXd q(model.num_dofs());
  for (size_t k = 0; k < step.trajectory.samples.size(); ++k) {
    for (size_t c = 0; c < step.trajectory.dofs.size(); ++c) {
      q[step.trajectory.dofs[c]] = step.trajectory.samples[k][static_cast<Eigen::Index>(c)];
    }
    if (k >= k_punch && !arm.samples.empty()) {
      const Eigen::VectorXd& a = arm.samples[std::min(k - k_punch, arm.samples.size() - 1)];
      for (size_t c = 0; c < arm.dofs.size(); ++c) q[arm.dofs[c]] = a[static_cast<Eigen::Index>(c)];
    }
    robots::ForwardKinematics(model, step.X_WB[k], q, &kin);
    com_W.push_back(robots::CenterOfMass(model, kin));
  }
  return com_W;
}

}  // namespace

// The step (legs) and the punch (arm) as one trajectory, timed so that the
// fist arrives in the middle of the weight transfer, when the body moves
// forward fastest.
void StrikeTracker::StartStepStrike(const Action& action, arena::Arena* arena, StrikeRecord* record) {
  const int r = action.robot;
  const robots::RobotModel& model = arena->model(r);
  const double tick = arena->def().servo.tick_s;
  const StepStrikePlan plan = PlanStepStrikeAction(action, *arena);
  const planner::StepPlan& step_plan = plan.step;
  const planner::PunchPlan& punch = plan.punch;
  const size_t k_punch = plan.k_punch;
  if (step_plan.status != planner::StepStatus::kOk) {
    record->plan_status = planner::StepStatusName(step_plan.status);
    record->note = step_plan.message;
    return;
  }
  RecordPlan(punch, record);
  if (!punch.ok()) return;

  const double t0 = NextTick(arena->time_s(), tick);
  robots::JointTrajectory legs = LegsOf(model, step_plan.trajectory);
  legs.t_start_s = t0;
  robots::JointTrajectory arm = punch.trajectory;
  arm.t_start_s = t0 + static_cast<double>(k_punch) * tick;
  robots::JointTrajectory both = robots::Combine(legs, arm);
  motions_.back() = {arm, punch.retract_start, false};
  motions_.back().com_W = WholeBodyCom(model, step_plan, arm, k_punch);
  motions_.back().step_legs = std::move(legs);
  motions_.back().approach_end = k_punch + punch.retract_start;
  record->planned = true;
  record->t_start_s = t0;
  record->trajectory_ticks = static_cast<int>(both.samples.size());
  record->window_end_s = both.end_s() + kStrikeSettle_s;
  arena->CommandTrajectory(r, std::move(both));
}

namespace {

// The low kick's target: the opponent's thigh (the link its knee hangs
// from) nearest, across the attacker's forward direction, to the kicking sole.
int ThighInLine(const robots::RobotModel& attacker, const robots::Kinematics& attacker_kin, planner::Side kicking,
                const robots::RobotModel& opponent, const robots::Kinematics& opponent_kin,
                const Eigen::Vector3d& forward) {
  const Eigen::Vector3d lateral(-forward.y(), forward.x(), 0.0);
  const double sole_y =
      lateral.dot(attacker_kin.X_WL[static_cast<size_t>(attacker.limb(planner::LegOf(kicking)).tip_link)].translation());
  int best = -1;
  double best_offset = std::numeric_limits<double>::infinity();
  for (robots::LimbId leg : {robots::LimbId::kLLeg, robots::LimbId::kRLeg}) {
    for (int d : opponent.limb(leg).dofs) {
      const robots::Joint& knee = opponent.dof_joint(d);
      if (knee.name.find("KneePitch") == std::string::npos) continue;
      const double offset =
          std::abs(lateral.dot(opponent_kin.X_WL[static_cast<size_t>(knee.parent_link)].translation()) - sole_y);
      if (offset < best_offset) {
        best_offset = offset;
        best = knee.parent_link;
      }
    }
  }
  return best;
}

}  // namespace

// The kick: the whole body moves (weight shift, chamber, strike, return), so
// the plan covers every leg and arm dof.
void StrikeTracker::StartKick(const Action& action, arena::Arena* arena, StrikeRecord* record) {
  const int r = action.robot;
  const robots::RobotModel& model = arena->model(r);
  const arena::RobotState& me = arena->state(r);
  const arena::RobotState& them = arena->state(1 - r);
  const robots::RobotModel& opponent = arena->model(1 - r);
  planner::KickDef kick = action.kick.kick;
  kick.tick_s = arena->def().servo.tick_s;
  kick.max_step_deg = arena->def().servo.max_step_deg;
  kick.speed_limit_rad_s = arena->servo(r).limit_rad_s();
  Eigen::Vector3d forward = me.X_WB.linear().col(0);
  forward.z() = 0;
  if (forward.norm() < 0.5) {  // the kicker is down (torso past 60 deg from upright)
    record->plan_status = "not_upright";
    record->note = "the robot is not upright: no kick";
    return;
  }
  forward.normalize();
  int target_link = planner::TargetLink(opponent, action.kick.target);
  if (action.kick.thigh) {
    kick = planner::LowKick(kick);
    target_link = ThighInLine(model, me.kin, action.kick.kick.kicking, opponent, them.kin, forward);
  }
  record->target_link = target_link;
  // The target's near face: its collision shapes' closest extent along the
  // attacker's forward direction.
  double near = std::numeric_limits<double>::infinity();
  Eigen::Vector3d face = them.kin.X_WL[static_cast<size_t>(target_link)].translation();
  for (const robots::Shape& shape : opponent.link(target_link).collisions) {
    const robots::Aabb box = robots::ShapeBounds(shape, them.kin.X_WL[static_cast<size_t>(target_link)] * shape.X_LS);
    // The face is where the box meets the attacker's forward ray.
    const double along = forward.x() >= 0 ? box.min.x() * forward.x() : box.max.x() * forward.x();
    if (along < near) {
      near = along;
      face = 0.5 * (box.min + box.max);
      face.x() = forward.x() >= 0 ? box.min.x() : box.max.x();
    }
  }
  const planner::KickPlan plan = planner::PlanKick(model, me.X_WB, me.q, face, kick);
  record->plan_status = planner::StepStatusName(plan.status);
  record->note = plan.message;
  record->attack_direction_W = plan.attack_direction_W;
  if (plan.status != planner::StepStatus::kOk) return;
  robots::JointTrajectory trajectory = plan.trajectory;
  trajectory.t_start_s = NextTick(arena->time_s(), kick.tick_s);
  motions_.back() = {trajectory, action.kick.retract ? plan.retract_start : trajectory.samples.size(), false};
  motions_.back().kick = true;
  motions_.back().com_W = plan.com_W;
  motions_.back().stance = planner::Other(action.kick.kick.kicking);
  motions_.back().commanded = trajectory;
  record->planned = true;
  record->t_start_s = trajectory.t_start_s;
  record->trajectory_ticks = static_cast<int>(trajectory.samples.size());
  record->window_end_s = trajectory.end_s() + kStrikeSettle_s;
  arena->CommandTrajectory(r, std::move(trajectory));
}

void StrikeTracker::Start(const Action& action, arena::Arena* arena) {
  // A new motion of this robot ends the windows of its earlier strikes.
  Interrupt(action.robot, arena->time_s());
  motions_.emplace_back();  // filled when a motion is commanded
  StrikeRecord record;
  record.action = &action;
  record.robot = action.robot;
  record.t_start_s = arena->time_s();
  switch (action.kind) {
    case Action::Kind::kPunch: {
      record.kind = "punch";
      Name(action.punch.request, &record);
      const planner::PunchPlan plan = PlanPunchAction(action, *arena);
      RecordPlan(plan, &record);
      if (plan.ok() && !plan.trajectory.empty()) {
        robots::JointTrajectory trajectory = plan.trajectory;
        trajectory.t_start_s = NextTick(arena->time_s(), trajectory.tick_s);
        motions_.back() = {trajectory, plan.retract_start, false};
        record.planned = true;
        record.trajectory_ticks = static_cast<int>(trajectory.samples.size());
        record.t_start_s = trajectory.t_start_s;
        record.window_end_s = trajectory.end_s() + kStrikeSettle_s;
        arena->CommandTrajectory(action.robot, std::move(trajectory));
      }
      break;
    }
    case Action::Kind::kStepStrike:
      record.kind = "step_strike";
      Name(action.step_strike.punch, &record);
      StartStepStrike(action, arena, &record);
      break;
    case Action::Kind::kKick:
      record.kind = "kick";
      record.limb_id = action.kick.kick.kicking == planner::Side::kLeft ? robots::LimbId::kLLeg : robots::LimbId::kRLeg;
      record.target_id = action.kick.target;
      record.limb = robots::LimbName(record.limb_id);
      record.target = action.kick.thigh ? "thigh" : std::string(planner::TargetName(record.target_id));
      record.timing = planner::TimingName(action.kick.kick.fast_end ? planner::Timing::kBezier : planner::Timing::kNone);
      StartKick(action, arena, &record);
      break;
    case Action::Kind::kPose:
    case Action::Kind::kStep:
    case Action::Kind::kMove:
    case Action::Kind::kPush:
    case Action::Kind::kGetUp:
      motions_.pop_back();  // not strikes (the simulation does not start them here)
      return;
  }
  records_.push_back(record);
}

void StrikeTracker::Interrupt(int robot, double t_s) {
  for (StrikeRecord& s : records_) {
    if (s.robot == robot) s.window_end_s = std::min(s.window_end_s, t_s);
  }
}

// Resumes the strike's trajectory at the retract sample nearest to where
// the servo's setpoint is, from the next tick: the limb comes straight back
// instead of finishing the strike into the opponent.
void StrikeTracker::Retract(size_t strike, arena::Arena* arena) {
  Motion& motion = motions_[strike];
  motion.retracted = true;
  const robots::JointTrajectory& tr = motion.trajectory;
  if (motion.retract_start >= tr.samples.size()) return;
  const double t0 = NextTick(arena->time_s(), tr.tick_s);
  const Eigen::VectorXd setpoint = arena->servo(records_[strike].robot).Setpoint(arena->time_s());
  const size_t nearest = NearestSample(tr, setpoint, motion.retract_start);
  // Not once the trajectory has passed that sample by itself.
  if (t0 >= tr.t_start_s + static_cast<double>(nearest) * tr.tick_s) return;
  records_[strike].retract_at_s = t0;
  if (motion.kick) {
    motion.commanded = robots::Tail(tr, nearest, t0);
    motion.commanded_from = nearest;
  }
  arena->CommandTrajectory(records_[strike].robot, robots::Tail(tr, nearest, t0));
}

std::optional<LegGuide> StrikeTracker::ActiveKick(int robot, const arena::Arena& arena, double t_s) const {
  for (size_t i = records_.size(); i-- > 0;) {
    if (records_[i].robot != robot) continue;
    const Motion& motion = motions_[i];
    if (!motion.kick || motion.commanded.samples.empty()) return std::nullopt;
    const robots::JointTrajectory& tr = motion.commanded;
    const double k = std::round((t_s - tr.t_start_s) / tr.tick_s);
    if (k < 0 || k >= static_cast<double>(tr.samples.size())) return std::nullopt;
    // A later command of the kicking leg (a pose) ends it.
    const robots::RobotModel& model = arena.model(robot);
    for (int d : model.limb(planner::LegOf(planner::Other(motion.stance))).dofs) {
      if (!arena.servo(robot).DofOnTrajectory(d, t_s)) return std::nullopt;
    }
    LegGuide g;
    g.trajectory = &tr;
    g.sample = static_cast<size_t>(k);
    g.plan_sample = motion.commanded_from + g.sample;
    g.com_W = &motion.com_W;
    g.stance = motion.stance;
    if (g.plan_sample >= motion.com_W.size()) return std::nullopt;
    return g;
  }
  return std::nullopt;
}

std::optional<BalanceController::FollowedLegs> StrikeTracker::StepOfLatest(int robot) const {
  for (size_t i = records_.size(); i-- > 0;) {
    if (records_[i].robot != robot) continue;
    const Motion& motion = motions_[i];
    if (motion.step_legs.samples.empty()) return std::nullopt;
    // The punch is aimed from the step's planned body: no lean until the
    // arm's approach has ended (a lean of 2.6 degrees, or one held from the
    // punch's start, put the fist on the opponent's guard instead of its
    // head: docs/scenarios.md, "balance").
    return BalanceController::FollowedLegs{motion.step_legs, motion.com_W, 0, motion.approach_end};
  }
  return std::nullopt;
}

void StrikeTracker::Update(arena::Arena* arena_ptr) {
  const arena::Arena& arena = *arena_ptr;
  const auto& hits = arena.ledger().hits;
  // New hits: the first contact of a strike's limb with the opponent, within
  // the strike's window. The latest strike is asked first: a punch that never
  // landed must not take the next one's contact. The ledger's "striker" is
  // the faster side, which can be a guard moving into a slowing fist, so the
  // limb may be on either side of the hit.
  for (; hits_seen_ < hits.size(); ++hits_seen_) {
    const arena::Hit& hit = hits[hits_seen_];
    if (hit.striker.kind != arena::BodyRef::Kind::kRobot ||
        hit.struck.kind != arena::BodyRef::Kind::kRobot || hit.striker.index == hit.struck.index) {
      continue;
    }
    for (auto it = records_.rbegin(); it != records_.rend(); ++it) {
      StrikeRecord& s = *it;
      if (s.contact || !s.planned) continue;
      if (hit.t_start_s + 1e-12 < s.t_start_s || hit.t_start_s > s.window_end_s + 1e-12) continue;
      const robots::RobotModel& attacker = arena.model(s.robot);
      const robots::LimbId limb = s.limb_id;
      const bool limb_strikes = hit.striker.index == s.robot && InLimb(attacker, limb, hit.striker.link);
      const bool limb_struck = hit.struck.index == s.robot && InLimb(attacker, limb, hit.struck.link);
      if (!limb_strikes && !limb_struck) continue;
      const arena::BodyRef& theirs = limb_strikes ? hit.struck : hit.striker;
      const arena::HitSideMotion& mine = limb_strikes ? hit.striker_motion : hit.struck_motion;
      const robots::RobotModel& defender = arena.model(theirs.index);
      const planner::Target target = s.target_id;
      s.contact = true;
      s.hit_index = static_cast<int>(hits_seen_);
      s.impulse_sign = limb_strikes ? 1.0 : -1.0;
      s.struck_link = defender.link(theirs.link).name;
      s.hit = theirs.link == (s.target_link >= 0 ? s.target_link : planner::TargetLink(defender, target));
      s.blocked = InLimb(defender, robots::LimbId::kLArm, theirs.link) ||
                  InLimb(defender, robots::LimbId::kRArm, theirs.link);
      s.t_contact_s = hit.t_start_s;
      s.fist_speed_m_s = mine.point_speed_m_s;
      s.limb_momentum_kg_m_s = mine.limb_momentum_W.dot(s.attack_direction_W);
      s.limb_momentum_bound_kg_m_s =
          planner::LimbMomentumBound(attacker, arena.state(s.robot).kin, limb, s.attack_direction_W,
                                     arena.servo(s.robot).limit_rad_s())
              .bound_kg_m_s;
      s.body_momentum_kg_m_s = mine.body_momentum_W.dot(s.attack_direction_W);
      break;
    }
  }
  // A hit's figures grow while it lasts; the strike's are what the opponent
  // received (the ledger's struck side may be the striking limb: sign).
  for (StrikeRecord& s : records_) {
    if (s.hit_index < 0) continue;
    const arena::Hit& hit = hits[static_cast<size_t>(s.hit_index)];
    const double sign = s.impulse_sign;
    s.contact_impulse_W = sign * hit.impulse_W;
    s.contact_impulse_n_s = hit.impulse_n_s();
    s.impact_impulse_W = sign * hit.impact_impulse_W;
    s.impact_duration_s = hit.impact_duration_s;
    s.push_impulse_W = sign * hit.push_impulse_W();
    s.push_duration_s = hit.push_duration_s();
    for (size_t w = 0; w < std::size(arena::kImpulseWindows_s); ++w) s.window_impulse_W[w] = sign * hit.window_impulse_W[w];
    s.peak_force_n = hit.peak_force_n;
    // The opponent's side of the hit: the ledger's struck side, or its
    // striker when that was the opponent.
    const arena::HitSideMotion& theirs = sign > 0 ? hit.struck_motion : hit.striker_motion;
    s.struck_body_momentum_change_W = theirs.body_momentum_change_W;
    s.struck_link_momentum_change_W = theirs.link_momentum_change_W;
    s.closing_speed_m_s = hit.closing_speed_m_s;
    s.effective_mass_kg = hit.effective_mass_kg();
  }
  // The blow has landed (its impact is over) and no other motion of the
  // robot has taken over: retract.
  for (size_t i = 0; i < records_.size(); ++i) {
    const StrikeRecord& s = records_[i];
    if (s.hit_index < 0 || motions_[i].retracted) continue;
    const arena::Hit& hit = hits[static_cast<size_t>(s.hit_index)];
    if (hit.in_impact && hit.open) continue;
    if (arena.time_s() > s.window_end_s + 1e-12) {
      motions_[i].retracted = true;
      continue;
    }
    Retract(i, arena_ptr);
  }
}

double NextTick(double t, double tick) { return std::ceil(t / tick - 1e-9) * tick; }

std::vector<int> LegDofs(const robots::RobotModel& model) {
  std::vector<int> dofs;
  for (robots::LimbId leg : {robots::LimbId::kLLeg, robots::LimbId::kRLeg}) {
    for (int d : model.limb(leg).dofs) dofs.push_back(d);
  }
  return dofs;
}

robots::JointTrajectory LegsOf(const robots::RobotModel& model, const robots::JointTrajectory& plan) {
  return robots::Select(plan, LegDofs(model));
}

}  // namespace naobox::scenarios
