// Internal to scenarios: an autonomous boxer (fight mode, docs/fight.md).
// Every decide_every_s it looks at what a robot could perceive (the
// opponent's link poses, their motion since its last look, the distance, its
// own state) and chooses: block, step in or out (a step in may carry a
// punch: a step-and-strike), throw a punch, or keep its guard. It never sees
// the opponent's plans. Deterministic given its seed.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "naobox/arena/arena.h"
#include "naobox/planner/punch.h"
#include "naobox/planner/whole_body.h"
#include "naobox/robots/kinematics.h"
#include "naobox/scenarios/scenario.h"

namespace naobox::scenarios {

// What the boxer may know of the bout (the referee's calls are public).
struct BoutView {
  bool in_rest = false;
  bool me_down = false, opponent_down = false;
};

// What it chose, for the report: counts per decision.
struct BoxerTally {
  int punches = 0, blocks = 0, steps_in = 0, steps_out = 0, guards = 0;
  int step_strikes = 0;  // steps in that carried a punch (not in punches or steps_in)
  int walks_in = 0, walks_out = 0;  // ZMP walks (a style that walks), not in steps_in or steps_out
  int no_opening = 0;  // decided to throw, but no punch was open (every plan blocked or out of reach)
};

class Boxer {
 public:
  Boxer(const BoxerStyle& style, int robot, std::uint64_t seed);

  // At time t (physics step granularity): an action to start now, or none.
  // `busy`: its own motion still runs (a strike, a step).
  std::optional<Action> Decide(const arena::Arena& arena, const BoutView& bout, bool busy);

  const BoxerStyle& style() const { return style_; }
  const BoxerTally& tally() const { return tally_; }

 private:
  std::vector<planner::PunchRequest> Repertoire();
  double Score(const arena::Arena& arena, const Eigen::Isometry3d& X_WB, const planner::PunchPlan& plan,
               robots::LimbId arm);
  std::optional<Action> ChoosePunch(const arena::Arena& arena);
  std::optional<Action> StepStrike(const arena::Arena& arena);
  std::optional<Action> ChooseStepStrike(const arena::Arena& arena);
  double LeftFootAhead(const arena::Arena& arena) const;
  double ToeGap(const arena::Arena& arena, const planner::StepDef& step) const;
  Action Guard() const;
  Action Block(const arena::Arena& arena, const Eigen::Vector3d& threatened, const Eigen::Vector3d& fist_ahead) const;
  Action Move(const arena::Arena& arena, bool in) const;
  Action Walk(double forward_m) const;

  BoxerStyle style_;
  int robot_ = 0;
  std::mt19937_64 rng_;
  double next_decision_s_ = 0.0;
  double idle_since_s_ = 0.0;  // its own motion ended here
  double next_move_s_ = 0.0;   // no step before this (kMoveRetry_s after the last)
  bool was_busy_ = false;
  bool counter_ = false;       // it has just blocked: it throws next without rolling for it
  bool in_guard_ = true;       // its last pose is the plain guard
  // The opponent's fists at its last look (world), to see their motion.
  std::optional<Eigen::Vector3d> last_fists_[2];
  double last_look_s_ = 0.0;
  BoxerTally tally_;
  robots::Kinematics scratch_kin_;  // Score's, kept to save its allocations
};

}  // namespace naobox::scenarios
