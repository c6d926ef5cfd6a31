// Internal to scenarios: turns punch / step-and-strike / kick actions into
// planned joint trajectories for the arena, and measures what each one
// delivered at its striking limb's first contact with the opponent.
#pragma once

#include <optional>
#include <vector>

#include "naobox/arena/arena.h"
#include "balance.h"
#include "naobox/planner/punch.h"
#include "naobox/planner/whole_body.h"
#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {

// The punch an action asks for, planned from the arena's current state.
planner::PunchPlan PlanPunchAction(const Action& action, const arena::Arena& arena);
// ... or only checked (planner::CheckPunch): the refusal, or nothing.
std::optional<planner::PunchPlan> CheckPunchAction(const Action& action, const arena::Arena& arena);

// A step_strike action planned from the arena's current state: its step,
// and its punch from where the body will be when the fist arrives (the
// middle of the weight transfer). `step`: that step already planned (by
// PlanStepOfStepStrike from the same state), to try several punches on it.
struct StepStrikePlan {
  planner::StepPlan step;
  planner::PunchPlan punch;  // planned only when the step is
  size_t k_contact = 0;      // the step's tick at which the fist is to arrive
  size_t k_punch = 0;        // ... and at which the punch starts
};
planner::StepPlan PlanStepOfStepStrike(const Action& action, const arena::Arena& arena);
StepStrikePlan PlanStepStrikeAction(const Action& action, const arena::Arena& arena,
                                    const planner::StepPlan* step = nullptr);

// The first servo tick at or after t: trajectories start on the tick grid.
double NextTick(double t, double tick);

// Both legs' dofs, the left leg's first, each in the URDF's order.
std::vector<int> LegDofs(const robots::RobotModel& model);
// The legs' joints of a whole-body plan (both legs, root side first): the
// arms keep what they were doing.
robots::JointTrajectory LegsOf(const robots::RobotModel& model, const robots::JointTrajectory& plan);

class StrikeTracker {
 public:
  // Plans the action from the arena's current state and commands it.
  void Start(const Action& action, arena::Arena* arena);
  // After each physics step: attribute new hits to the strikes in flight,
  // and send a limb whose blow has landed back (its plan's retract).
  void Update(arena::Arena* arena);
  // Robot `robot` starts another motion at t_s: its earlier strikes stop
  // counting contacts.
  void Interrupt(int robot, double t_s);
  const std::vector<StrikeRecord>& records() const { return records_; }
  // The kick of `robot` under way at the servo tick t_s (its latest motion,
  // its kicking leg still on the commanded trajectory), or none.
  std::optional<LegGuide> ActiveKick(int robot, const arena::Arena& arena, double t_s) const;
  // The step of the step_strike `robot` was last commanded (by Start): its
  // legs' trajectory and the step plan's CoM at each tick; none if its
  // latest strike is not a step_strike or was not commanded.
  std::optional<BalanceController::FollowedLegs> StepOfLatest(int robot) const;

 private:
  void StartStepStrike(const Action& action, arena::Arena* arena, StrikeRecord* record);
  void StartKick(const Action& action, arena::Arena* arena, StrikeRecord* record);
  void Retract(size_t strike, arena::Arena* arena);

  // What a strike needs to cut its motion short: the commanded trajectory
  // of its striking limb and where that trajectory's retract starts.
  struct Motion {
    Motion() = default;
    Motion(robots::JointTrajectory t, size_t retract, bool retracted_already)
        : trajectory(std::move(t)), retract_start(retract), retracted(retracted_already) {}
    robots::JointTrajectory trajectory;
    size_t retract_start = 0;  // samples.size(): no retract
    bool retracted = false;
    // A kick's: the plan's CoM at each tick, the stance side, and the
    // trajectory last commanded (the plan, or from sample `commanded_from`
    // of it on, its retract's tail).
    bool kick = false;
    std::vector<Eigen::Vector3d> com_W;  // a step_strike's too, its step plan's
    robots::JointTrajectory step_legs;   // a step_strike's step, as commanded
    size_t approach_end = 0;             // ... and its tick where the punch's approach ends
    planner::Side stance = planner::Side::kLeft;
    robots::JointTrajectory commanded;
    size_t commanded_from = 0;
  };
  std::vector<StrikeRecord> records_;
  std::vector<Motion> motions_;  // parallel to records_
  size_t hits_seen_ = 0;
};

}  // namespace naobox::scenarios
