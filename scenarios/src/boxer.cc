#include "boxer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "naobox/planner/ik.h"
#include "naobox/planner/momentum_bound.h"
#include "naobox/planner/whole_body.h"
#include "naobox/robots/kinematics.h"
#include "moves.h"
#include "strikes.h"

namespace naobox::scenarios {
namespace {

constexpr robots::LimbId kArms[] = {robots::LimbId::kLArm, robots::LimbId::kRArm};
constexpr planner::Target kTargets[] = {planner::Target::kHead, planner::Target::kTorso};
// A step in or out: the step action's own default length.
constexpr double kStep_m = 0.04;
// A block aims at where the incoming fist will be this long on (s), and
// puts its own fist this fraction of the way there from the threatened point.
constexpr double kBlockLead_s = 0.08;
constexpr double kBlockFraction = 0.5;
// Its IK: steps of at most 1 cm, until within 5 mm.
constexpr int kBlockIkSteps = 60;
constexpr double kBlockIkStep_m = 0.01;
constexpr double kBlockTolerance_m = 0.005;
// A step-and-strike's foot lands at least this far short of the opponent's
// toes (m, along its torso's x): without it, from 0.29 m, a striker's foot
// landed on the opponent's and it went down.
constexpr double kToeClearance_m = 0.02;
// Feet level within this (m, along the torso's x).
constexpr double kLevelFeet_m = 0.01;
// The longest walk it takes at once (m): it looks again when it ends.
constexpr double kWalkMax_m = 0.3;
// At most one step this often (s): a step takes 2 s, and one that could
// not be planned is not retried at once.
constexpr double kMoveRetry_s = 3.0;
// No punch open: the guard in front is not going to change much sooner (s).
constexpr double kNoOpeningWait_s = 0.5;
// The time after a block (s) in which the next punch needs no roll: a counter.
constexpr double kCounterWindow_s = 1.0;

// Punches planned that reach the target before it chooses among them: each
// plan costs milliseconds, and a decision more than a few.
constexpr int kEnoughOpenings = 3;

// A uniform draw in [0, 1) from the generator's top 53 bits (the same with
// any standard library, as the scenario's start_jitter).
double Unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Time comparisons at physics-step granularity.
constexpr double kTimeEps_s = 1e-9;

// Where a robot's fist (an arm's striking point) or head is now, world.
Eigen::Vector3d Tip(const arena::Arena& arena, int robot, robots::LimbId limb) {
  return planner::StrikingPoint(arena.model(robot), arena.state(robot).kin, limb);
}

// Torso to torso, horizontal (m).
double Distance(const arena::Arena& arena) {
  Eigen::Vector3d d = arena.state(1).X_WB.translation() - arena.state(0).X_WB.translation();
  d.z() = 0.0;
  return d.norm();
}

// A candidate punch planned only as far as the choice needs: its path (the
// status, the last raw waypoint, the attack direction), which the planner
// settles before it extracts feature waypoints and times them. Raw timing,
// no retract or follow-through, and one collision check per joint-space
// move make that later part nearly free; the chosen punch is planned in
// full when it starts (StrikeTracker::Start), from the same state.
planner::PunchRequest PathOnly(planner::PunchRequest r) {
  r.timing = planner::Timing::kNone;
  r.retract = false;
  r.follow_through_m = 0.0;
  r.feature_check_resolution_rad = 1e3;  // every move one interval: its two ends checked
  r.feature_clearance_m = 0.0;
  return r;
}
Action PathOnly(Action a) {
  a.punch.request = PathOnly(a.punch.request);
  return a;
}

}  // namespace

const std::vector<BoxerStyle>& BoxerStyles() {
  static const std::vector<BoxerStyle> styles = [] {
    BoxerStyle swarmer;
    swarmer.name = "swarmer";
    swarmer.aggression = 0.8;
    swarmer.recover_s = 0.2;
    swarmer.kinds = {planner::PunchKind::kHook, planner::PunchKind::kUppercut, planner::PunchKind::kCross};
    swarmer.blocks = false;
    swarmer.keep_min_m = 0.25;  // but not into a clinch, where no punch is open
    swarmer.keep_max_m = 0.30;  // presses: steps in unless at hooking range
    swarmer.step_strike_share = 1.0;  // and every step in carries a punch, when one is open
    BoxerStyle counter;
    counter.name = "counterpuncher";
    counter.aggression = 0.25;
    counter.recover_s = 0.5;
    counter.kinds = {planner::PunchKind::kJab, planner::PunchKind::kCross};
    counter.blocks = true;
    counter.keep_min_m = 0.27;  // gives ground when crowded
    counter.keep_max_m = 0.36;
    counter.guard_pitch_deg = -5.0;  // a slightly higher guard
    // Reads punches early: a fist within 0.2 m closing at 0.4 m/s (a Bezier
    // punch lands at 0.6-2.5 m/s).
    counter.block_speed_m_s = 0.4;
    counter.block_distance_m = 0.2;
    return std::vector<BoxerStyle>{swarmer, counter};
  }();
  return styles;
}

Boxer::Boxer(const BoxerStyle& style, int robot, std::uint64_t seed)
    : style_(style), robot_(robot), rng_(seed ^ (0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(robot + 1))) {}

// Its arm nearer the incoming fist puts its own fist between the
// threatened point and where the incoming fist will be kBlockLead_s on
// (kBlockFraction of the way out), by damped IK from where the arm is; the
// servos take it there at their limit (about 0.9 rad in 0.1 s).
Action Boxer::Block(const arena::Arena& arena, const Eigen::Vector3d& threatened,
                    const Eigen::Vector3d& fist_ahead) const {
  const robots::RobotModel& model = arena.model(robot_);
  const arena::RobotState& me = arena.state(robot_);
  const double left = (Tip(arena, robot_, robots::LimbId::kLArm) - fist_ahead).norm();
  const double right = (Tip(arena, robot_, robots::LimbId::kRArm) - fist_ahead).norm();
  const robots::LimbId arm = left <= right ? robots::LimbId::kLArm : robots::LimbId::kRArm;
  const Eigen::Vector3d goal = threatened + kBlockFraction * (fist_ahead - threatened);
  planner::IkOptions ik;
  ik.method = planner::IkMethod::kDampedLeastSquares;
  ik.skip_joints_past_limits = false;  // clamped: a joint at its limit still helps the others
  Eigen::VectorXd q = me.q;
  robots::Kinematics kin = me.kin;
  for (int it = 0; it < kBlockIkSteps; ++it) {
    Eigen::Vector3d dp = goal - planner::StrikingPoint(model, kin, arm);
    if (dp.norm() < kBlockTolerance_m) break;
    if (dp.norm() > kBlockIkStep_m) dp *= kBlockIkStep_m / dp.norm();
    q = planner::IkStep(model, kin, arm, q, dp, ik).q;
    robots::ForwardKinematics(model, me.X_WB, q, &kin);
  }
  Action a;
  a.kind = Action::Kind::kPose;
  a.robot = robot_;
  a.index = -1;
  for (int d : model.limb(arm).dofs) a.pose.joints_deg[model.dof_joint(d).name] = q[d] * 180.0 / std::numbers::pi;
  return a;
}

// How far the left sole is ahead of the right (m, along the torso's x).
double Boxer::LeftFootAhead(const arena::Arena& arena) const {
  const robots::RobotModel& model = arena.model(robot_);
  const arena::RobotState& me = arena.state(robot_);
  const auto foot_x = [&](robots::LimbId leg) {
    const int sole = model.limb(leg).tip_link;
    return (me.X_WB.inverse() * me.kin.X_WL[static_cast<size_t>(sole)].translation()).x();
  };
  return foot_x(robots::LimbId::kLLeg) - foot_x(robots::LimbId::kRLeg);
}

// After `step`, from its stepping foot's toe to the nearer of the opponent's
// toes (m, along its torso's x; the soles' footprints, planner/whole_body.h).
double Boxer::ToeGap(const arena::Arena& arena, const planner::StepDef& step) const {
  const arena::RobotState& me = arena.state(robot_);
  Eigen::Vector3d forward = me.X_WB.linear().col(0);
  forward.z() = 0.0;
  forward.normalize();
  const auto sole_x = [&](int robot, planner::Side side) {
    const int sole = arena.model(robot).limb(planner::LegOf(side)).tip_link;
    return forward.dot(arena.state(robot).kin.X_WL[static_cast<size_t>(sole)].translation());
  };
  const double my_toe =
      sole_x(robot_, step.stepping) + step.step_m + planner::FootprintOf(arena.model(robot_), step.stepping).front_m;
  double their_toe = std::numeric_limits<double>::infinity();  // their toes point back at it
  for (planner::Side side : {planner::Side::kLeft, planner::Side::kRight}) {
    their_toe = std::min(their_toe, sole_x(1 - robot_, side) - planner::FootprintOf(arena.model(1 - robot_), side).front_m);
  }
  return their_toe - my_toe;
}

// One step in or out. The step planner moves one foot (planner/whole_body.h):
// from level feet the left foot steps kStep_m; from a staggered stance the
// foot that closes it steps (in: the rear one forward, out: the front one
// back), so that the feet never split further than one step.
Action Boxer::Move(const arena::Arena& arena, bool in) const {
  const double left_ahead = LeftFootAhead(arena);
  Action a;
  a.kind = Action::Kind::kStep;
  a.robot = robot_;
  a.index = -1;
  if (std::abs(left_ahead) < kLevelFeet_m) {
    a.step.step.stepping = planner::Side::kLeft;
    a.step.step.step_m = in ? kStep_m : -kStep_m;
  } else {
    const bool left_front = left_ahead > 0.0;
    // In: the rear foot comes up; out: the front foot goes back.
    const bool step_left = in ? !left_front : left_front;
    a.step.step.stepping = step_left ? planner::Side::kLeft : planner::Side::kRight;
    a.step.step.step_m = in ? std::abs(left_ahead) : -std::abs(left_ahead);
  }
  return a;
}

// A ZMP walk (the move action's default gait) `forward_m` along its heading;
// the footsteps are the move's own: half a stride first, whole strides,
// the other foot closing.
Action Boxer::Walk(double forward_m) const {
  Action a;
  a.kind = Action::Kind::kMove;
  a.robot = robot_;
  a.index = -1;
  a.move.walk.forward_m = std::clamp(forward_m, -kWalkMax_m, kWalkMax_m);
  return a;
}

Action Boxer::Guard() const {
  Action a;
  a.kind = Action::Kind::kPose;
  a.robot = robot_;
  a.index = -1;
  a.pose.pose = "guard";
  if (style_.guard_pitch_deg != 0.0) {
    a.pose.joints_offset_deg["LShoulderPitch"] = style_.guard_pitch_deg;
    a.pose.joints_offset_deg["RShoulderPitch"] = style_.guard_pitch_deg;
  }
  return a;
}

std::optional<Action> Boxer::Decide(const arena::Arena& arena, const BoutView& bout, bool busy) {
  const double t = arena.time_s();
  const int them = 1 - robot_;
  // Perception runs every step: the opponent's fists and their motion.
  Eigen::Vector3d fist_v[2];
  for (size_t i = 0; i < 2; ++i) {
    const Eigen::Vector3d f = Tip(arena, them, kArms[i]);
    fist_v[i] = last_fists_[i] && t > last_look_s_ ? Eigen::Vector3d((f - *last_fists_[i]) / (t - last_look_s_))
                                                   : Eigen::Vector3d::Zero();
    last_fists_[i] = f;
  }
  last_look_s_ = t;
  if (busy) {
    was_busy_ = true;
    return std::nullopt;
  }
  if (was_busy_) {
    was_busy_ = false;
    idle_since_s_ = t;
  }
  if (t + kTimeEps_s < next_decision_s_ || bout.me_down) return std::nullopt;
  next_decision_s_ = t + style_.decide_every_s;

  if (bout.in_rest || bout.opponent_down) {
    if (in_guard_) return std::nullopt;
    in_guard_ = true;
    ++tally_.guards;
    return Guard();
  }
  // A fist closing on its head or torso: a forearm into its path.
  if (style_.blocks) {
    const Eigen::Vector3d targets[2] = {Tip(arena, robot_, robots::LimbId::kHead), arena.state(robot_).X_WB.translation()};
    for (size_t i = 0; i < 2; ++i) {
      const Eigen::Vector3d f = *last_fists_[i];
      for (const Eigen::Vector3d& p : targets) {
        const Eigen::Vector3d to = p - f;
        const double d = to.norm();
        if (d > style_.block_distance_m || d <= 0.0 || fist_v[i].dot(to / d) < style_.block_speed_m_s) continue;
        in_guard_ = false;
        counter_ = true;
        idle_since_s_ = t - style_.recover_s;  // it may counter at the next decision
        ++tally_.blocks;
        return Block(arena, p, f + fist_v[i] * kBlockLead_s);
      }
    }
  }
  const double distance = Distance(arena);
  if ((distance < style_.keep_min_m || distance > style_.keep_max_m) && t + kTimeEps_s >= next_move_s_) {
    next_move_s_ = t + kMoveRetry_s;
    const bool in = distance > style_.keep_max_m;
    // Far outside its band: a walk, half the way to the band's middle (the
    // opponent may be closing or backing off too); it looks again when the
    // walk has ended. A walk the gait refuses from this stance (its ZMP
    // off the soles, a joint over the servo limit) becomes a step.
    const double forward_m = 0.5 * (distance - 0.5 * (style_.keep_min_m + style_.keep_max_m));
    if (style_.walks && std::abs(forward_m) > kStep_m) {
      Action walk = Walk(forward_m);
      const MoveFootsteps footsteps = PlanMoveFootsteps(arena, robot_, walk.move.walk);
      if (PlanMoveGait(arena, robot_, walk.move, footsteps.footsteps).status == planner::StepStatus::kOk) {
        ++(in ? tally_.walks_in : tally_.walks_out);
        return walk;
      }
    }
    // A step in (the opponent just out of its reach) may carry a punch; not
    // held to recover_s: its fist leaves a second later, in the transfer.
    if (in) {
      if (std::optional<Action> strike = StepStrike(arena)) return strike;
    }
    ++(in ? tally_.steps_in : tally_.steps_out);
    return Move(arena, in);
  }
  // Back to the plain guard after a block, unless it counters first.
  const auto guard_or_nothing = [&]() -> std::optional<Action> {
    if (in_guard_) return std::nullopt;
    in_guard_ = true;
    ++tally_.guards;
    return Guard();
  };
  if (t - idle_since_s_ + kTimeEps_s < style_.recover_s) return std::nullopt;
  const bool countering = counter_ && t - idle_since_s_ < style_.recover_s + kCounterWindow_s;
  counter_ = false;
  if (!countering && Unit(rng_) >= style_.aggression) return guard_or_nothing();
  // A punch from the blocking pose retracts to it; the guard comes after.
  std::optional<Action> punch = ChoosePunch(arena);
  if (!punch) {
    ++tally_.no_opening;
    next_decision_s_ = t + kNoOpeningWait_s;
    return guard_or_nothing();
  }
  ++tally_.punches;
  return punch;
}

// With probability step_strike_share, a step-and-strike if one is open. No
// roll without a share: a style without step-and-strikes draws what it drew
// before there were any.
std::optional<Action> Boxer::StepStrike(const arena::Arena& arena) {
  if (style_.step_strike_share <= 0.0 || Unit(rng_) >= style_.step_strike_share) return std::nullopt;
  std::optional<Action> strike = ChooseStepStrike(arena);
  if (strike) ++tally_.step_strikes;
  return strike;
}

// Every punch of its repertoire (the straight ones straight or round the
// guard) with either hand at the head and the torso, in a seeded order.
std::vector<planner::PunchRequest> Boxer::Repertoire() {
  std::vector<planner::PunchRequest> candidates;
  for (robots::LimbId arm : kArms) {
    for (planner::PunchKind kind : style_.kinds) {
      const bool straight = kind == planner::PunchKind::kJab || kind == planner::PunchKind::kCross;
      for (planner::PathPlanner path : {planner::PathPlanner::kStraight, planner::PathPlanner::kPotentialField}) {
        if (!straight && path != planner::PathPlanner::kStraight) continue;  // arcs are their own paths
        for (planner::Target target : kTargets) {
          planner::PunchRequest r;
          r.limb = arm;
          r.kind = kind;
          r.planner = path;
          r.target = target;
          candidates.push_back(r);
        }
      }
    }
  }
  // Fisher-Yates on the generator's own bits: the same order with any standard library.
  for (size_t i = candidates.size(); i > 1; --i) std::swap(candidates[i - 1], candidates[rng_() % i]);
  return candidates;
}

// A plan that reached the target, scored: the momentum its arm could carry
// at the contact posture along the blow (planner/momentum_bound.h), times a
// seeded factor in [0.8, 1.2] so that the choice varies.
double Boxer::Score(const arena::Arena& arena, const Eigen::Isometry3d& X_WB, const planner::PunchPlan& plan,
                    robots::LimbId arm) {
  const robots::RobotModel& model = arena.model(robot_);
  robots::ForwardKinematics(model, X_WB, plan.raw_waypoints.back(), &scratch_kin_);
  const double bound =
      planner::LimbMomentumBound(model, scratch_kin_, arm, plan.attack_direction_W, arena.servo(robot_).limit_rad_s())
          .bound_kg_m_s;
  return bound * (0.8 + 0.4 * Unit(rng_));
}

// The repertoire planned from now until kEnoughOpenings reach the target
// clear of the guard; the best scored of those.
std::optional<Action> Boxer::ChoosePunch(const arena::Arena& arena) {
  std::optional<Action> best;
  double best_score = 0.0;
  int open = 0;
  Action a;
  a.kind = Action::Kind::kPunch;
  a.robot = robot_;
  a.index = -1;
  a.at_s = arena.time_s();
  for (const planner::PunchRequest& request : Repertoire()) {
    a.punch.request = request;
    if (CheckPunchAction(a, arena)) continue;  // out of reach
    const planner::PunchPlan plan = PlanPunchAction(PathOnly(a), arena);
    if (plan.status != planner::PlanStatus::kReachedTarget) continue;  // the guard is in the way
    const double score = Score(arena, arena.state(robot_).X_WB, plan, request.limb);
    if (!best || score > best_score) {
      best = a;
      best_score = score;
    }
    if (++open >= kEnoughOpenings) break;
  }
  return best;
}

// The same choice for a step-and-strike: the punching side's foot steps
// forward (lead same: the other lead turns the torso into the opponent's
// guard, docs/results.md) and each punch is planned from where the body will
// be when the fist arrives. From level feet either foot steps kStep_m; from
// a staggered stance only the rear one, up level with the other (as Move),
// so that the feet never split further than one step. One step plan per foot.
std::optional<Action> Boxer::ChooseStepStrike(const arena::Arena& arena) {
  std::optional<Action> best;
  double best_score = 0.0;
  int open = 0;
  const double left_ahead = LeftFootAhead(arena);
  const bool level = std::abs(left_ahead) < kLevelFeet_m;
  std::optional<planner::StepPlan> steps[2];  // per arm (kArms' order): its foot's step
  Action a;
  a.kind = Action::Kind::kStepStrike;
  a.robot = robot_;
  a.index = -1;
  a.at_s = arena.time_s();
  a.step_strike.lead_same = true;
  for (const planner::PunchRequest& request : Repertoire()) {
    const bool left = request.limb == robots::LimbId::kLArm;
    const bool rear = left ? left_ahead < 0.0 : left_ahead > 0.0;
    if (!level && !rear) continue;
    a.step_strike.punch = request;
    a.step_strike.step.stepping = left ? planner::Side::kLeft : planner::Side::kRight;
    a.step_strike.step.step_m = level ? kStep_m : std::abs(left_ahead);
    const size_t side = left ? 0 : 1;
    if (ToeGap(arena, a.step_strike.step) < kToeClearance_m) continue;  // it would tread on the opponent's feet
    if (!steps[side]) steps[side] = PlanStepOfStepStrike(a, arena);
    if (steps[side]->status != planner::StepStatus::kOk) continue;
    Action path_only = a;
    path_only.step_strike.punch = PathOnly(request);
    const StepStrikePlan plan = PlanStepStrikeAction(path_only, arena, &*steps[side]);
    if (plan.punch.status != planner::PlanStatus::kReachedTarget) continue;
    const double score = Score(arena, plan.step.X_WB[plan.k_contact], plan.punch, request.limb);
    if (!best || score > best_score) {
      best = a;
      best_score = score;
    }
    if (++open >= kEnoughOpenings) break;
  }
  return best;
}

}  // namespace naobox::scenarios
