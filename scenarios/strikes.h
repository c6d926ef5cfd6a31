// Internal to scenarios: turns punch / step-and-strike / kick actions into
// planned joint trajectories for the arena, and measures what each one
// delivered at its striking limb's first contact with the opponent.
#pragma once

#include <vector>

#include "naobox/arena/arena.h"
#include "naobox/planner/punch.h"
#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {

// The punch an action asks for, planned from the arena's current state.
planner::PunchPlan PlanPunchAction(const Action& action, const arena::Arena& arena);

class StrikeTracker {
 public:
  // Plans the action from the arena's current state and commands it.
  void Start(const Action& action, arena::Arena* arena);
  // After each physics step: attribute new hits to the strikes in flight.
  void Update(const arena::Arena& arena);
  // Robot `robot` starts another motion at t_s: its earlier strikes stop
  // counting contacts.
  void Interrupt(int robot, double t_s);
  const std::vector<StrikeRecord>& records() const { return records_; }

 private:
  void StartStepStrike(const Action& action, arena::Arena* arena, StrikeRecord* record);
  void StartKick(const Action& action, arena::Arena* arena, StrikeRecord* record);

  std::vector<StrikeRecord> records_;
  size_t hits_seen_ = 0;
};

}  // namespace naobox::scenarios
