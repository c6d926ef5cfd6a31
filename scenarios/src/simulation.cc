#include "naobox/scenarios/simulation.h"

#include <cmath>
#include <deque>
#include <stdexcept>
#include <numbers>
#include <optional>
#include <random>

#include <nlohmann/json.hpp>

#include "naobox/robots/poses.h"
#include "naobox/planner/punch.h"
#include "naobox/planner/whole_body.h"
#include "naobox/referee/report.h"
#include "naobox/robots/trajectory.h"
#include "balance.h"
#include "boxer.h"
#include "get_up.h"
#include "moves.h"
#include "recovery_step.h"
#include "strikes.h"

namespace naobox::scenarios {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kDegToRad = std::numbers::pi / 180.0;

// A servo-driven joint counts as within its limit up to 2% past it: torque
// limits let gravity and coupling push a joint slightly past its target.
constexpr double kServoLimitSlack = 1.02;

Json Vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

// What start_jitter drew from the seed: the distance's offset, then each
// robot's offset per joint (a joint that mimics another follows it, and
// draws nothing).
struct StartDraws {
  double distance_offset_m = 0.0;
  std::vector<std::pair<int, double>> joint_offsets_deg[2];  // dof, degrees
};

// Uniform in [-1, 1), from the generator's top 53 bits: the same number from
// every standard library (std::uniform_real_distribution's algorithm is not
// specified), so that a seed names one start everywhere.
double UniformSymmetric(std::mt19937_64& generator) {
  return static_cast<double>(generator() >> 11) * 0x1.0p-52 - 1.0;
}

// In a fixed order (the distance, red's joints, blue's, each in dof order)
// and always as many draws whatever the ranges, so that a seed's distance
// does not change with joints_deg.
StartDraws DrawStart(const StartJitter& jitter, long long seed,
                     const std::vector<std::shared_ptr<const robots::RobotModel>>& models) {
  std::mt19937_64 generator(static_cast<std::uint64_t>(seed));
  StartDraws draws;
  draws.distance_offset_m = jitter.distance_m * UniformSymmetric(generator);
  for (size_t r = 0; r < 2; ++r) {
    const robots::RobotModel& model = *models[r];
    for (int d = 0; d < model.num_dofs(); ++d) {
      if (model.dof_joint(d).mimic_dof >= 0) continue;
      draws.joint_offsets_deg[r].emplace_back(d, jitter.joints_deg * UniformSymmetric(generator));
    }
  }
  return draws;
}

// `jitter_deg` (null without start_jitter) is added after the pose and its
// overrides; mimic joints and the limits apply to the sum.
Eigen::VectorXd StartPose(const robots::RobotModel& model, const RobotSpec& spec,
                          const std::vector<std::pair<int, double>>* jitter_deg) {
  Eigen::VectorXd q;
  robots::NamedPose(model, spec.pose, &q);
  for (const auto& [joint, deg] : spec.joints_deg) q[model.FindDof(joint)] = deg * kDegToRad;
  for (const auto& [joint, deg] : spec.joints_offset_deg) q[model.FindDof(joint)] += deg * kDegToRad;
  if (jitter_deg) {
    for (const auto& [dof, deg] : *jitter_deg) q[dof] += deg * kDegToRad;
  }
  robots::ApplyMimic(model, &q);
  return robots::ClampToLimits(model, q);
}

// A bad start drawn by start_jitter: the message says which draw it was, so
// that the seed can be changed or the ranges narrowed.
input::InputError WithDraws(const input::InputError& e, const Scenario& scenario, double distance_m) {
  if (!scenario.start_jitter || e.located()) return e;
  return input::InputError(e.fields(), e.reason() + " (start_jitter from seed " + std::to_string(scenario.seed) +
                                           " drew a start distance of " + input::FormatNumber(distance_m) +
                                           " m; another seed or narrower start_jitter ranges may do)");
}

// report.json's start_jitter: the ranges and what was drawn.
Json StartJitterJson(const StartJitter& jitter, const StartDraws& draws,
                     const std::vector<std::shared_ptr<const robots::RobotModel>>& models) {
  Json j;
  j["distance_m"] = jitter.distance_m;
  j["joints_deg"] = jitter.joints_deg;
  j["distance_offset_m"] = draws.distance_offset_m;
  Json joints;
  for (size_t r = 0; r < 2; ++r) {
    Json offsets = Json::object();
    for (const auto& [dof, deg] : draws.joint_offsets_deg[r]) offsets[models[r]->dof_name(dof)] = deg;
    joints[kRobotNames[r]] = offsets;
  }
  j["joint_offsets_deg"] = joints;
  return j;
}

// A step (a step action's, or one of a move's): its plan, and where the foot
// came to rest against where it was planned to (measured kStepSettle_s after
// the plan ends).
struct StepRecord {
  int robot = 0;
  double at_s = 0.0;
  planner::StepDef def;  // the foot and how far
  int move = -1;         // the move it is part of (MoveRecord's index), or -1
  std::string plan_status;
  std::string note;
  double t_end_s = 0.0;  // the plan's last tick
  Eigen::Vector3d planned_W = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> landed_W;
};

// A move action: its footsteps, each planned from the measured state when
// the last one's plan ends, and where the robot stood at the end against
// where it was sent. Places are the midpoint of the two soles.
struct MoveRecord {
  const Action* action = nullptr;
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();   // the place at the start
  Eigen::Vector3d forward_W = Eigen::Vector3d::UnitX();  // the floor forward at the start
  double heading0_rad = 0.0;                   // the torso's heading at the start
  std::vector<planner::WalkStep> footsteps;
  size_t next = 0;                            // the next footstep to take
  double next_at_s = 0.0;                     // when: the last one's plan end
  std::string status = "moving";              // then ok, step_failed, interrupted
  std::string note;
  double end_s = 0.0;
  std::optional<Eigen::Vector3d> reached_W;
  std::optional<double> turned_rad;  // the torso's heading change, measured with reached_W
  Eigen::Vector3d planned_W() const {
    const Eigen::Vector3d lateral(-forward_W.y(), forward_W.x(), 0.0);
    return origin_W + action->move.walk.forward_m * forward_W + action->move.walk.left_m * lateral;
  }
};
constexpr double kStepSettle_s = 0.3;

// Whether `action` commands the robot's legs: a step, move, step_strike or
// kick, or a pose that sets a leg joint.
bool MovesLegs(const Action& action, const robots::RobotModel& model) {
  bool legs = action.kind == Action::Kind::kStep || action.kind == Action::Kind::kMove ||
              action.kind == Action::Kind::kStepStrike || action.kind == Action::Kind::kKick ||
              action.kind == Action::Kind::kGetUp;
  if (action.kind == Action::Kind::kPose) {
    legs = !action.pose.pose.empty();  // a named pose sets every joint
    for (const auto& [joint, deg] : action.pose.joints_deg) {
      const int d = model.FindDof(joint);
      for (robots::LimbId leg : {robots::LimbId::kLLeg, robots::LimbId::kRLeg}) {
        const std::vector<int>& dofs = model.limb(leg).dofs;
        legs = legs || std::find(dofs.begin(), dofs.end(), d) != dofs.end();
      }
    }
  }
  return legs;
}

}  // namespace

struct Simulation::Impl {
  Scenario scenario;
  std::vector<std::shared_ptr<const robots::RobotModel>> models;  // shared with the Scenario
  std::unique_ptr<arena::Arena> arena;
  size_t next_action = 0;
  std::int64_t total_steps = 0;
  StrikeTracker strikes;
  std::optional<StartDraws> start_draws;  // with start_jitter only
  std::vector<StepRecord> steps;
  std::vector<MoveRecord> moves;
  std::optional<referee::Referee> referee;  // with the scenario's referee: or fight: section
  std::optional<Boxer> boxers[2];           // fight mode's autonomous boxers
  BalanceController balance[2];             // run for robots with robots.*.balance
  RecoveryStepController recovery[2];       // run for robots with robots.*.recovery_step
  // Get-ups (get_up actions, and robots.*.get_up's own), in start order;
  // with robots.*.get_up, how many it started and since when it lay still.
  std::vector<GetUpRecord> get_ups;
  int auto_get_ups[2] = {0, 0};
  std::optional<double> still_since_s[2];

  void Dispatch(const Action& action);
  void AutoGetUp();
  void LetBoxersDecide();
  // Plans and starts one step; false when it cannot be planned (recorded).
  bool StartStep(int robot, double at_s, planner::StepDef def, int move);
  void StartMove(const Action& action);
  void StartGait(MoveRecord* move);
  void AdvanceMoves();
  void InterruptMoves(const Action& by);
  void MeasureSteps();
  std::deque<Action> commanded;  // actions given while running (Command)
};

void Simulation::Impl::Dispatch(const Action& action) {
  const int r = action.robot;
  const robots::RobotModel& model = *models[static_cast<size_t>(r)];
  InterruptMoves(action);
  // A later motion of the legs (or a pose) replaces a get-up under way.
  for (GetUpRecord& g : get_ups) {
    if (g.robot != r || g.status != "running" || !(MovesLegs(action, model) || action.kind == Action::Kind::kPose)) continue;
    g.status = "interrupted";
    g.note = action.index >= 0 ? "by actions[" + std::to_string(action.index) + "]" : "by a later motion";
  }
  // The balance corrects the legs' new goals from the next tick.
  if (MovesLegs(action, model)) balance[r].LegsCommanded();
  switch (action.kind) {
    case Action::Kind::kPose: {
      // A named pose sets every joint; joints_deg alone moves only those joints.
      std::vector<int> dofs;
      Eigen::VectorXd goal;
      if (!action.pose.pose.empty()) {
        robots::NamedPose(model, action.pose.pose, &goal);
        for (int d = 0; d < model.num_dofs(); ++d) dofs.push_back(d);
      } else {
        goal = arena->state(r).q;
      }
      for (const auto& [joint, deg] : action.pose.joints_deg) {
        const int d = model.FindDof(joint);
        goal[d] = deg * kDegToRad;
        if (std::find(dofs.begin(), dofs.end(), d) == dofs.end()) dofs.push_back(d);
      }
      // Offsets go with a named pose, which already commands every joint.
      for (const auto& [joint, deg] : action.pose.joints_offset_deg) goal[model.FindDof(joint)] += deg * kDegToRad;
      Eigen::VectorXd selected(static_cast<Eigen::Index>(dofs.size()));
      for (size_t i = 0; i < dofs.size(); ++i) selected[static_cast<Eigen::Index>(i)] = goal[dofs[i]];
      arena->CommandJoints(r, dofs, selected);
      strikes.Interrupt(r, arena->time_s());
      break;
    }
    case Action::Kind::kPunch:
    case Action::Kind::kStepStrike:
    case Action::Kind::kKick:
      strikes.Start(action, arena.get());
      if (action.kind == Action::Kind::kStepStrike && scenario.robots[r].balance) {
        if (auto step = strikes.StepOfLatest(r)) balance[r].FollowLegs(std::move(*step));
      }
      break;
    case Action::Kind::kStep:
      StartStep(r, action.at_s, action.step.step, -1);
      break;
    case Action::Kind::kMove:
      StartMove(action);
      break;
    case Action::Kind::kPush: {
      // In the robot's start heading: x forward, y left, z up.
      arena->ApplyImpulse(r, model.FindLink(action.push.link),
                          arena->compiled()->start_heading(r) * action.push.impulse_n_s);
      break;
    }
    case Action::Kind::kGetUp: {
      std::optional<GetUpSide> side;
      if (action.get_up.front) side = *action.get_up.front ? GetUpSide::kFront : GetUpSide::kBack;
      get_ups.push_back(StartGetUp(arena.get(), r, side, "action", action.index));
      break;
    }
  }
}

// robots.*.get_up: a robot down and lying still for kAutoGetUpWait_s, with
// no get-up under way, starts one of the side it lies on.
void Simulation::Impl::AutoGetUp() {
  constexpr double kAutoGetUpWait_s = 0.3;
  const double t = arena->time_s();
  for (int r = 0; r < 2; ++r) {
    if (!scenario.robots[r].get_up || auto_get_ups[r] >= kMaxAutoGetUps) continue;
    bool running = false;
    for (const GetUpRecord& g : get_ups) running = running || (g.robot == r && g.status == "running");
    if (running || !DownAndStill(*arena, r)) {
      still_since_s[r].reset();
      continue;
    }
    if (!still_since_s[r]) still_since_s[r] = t;
    if (t + 1e-9 < *still_since_s[r] + kAutoGetUpWait_s) continue;
    Action get_up;
    get_up.at_s = t;
    get_up.robot = r;
    get_up.kind = Action::Kind::kGetUp;
    get_up.index = -1;
    InterruptMoves(get_up);
    balance[r].LegsCommanded();
    get_ups.push_back(StartGetUp(arena.get(), r, std::nullopt, "auto", -1));
    ++auto_get_ups[r];
    still_since_s[r].reset();
  }
}

bool Simulation::Impl::StartStep(int r, double at_s, planner::StepDef def, int move) {
  const robots::RobotModel& model = *models[static_cast<size_t>(r)];
  const arena::RobotState& me = arena->state(r);
  def.tick_s = arena->def().servo.tick_s;
  def.max_step_deg = arena->def().servo.max_step_deg;
  def.speed_limit_rad_s = arena->servo(r).limit_rad_s();
  const planner::StepPlan plan = planner::PlanStep(model, me.X_WB, me.q, def);
  StepRecord record;
  record.robot = r;
  record.at_s = at_s;
  record.def = def;
  record.move = move;
  record.plan_status = planner::StepStatusName(plan.status);
  if (plan.status != planner::StepStatus::kOk) {
    record.note = plan.message;
    steps.push_back(std::move(record));
    return false;
  }
  robots::JointTrajectory legs = LegsOf(model, plan.trajectory);
  legs.t_start_s = NextTick(arena->time_s(), def.tick_s);
  record.t_end_s = legs.end_s();
  record.planned_W = plan.X_WStepped.translation();
  steps.push_back(std::move(record));
  if (scenario.robots[r].balance) balance[r].FollowLegs({legs, plan.com_W});
  arena->CommandTrajectory(r, std::move(legs));
  return true;
}

namespace {
// The torso's heading about the vertical (rad): its x axis on the floor.
double Heading(const Eigen::Isometry3d& X_WB) { return std::atan2(X_WB.linear()(1, 0), X_WB.linear()(0, 0)); }
}  // namespace

void Simulation::Impl::StartMove(const Action& action) {
  const int r = action.robot;
  MoveRecord move;
  move.action = &action;
  move.origin_W = SoleMidpoint(*arena, r);
  MoveFootsteps planned = PlanMoveFootsteps(*arena, r, action.move.walk);
  move.forward_W = planned.forward_W;
  move.heading0_rad = Heading(arena->state(r).X_WB);
  move.footsteps = std::move(planned.footsteps);
  move.next_at_s = arena->time_s();
  if (action.move.zmp_gait) {
    StartGait(&move);
    moves.push_back(std::move(move));
    return;
  }
  moves.push_back(std::move(move));
  AdvanceMoves();
}

// A ZMP walk: planned whole from the state now, its legs commanded at once;
// each footstep recorded where it is planned to land.
void Simulation::Impl::StartGait(MoveRecord* move) {
  const Action& action = *move->action;
  const int r = action.robot;
  const robots::RobotModel& model = *models[static_cast<size_t>(r)];
  const arena::RobotState& me = arena->state(r);
  const planner::GaitPlan plan = PlanMoveGait(*arena, r, action.move, move->footsteps);
  const double t = arena->time_s();
  if (plan.status != planner::StepStatus::kOk) {
    move->status = "step_failed";
    move->note = "gait: " + plan.message;
    move->end_s = t;
    return;
  }
  robots::JointTrajectory legs = LegsOf(model, plan.trajectory);
  legs.t_start_s = NextTick(t, arena->def().servo.tick_s);
  const int index = static_cast<int>(moves.size());
  Eigen::Isometry3d soles[2] = {SolePose(*arena, r, planner::Side::kLeft), SolePose(*arena, r, planner::Side::kRight)};
  for (size_t k = 0; k < move->footsteps.size(); ++k) {
    const planner::WalkStep& footstep = move->footsteps[k];
    StepRecord record;
    record.robot = r;
    record.at_s = k == 0 ? t : legs.t_start_s + plan.landed_s[k - 1];
    // How far it goes from where the foot stood, in the heading at the start.
    Eigen::Isometry3d& sole = soles[footstep.foot == planner::Side::kLeft ? 0 : 1];
    planner::AimStep(me.X_WB, sole, footstep, &record.def);
    sole = footstep.X_WSole;
    record.move = index;
    record.plan_status = "ok";
    record.t_end_s = legs.t_start_s + plan.landed_s[k];
    record.planned_W = move->footsteps[k].X_WSole.translation();
    steps.push_back(std::move(record));
  }
  move->next = move->footsteps.size();
  move->next_at_s = legs.end_s();
  if (scenario.robots[r].balance) {
    std::vector<Eigen::Vector3d> com_W;
    for (const Eigen::Vector2d& c : plan.com_W) com_W.emplace_back(c.x(), c.y(), 0.0);
    balance[r].FollowLegs({legs, std::move(com_W)});
  }
  arena->CommandTrajectory(r, std::move(legs));
}

// Each moving robot's next footstep once its last one has been taken; the
// footstep goes from where the foot is, measured, to its place, so that a
// foot that slid or landed short is put right by its next step.
void Simulation::Impl::AdvanceMoves() {
  const double t = arena->time_s();
  const double half_step = 0.5 * scenario.physics.step_s;
  for (size_t i = 0; i < moves.size(); ++i) {
    MoveRecord& move = moves[i];
    if (move.status != "moving" || t + half_step < move.next_at_s) continue;
    const int r = move.action->robot;
    if (move.next == move.footsteps.size()) {
      move.status = "ok";
      move.end_s = move.next_at_s;
      continue;
    }
    const planner::WalkStep& footstep = move.footsteps[move.next++];
    planner::StepDef def;
    planner::AimStep(arena->state(r).X_WB, SolePose(*arena, r, footstep.foot), footstep, &def);
    if (!StartStep(r, t, def, static_cast<int>(i))) {
      move.status = "step_failed";
      move.note = "footstep " + std::to_string(move.next) + " of " + std::to_string(move.footsteps.size()) + ": " +
                  steps.back().note;
      --move.next;  // not taken
      move.end_s = t;
      continue;
    }
    move.next_at_s = steps.back().t_end_s;
  }
}

// An action that moves the robot's legs ends its move: the move stops
// where it is (the footstep under way was replaced by the new motion).
void Simulation::Impl::InterruptMoves(const Action& by) {
  if (!MovesLegs(by, *models[static_cast<size_t>(by.robot)])) return;
  const double t = arena->time_s();
  for (size_t i = 0; i < moves.size(); ++i) {
    MoveRecord& move = moves[i];
    if (move.status != "moving" || move.action->robot != by.robot) continue;
    move.status = "interrupted";
    move.note = by.index >= 0 ? "by actions[" + std::to_string(by.index) + "]" : "by a later motion";
    move.end_s = t;
    if (!move.action->move.zmp_gait) continue;
    // A zmp walk's footsteps were recorded when it was planned: those not
    // yet down were not taken.
    move.next = 0;
    for (StepRecord& step : steps) {
      if (step.move != static_cast<int>(i)) continue;
      if (step.t_end_s <= t) {
        ++move.next;
      } else {
        step.plan_status = "interrupted";
        step.note = move.note;
      }
    }
  }
}

void Simulation::Impl::MeasureSteps() {
  const double t = arena->time_s();
  for (StepRecord& step : steps) {
    if (step.landed_W || step.plan_status != "ok" || t < step.t_end_s + kStepSettle_s) continue;
    step.landed_W = SolePose(*arena, step.robot, step.def.stepping).translation();
  }
  for (MoveRecord& move : moves) {
    if (move.reached_W || move.status != "ok" || t < move.end_s + kStepSettle_s) continue;
    const int r = move.action->robot;
    move.reached_W = SoleMidpoint(*arena, r);
    const double turned = Heading(arena->state(r).X_WB) - move.heading0_rad;
    move.turned_rad = std::atan2(std::sin(turned), std::cos(turned));
  }
}

Simulation::Simulation(const Scenario& scenario) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.scenario = scenario;
  arena::ArenaDef def;
  def.physics = scenario.physics;
  def.servo = scenario.servo;
  def.distance_m = scenario.distance_m;
  for (int r = 0; r < 2; ++r) {
    std::shared_ptr<const robots::RobotModel> model = scenario.robots[r].model;
    if (!model) {
      model = r == 1 && scenario.robots[1].urdf == scenario.robots[0].urdf
                  ? m.models[0]
                  : std::make_shared<const robots::RobotModel>(robots::RobotModel::LoadFile(scenario.robots[r].urdf));
    }
    m.models.push_back(model);
  }
  // Without start_jitter nothing is added, not even zeros: the start is the
  // file's to the bit.
  if (scenario.start_jitter) {
    m.start_draws = DrawStart(*scenario.start_jitter, scenario.seed, m.models);
    def.distance_m += m.start_draws->distance_offset_m;
  }
  for (size_t r = 0; r < 2; ++r) {
    def.boxers[r] = {m.models[r].get(), kRobotNames[r],
                     StartPose(*m.models[r], scenario.robots[r],
                               m.start_draws ? &m.start_draws->joint_offsets_deg[r] : nullptr)};
  }
  // The arena knows fields, not files: its errors are placed in the scenario.
  try {
    m.arena = std::make_unique<arena::Arena>(def);
  } catch (const input::InputError& e) {
    throw Locate(scenario, WithDraws(e, scenario, def.distance_m));
  }
  // A punch that cannot be planned even from the start (a target out of
  // reach) is bad input, reported at the action before anything runs;
  // after a move (a walk in to punch) the start says nothing.
  bool moved = false;
  for (const Action& action : scenario.actions) {
    moved = moved || action.kind == Action::Kind::kMove;
    if (action.kind != Action::Kind::kPunch || moved) continue;
    if (const std::optional<planner::PunchPlan> refused = CheckPunchAction(action, *m.arena)) {
      throw Locate(scenario, WithDraws(input::InputError("actions[" + std::to_string(action.index) + "].punch",
                                                         refused->message +
                                                             " (from the start poses; move the robots closer "
                                                             "with robots.distance_m)"),
                                       scenario, def.distance_m));
    }
  }
  m.total_steps = std::llround(scenario.duration_s / scenario.physics.step_s);
  // A fight has its referee (the reader sets both; a Scenario built in code may not).
  if (scenario.referee || scenario.fight) {
    m.referee.emplace(scenario.referee ? *scenario.referee : scenario.fight->rules,
                      std::array{m.models[0].get(), m.models[1].get()});
  }
  if (scenario.fight) {
    for (int r = 0; r < 2; ++r) {
      if (scenario.fight->boxers[r]) {
        m.boxers[r].emplace(*scenario.fight->boxers[r], r, static_cast<std::uint64_t>(scenario.seed));
      }
    }
  }
}

// Each boxer looks at the arena as it is before the step and may start a motion.
void Simulation::Impl::LetBoxersDecide() {
  BoutView view;
  view.in_rest = referee && referee->in_rest();
  for (int r = 0; r < 2; ++r) {
    if (!boxers[r]) continue;
    view.me_down = referee && referee->down(r);
    view.opponent_down = referee && referee->down(1 - r);
    const bool busy = arena->servo(r).TrajectoryActive(arena->time_s());
    if (std::optional<Action> a = boxers[r]->Decide(*arena, view, busy)) {
      a->at_s = arena->time_s();
      commanded.push_back(std::move(*a));  // a deque keeps addresses: strike records point at their action
      Dispatch(commanded.back());
    }
  }
}

Simulation::~Simulation() = default;

std::string StrikeResult(const StrikeRecord& strike) {
  if (!strike.planned) return "not_planned";
  if (!strike.contact) return "missed";
  if (strike.hit) return "hit";
  return strike.blocked ? "blocked" : "elsewhere";
}

struct SimulationState::Impl {
  const void* owner = nullptr;  // the Simulation::Impl it was taken from
  size_t next_action = 0;
  StrikeTracker strikes;
  std::vector<StepRecord> steps;
  std::vector<MoveRecord> moves;
  std::optional<referee::Referee> referee;
  std::optional<Boxer> boxers[2];
  BalanceController balance[2];
  std::vector<GetUpRecord> get_ups;
  int auto_get_ups[2] = {0, 0};
  std::optional<double> still_since_s[2];
  RecoveryStepController recovery[2];
};

std::uint64_t SimulationState::Hash() const {
  std::uint64_t h = arena_.Hash();
  const auto mix = [&h](std::uint64_t v) {
    for (int i = 0; i < 8; ++i) h = (h ^ ((v >> (8 * i)) & 0xff)) * 1099511628211ull;
  };
  mix(impl_ ? impl_->next_action : 0);
  // Fight mode: the referee's calls so far and what each boxer has done.
  if (impl_ && impl_->referee) mix(impl_->referee->events().size());
  for (int r = 0; impl_ && r < 2; ++r) {
    if (!impl_->boxers[r]) continue;
    const BoxerTally& t = impl_->boxers[r]->tally();
    mix(static_cast<std::uint64_t>(t.punches) << 32 | static_cast<std::uint64_t>(t.blocks));
  }
  return h;
}

SimulationState Simulation::Snapshot() {
  SimulationState state;
  state.arena_ = impl_->arena->Snapshot();
  state.impl_ = std::make_shared<const SimulationState::Impl>(
      SimulationState::Impl{impl_.get(),
                            impl_->next_action,
                            impl_->strikes,
                            impl_->steps,
                            impl_->moves,
                            impl_->referee,
                            {impl_->boxers[0], impl_->boxers[1]},
                            {impl_->balance[0], impl_->balance[1]},
                            impl_->get_ups,
                            {impl_->auto_get_ups[0], impl_->auto_get_ups[1]},
                            {impl_->still_since_s[0], impl_->still_since_s[1]},
                            {impl_->recovery[0], impl_->recovery[1]}});
  return state;
}

void Simulation::Restore(const SimulationState& state) {
  if (!state.impl_ || state.impl_->owner != impl_.get()) {
    throw std::invalid_argument("restore: the state was not taken from this simulation");
  }
  impl_->arena->Restore(state.arena_);
  impl_->next_action = state.impl_->next_action;
  impl_->strikes = state.impl_->strikes;
  impl_->steps = state.impl_->steps;
  impl_->moves = state.impl_->moves;
  impl_->referee = state.impl_->referee;
  for (int r = 0; r < 2; ++r) impl_->boxers[r] = state.impl_->boxers[r];
  for (int r = 0; r < 2; ++r) impl_->balance[r] = state.impl_->balance[r];
  for (int r = 0; r < 2; ++r) impl_->recovery[r] = state.impl_->recovery[r];
  impl_->get_ups = state.impl_->get_ups;
  for (int r = 0; r < 2; ++r) impl_->auto_get_ups[r] = state.impl_->auto_get_ups[r];
  for (int r = 0; r < 2; ++r) impl_->still_since_s[r] = state.impl_->still_since_s[r];
}

arena::StepStatus Simulation::Step() {
  Impl& m = *impl_;
  const double t = m.arena->time_s();
  const double half_step = 0.5 * m.scenario.physics.step_s;
  while (m.next_action < m.scenario.actions.size() &&
         m.scenario.actions[m.next_action].at_s <= t + half_step) {
    m.Dispatch(m.scenario.actions[m.next_action]);
    ++m.next_action;
  }
  m.AdvanceMoves();
  if (m.scenario.fight) m.LetBoxersDecide();
  // At a servo tick, after every command of this step: the arena ticks the
  // servos at the start of the step.
  if (m.arena->steps() % m.arena->compiled()->steps_per_tick() == 0) {
    m.AutoGetUp();
    bool getting_up[2] = {false, false};
    for (GetUpRecord& g : m.get_ups) {
      if (g.status != "running") continue;
      TickGetUp(m.arena.get(), &g);
      getting_up[g.robot] = true;
    }
    for (int r = 0; r < 2; ++r) {
      // A get-up holds the legs: the balance takes them over when it ends.
      if (getting_up[r]) m.balance[r].LegsCommanded();
      // Before the balance: while a step's goals run it keeps out of the legs.
      if (m.scenario.robots[r].recovery_step && !getting_up[r]) m.recovery[r].Tick(m.arena.get(), r);
      if (m.scenario.robots[r].balance && !getting_up[r]) {
        m.balance[r].Tick(m.arena.get(), r, m.strikes.ActiveKick(r, *m.arena, m.arena->time_s()));
      }
    }
  }
  const arena::StepStatus status = m.arena->Step();
  if (status.ok) {
    m.strikes.Update(m.arena.get());
    m.MeasureSteps();
    for (GetUpRecord& g : m.get_ups) UpdateGetUp(*m.arena, &g);
    if (m.referee) m.referee->Update(*m.arena);
  }
  return status;
}

void Simulation::Command(Action action) {
  Impl& m = *impl_;
  if (action.robot != 0 && action.robot != 1) throw std::invalid_argument("command: robot must be 0 or 1");
  action.at_s = m.arena->time_s();
  // A deque keeps addresses: strike records point at their action.
  m.commanded.push_back(std::move(action));
  m.Dispatch(m.commanded.back());
}

bool Simulation::done() const {
  // A fight's run ends with its bout.
  return impl_->arena->steps() >= impl_->total_steps ||
         (impl_->scenario.fight && impl_->referee && impl_->referee->over());
}

arena::StepStatus Simulation::RunToEnd() {
  while (!done()) {
    const arena::StepStatus s = Step();
    if (!s.ok) return s;
  }
  return {};
}

std::optional<referee::Referee> Simulation::Match() const {
  if (!impl_->referee) return std::nullopt;
  referee::Referee match = *impl_->referee;
  if (!match.over()) match.Finish(impl_->arena->time_s());
  return match;
}

const referee::Referee* Simulation::referee() const { return impl_->referee ? &*impl_->referee : nullptr; }

const Scenario& Simulation::scenario() const { return impl_->scenario; }
const arena::Arena& Simulation::arena() const { return *impl_->arena; }
const std::vector<StrikeRecord>& Simulation::strikes() const { return impl_->strikes.records(); }

std::string Simulation::ReportJson(const std::string& error, int frames,
                                   const std::string& frames_dir) const {
  const Impl& m = *impl_;
  const arena::Arena& a = *m.arena;
  Json j;
  j["scenario"] = m.scenario.name;
  j["status"] = error.empty() ? "ok" : "failed";
  j["error"] = error.empty() ? Json(nullptr) : Json(error);
  j["duration_s"] = m.scenario.duration_s;
  j["simulated_s"] = a.time_s();
  j["steps"] = a.steps();
  j["seed"] = m.scenario.seed;
  j["physics"] = {{"step_s", m.scenario.physics.step_s},
                  {"solver_iterations", m.scenario.physics.solver_iterations},
                  {"friction", m.scenario.physics.friction},
                  {"gravity_m_s2", m.scenario.physics.gravity_m_s2}};
  j["distance_m"] = a.def().distance_m;
  if (m.start_draws) j["start_jitter"] = StartJitterJson(*m.scenario.start_jitter, *m.start_draws, m.models);

  // Servo compliance over both robots, then per robot. Speeds are judged
  // against each joint's own limit (speed / limit).
  auto worst_of = [&](auto field) { return a.stats(0).*field >= a.stats(1).*field ? 0 : 1; };
  auto joint_name = [&](int r, const std::string& joint) {
    return joint.empty() ? Json(nullptr) : Json(std::string(kRobotNames[r]) + "/" + joint);
  };
  Json servo;
  servo["limit_rad_s"] = m.scenario.servo.LimitRadPerS();
  servo["tick_s"] = m.scenario.servo.tick_s;
  servo["max_step_deg"] = m.scenario.servo.max_step_deg;
  servo["use_urdf_velocity_limits"] = m.scenario.servo.use_urdf_velocity_limits;
  const int fastest = worst_of(&arena::RobotStats::max_joint_speed_rad_s);
  servo["max_joint_speed_rad_s"] = a.stats(fastest).max_joint_speed_rad_s;
  servo["max_joint"] = joint_name(fastest, a.stats(fastest).max_joint);
  const int ratio = worst_of(&arena::RobotStats::max_speed_ratio);
  servo["max_speed_ratio"] = a.stats(ratio).max_speed_ratio;
  servo["max_speed_ratio_joint"] = joint_name(ratio, a.stats(ratio).max_speed_ratio_joint);
  const int back = worst_of(&arena::RobotStats::max_backdriven_rad_s);
  servo["max_backdriven_rad_s"] = a.stats(back).max_backdriven_rad_s;
  servo["max_backdriven_joint"] = joint_name(back, a.stats(back).max_backdriven_joint);
  const int back_ratio = worst_of(&arena::RobotStats::max_backdriven_ratio);
  servo["max_backdriven_ratio"] = a.stats(back_ratio).max_backdriven_ratio;
  servo["max_backdriven_ratio_joint"] = joint_name(back_ratio, a.stats(back_ratio).max_backdriven_ratio_joint);
  servo["within_limit"] = a.stats(ratio).max_speed_ratio <= kServoLimitSlack;
  j["servo"] = servo;

  Json robots_json;
  for (int r = 0; r < 2; ++r) {
    const arena::RobotStats& st = a.stats(r);
    const arena::RobotState& s = a.state(r);
    Json rj;
    rj["urdf"] = m.scenario.robots[r].urdf_field;
    rj["start_pose"] = m.scenario.robots[r].pose;
    rj["fell"] = st.fell;
    rj["fell_at_s"] = st.fell_at_s ? Json(*st.fell_at_s) : Json(nullptr);
    // Only when it fell or a link other than a foot touched the floor.
    if (st.fell) rj["fell_toward"] = st.fell_toward;
    if (st.first_floor_link >= 0) {
      rj["first_floor_link"] = m.models[static_cast<size_t>(r)]->link(st.first_floor_link).name;
      rj["first_floor_link_at_s"] = *st.first_floor_link_at_s;
    }
    rj["start_torso_height_m"] = st.start_torso_height_m;
    rj["min_torso_height_m"] = st.min_torso_height_m;
    rj["final_torso_height_m"] = s.X_WB.translation().z();
    rj["max_tilt_deg"] = st.max_tilt_rad / kDegToRad;
    rj["final_torso_position_m"] = Vec(s.X_WB.translation());
    auto name_or_null = [](const std::string& n) { return n.empty() ? Json(nullptr) : Json(n); };
    rj["servo"] = {{"max_joint_speed_rad_s", st.max_joint_speed_rad_s},
                   {"max_joint", name_or_null(st.max_joint)},
                   {"max_joint_speed_at_s", st.max_joint_speed_at_s},
                   {"max_speed_ratio", st.max_speed_ratio},
                   {"max_speed_ratio_joint", name_or_null(st.max_speed_ratio_joint)},
                   {"max_backdriven_rad_s", st.max_backdriven_rad_s},
                   {"max_backdriven_joint", name_or_null(st.max_backdriven_joint)},
                   {"max_backdriven_ratio", st.max_backdriven_ratio},
                   {"max_backdriven_ratio_joint", name_or_null(st.max_backdriven_ratio_joint)}};
    // Only with the balance on: other reports stay as they were.
    if (m.scenario.robots[r].balance) {
      const BalanceController& b = m.balance[r];
      const bool ran = b.ticks > 0;
      rj["balance"] = {{"ticks", b.ticks},
                       {"strategy_ticks", b.strategy_ticks},
                       {"min_com_margin_m", ran ? Json(b.min_com_margin_m) : Json(nullptr)},
                       {"final_com_margin_m", ran ? Json(b.final_com_margin_m) : Json(nullptr)},
                       {"min_capture_margin_m", ran ? Json(b.min_capture_margin_m) : Json(nullptr)},
                       {"max_sole_drift_m", b.max_sole_drift_m},
                       {"kick_ticks", b.kick_ticks},
                       {"kick_max_lean_deg", b.kick_max_lean_rad / kDegToRad},
                       {"kick_max_capture_error_m", b.kick_max_capture_error_m},
                       {"step_ticks", b.step_ticks},
                       {"step_max_lean_deg", b.step_max_lean_rad / kDegToRad},
                       {"step_max_capture_error_m", b.step_max_capture_error_m}};
    }
    // Only with the recovery step on.
    if (m.scenario.robots[r].recovery_step) {
      const RecoveryStepController& rs = m.recovery[r];
      Json list = Json::array();
      for (const RecoveryStepRecord& k : rs.steps) {
        auto vec2 = [](const Eigen::Vector2d& v) { return Json::array({v.x(), v.y()}); };
        list.push_back({{"at_s", k.at_s},
                        {"foot", k.foot == planner::Side::kLeft ? "left" : "right"},
                        {"capture_point_m", vec2(k.capture_point_m)},
                        {"capture_margin_m", k.capture_margin_m},
                        {"status", k.status},
                        {"landed_at_s", k.landed_at_s ? Json(*k.landed_at_s) : Json(nullptr)},
                        {"landed_m", k.landed_W ? Vec(*k.landed_W) : Json(nullptr)},
                        {"capture_from_sole_m",
                         k.capture_from_sole_m ? vec2(*k.capture_from_sole_m) : Json(nullptr)}});
      }
      rj["recovery_steps"] = list;
      rj["recovery_step_max_step_ratio"] = rs.max_step_ratio;
    }
    robots_json[kRobotNames[r]] = rj;
  }
  j["robots"] = robots_json;

  Json strikes = Json::array();
  for (const StrikeRecord& s : m.strikes.records()) {
    Json sj;
    sj["kind"] = s.kind;
    sj["robot"] = kRobotNames[s.robot];
    sj["at_s"] = s.action->at_s;
    sj["limb"] = s.limb;
    sj["target"] = s.target;
    sj["punch_kind"] = s.punch_kind.empty() ? Json(nullptr) : Json(s.punch_kind);
    sj["planner"] = s.planner;
    sj["timing"] = s.timing;
    sj["planned"] = s.planned;
    sj["plan_status"] = s.plan_status;
    sj["result"] = StrikeResult(s);
    sj["waypoints"] = s.waypoints;
    sj["feature_waypoints"] = s.feature_waypoints;
    sj["trajectory_ticks"] = s.trajectory_ticks;
    sj["attack_direction"] = Vec(s.attack_direction_W);
    sj["hit"] = s.hit;
    sj["blocked"] = s.blocked;
    sj["struck_link"] = s.contact ? Json(s.struck_link) : Json(nullptr);
    sj["t_contact_s"] = s.contact ? Json(s.t_contact_s) : Json(nullptr);
    sj["fist_speed_m_s"] = s.fist_speed_m_s;
    sj["limb_momentum_kg_m_s"] = s.limb_momentum_kg_m_s;
    sj["limb_momentum_bound_kg_m_s"] = s.contact ? Json(s.limb_momentum_bound_kg_m_s) : Json(nullptr);
    sj["limb_momentum_percent_of_bound"] = s.contact && s.limb_momentum_bound_kg_m_s > 0.0
                                               ? Json(100.0 * s.limb_momentum_kg_m_s / s.limb_momentum_bound_kg_m_s)
                                               : Json(nullptr);
    sj["body_momentum_kg_m_s"] = s.body_momentum_kg_m_s;
    sj["closing_speed_m_s"] = s.closing_speed_m_s;
    // The blow: the impact phase, the headline figure.
    sj["impact_impulse_kg_m_s"] = s.impact_impulse_W.norm();
    sj["impact_impulse_vec"] = Vec(s.impact_impulse_W);
    sj["impact_duration_s"] = s.impact_duration_s;
    sj["effective_mass_kg"] = s.effective_mass_kg;
    for (size_t w = 0; w < std::size(arena::kImpulseWindows_s); ++w) {
      sj["impulse_" + std::to_string(std::lround(arena::kImpulseWindows_s[w] * 1000)) + "ms_kg_m_s"] =
          s.window_impulse_W[w].norm();
    }
    sj["struck_body_momentum_change_kg_m_s"] = s.struck_body_momentum_change_W.norm();
    sj["struck_body_momentum_change_vec"] = Vec(s.struck_body_momentum_change_W);
    sj["struck_link_momentum_change_kg_m_s"] = s.struck_link_momentum_change_W.norm();
    sj["struck_link_momentum_change_vec"] = Vec(s.struck_link_momentum_change_W);
    // What followed it: the limb leaning on the opponent.
    sj["push_impulse_kg_m_s"] = s.push_impulse_W.norm();
    sj["push_impulse_vec"] = Vec(s.push_impulse_W);
    sj["push_duration_s"] = s.push_duration_s;
    sj["peak_force_n"] = s.peak_force_n;  // per physics step: depends on the step
    sj["retract_at_s"] = s.retract_at_s >= 0.0 ? Json(s.retract_at_s) : Json(nullptr);
    sj["contact_impulse_kg_m_s"] = s.contact_impulse_n_s;  // impact + push
    sj["contact_impulse_vec"] = Vec(s.contact_impulse_W);
    if (!s.note.empty()) sj["note"] = s.note;
    strikes.push_back(sj);
  }
  j["strikes"] = strikes;

  // Only with step or move actions: a scenario without them reports as it
  // always has. (Not "steps": that is the physics step count.)
  if (!m.steps.empty()) {
    Json steps = Json::array();
    for (const StepRecord& step : m.steps) {
      Json sj;
      sj["robot"] = kRobotNames[step.robot];
      sj["at_s"] = step.at_s;
      if (step.move >= 0) sj["move"] = step.move;
      sj["foot"] = step.def.stepping == planner::Side::kLeft ? "left" : "right";
      sj["forward_m"] = step.def.step_m;
      if (step.def.left_m != 0.0) sj["left_m"] = step.def.left_m;
      if (step.def.turn_rad != 0.0) sj["turn_deg"] = step.def.turn_rad / kDegToRad;
      sj["plan_status"] = step.plan_status;
      if (!step.note.empty()) sj["note"] = step.note;
      const bool planned = step.plan_status == "ok";
      sj["end_s"] = planned ? Json(step.t_end_s) : Json(nullptr);
      sj["planned_sole_m"] = planned ? Vec(step.planned_W) : Json(nullptr);
      sj["landed_sole_m"] = step.landed_W ? Vec(*step.landed_W) : Json(nullptr);
      sj["landing_error_m"] =
          step.landed_W ? Json((*step.landed_W - step.planned_W).head<2>().norm()) : Json(nullptr);
      steps.push_back(sj);
    }
    j["footsteps"] = steps;
  }
  // Only with get-ups: other reports are as they were.
  if (!m.get_ups.empty()) {
    Json get_ups = Json::array();
    for (const GetUpRecord& g : m.get_ups) {
      Json gj;
      gj["robot"] = kRobotNames[g.robot];
      gj["trigger"] = g.trigger;
      gj["action"] = g.action_index >= 0 ? Json(g.action_index) : Json(nullptr);
      gj["at_s"] = g.at_s;
      gj["side"] = GetUpSideName(g.side);
      gj["side_from"] = g.side_from;
      gj["status"] = g.status;
      if (!g.note.empty()) gj["note"] = g.note;
      const bool moved = g.status != "not_down";
      gj["motion_s"] = moved ? Json(g.motion_s) : Json(nullptr);
      gj["motion_end_s"] = moved ? Json(g.motion_end_s) : Json(nullptr);
      const bool judged = g.status == "up" || g.status == "failed";
      gj["judged_at_s"] = judged ? Json(g.judged_at_s) : Json(nullptr);
      gj["up_at_s"] = g.status == "up" ? Json(*g.up_at_s) : Json(nullptr);
      gj["time_to_stand_s"] = g.status == "up" ? Json(*g.up_at_s - g.at_s) : Json(nullptr);
      gj["final_tilt_deg"] = judged ? Json(g.final_tilt_deg) : Json(nullptr);
      gj["final_torso_height_m"] = judged ? Json(g.final_torso_height_m) : Json(nullptr);
      gj["soles_m"] = judged ? Json::array({Vec(g.sole_W[0]), Vec(g.sole_W[1])}) : Json(nullptr);
      gj["max_commanded_step_ratio"] = moved ? Json(g.max_commanded_step_ratio) : Json(nullptr);
      gj["balance_ticks"] = moved ? Json(g.balance_ticks) : Json(nullptr);
      gj["max_setpoint_speed_ratio"] = moved ? Json(g.max_setpoint_speed_ratio) : Json(nullptr);
      gj["max_setpoint_speed_ratio_joint"] =
          g.max_setpoint_speed_ratio_joint.empty() ? Json(nullptr) : Json(g.max_setpoint_speed_ratio_joint);
      gj["max_joint_speed_ratio"] = moved ? Json(g.max_joint_speed_ratio) : Json(nullptr);
      gj["max_joint_speed_ratio_joint"] =
          g.max_joint_speed_ratio_joint.empty() ? Json(nullptr) : Json(g.max_joint_speed_ratio_joint);
      get_ups.push_back(gj);
    }
    j["get_ups"] = get_ups;
  }
  if (!m.moves.empty()) {
    Json moves = Json::array();
    for (const MoveRecord& move : m.moves) {
      Json mj;
      mj["robot"] = kRobotNames[move.action->robot];
      mj["at_s"] = move.action->at_s;
      const planner::WalkDef& walk = move.action->move.walk;
      mj["forward_m"] = walk.forward_m;
      mj["left_m"] = walk.left_m;
      mj["turn_deg"] = walk.turn_rad / kDegToRad;
      mj["footsteps"] = move.footsteps.size();
      mj["footsteps_taken"] = move.next;
      mj["status"] = move.status;
      if (!move.note.empty()) mj["note"] = move.note;
      mj["end_s"] = move.status == "moving" ? Json(nullptr) : Json(move.end_s);
      mj["planned_place_m"] = Vec(move.planned_W());
      mj["reached_place_m"] = move.reached_W ? Vec(*move.reached_W) : Json(nullptr);
      mj["place_error_m"] =
          move.reached_W ? Json((*move.reached_W - move.planned_W()).head<2>().norm()) : Json(nullptr);
      mj["turned_deg"] = move.turned_rad ? Json(*move.turned_rad / kDegToRad) : Json(nullptr);
      moves.push_back(mj);
    }
    j["moves"] = moves;
  }

  Json hits = Json::array();
  for (const arena::Hit& h : a.ledger().hits) {
    Json hj;
    hj["striking_link"] = a.BodyName(h.striker);
    hj["struck_link"] = a.BodyName(h.struck);
    hj["t_start_s"] = h.t_start_s;
    hj["duration_s"] = h.duration_s;
    hj["impact_impulse_kg_m_s"] = h.impact_impulse_n_s();
    hj["impact_duration_s"] = h.impact_duration_s;
    hj["push_impulse_kg_m_s"] = h.push_impulse_W().norm();
    hj["push_duration_s"] = h.push_duration_s();
    hj["peak_force_n"] = h.peak_force_n;
    hj["impulse_kg_m_s"] = h.impulse_n_s();
    hj["impulse_vec"] = Vec(h.impulse_W);
    hj["limb"] = h.striker_motion.limb.empty() ? Json(nullptr) : Json(h.striker_motion.limb);
    hj["striking_point_speed_m_s"] = h.striker_motion.point_speed_m_s;
    hj["limb_momentum_kg_m_s"] = h.limb_momentum_along_impulse();
    hj["closing_speed_m_s"] = h.closing_speed_m_s;
    hj["effective_mass_kg"] = h.effective_mass_kg();
    hj["contact_point_m"] = Vec(h.p_first_W);
    hits.push_back(hj);
  }
  j["hits"] = hits;
  j["frames"] = {{"count", frames}, {"dir", frames_dir.empty() ? Json(nullptr) : Json(frames_dir)}};
  if (m.scenario.fight) {
    Json fight = Json::object();
    for (int r = 0; r < 2; ++r) {
      if (!m.boxers[r]) {
        fight[kRobotNames[r]] = "scripted";
        continue;
      }
      const BoxerTally& n = m.boxers[r]->tally();
      fight[kRobotNames[r]] = {{"style", m.boxers[r]->style().name},
                               {"punches", n.punches},
                               {"step_strikes", n.step_strikes},
                               {"blocks", n.blocks},
                               {"steps_in", n.steps_in},
                               {"steps_out", n.steps_out},
                               {"footwork", m.boxers[r]->style().walks ? "walk" : "step"},
                               {"walks_in", n.walks_in},
                               {"walks_out", n.walks_out},
                               {"back_to_guard", n.guards},
                               {"no_opening", n.no_opening}};
    }
    j["fight"] = fight;
  }
  if (const std::optional<referee::Referee> match = Match()) {
    j["match"] = Json::parse(referee::MatchReport(*match, {kRobotNames[0], kRobotNames[1]}).dump());
  }
  return j.dump(2) + "\n";
}

}  // namespace naobox::scenarios
