// A scenario running in the arena: start poses, actions dispatched at their
// times (poses, punches, step-and-strike, kicks), strikes measured, and the
// report built. The runner adds files, frames and progress around it; tests
// and benchmarks use it directly.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "naobox/arena/arena.h"
#include "naobox/scenarios/scenario.h"

namespace naobox::scenarios {

// What became of one punch / step-and-strike / kick action.
struct StrikeRecord {
  const Action* action = nullptr;
  std::string kind;  // "punch", "step_strike", "kick"
  int robot = 0;
  std::string limb, target, planner, timing;  // the scenario format's names ("" when none applies)
  std::string punch_kind;                     // "jab", "cross", "hook", "uppercut"; "" for a kick
  robots::LimbId limb_id = robots::LimbId::kRArm;
  planner::Target target_id = planner::Target::kHead;
  int target_link = -1;  // the opponent's link that is the target; -1: target_id's (a kick's is set)
  bool planned = false;          // the planner produced a motion
  std::string plan_status;       // "reached target", "iteration cap", ...
  int waypoints = 0;             // raw planner waypoints
  int feature_waypoints = 0;
  int trajectory_ticks = 0;
  double t_start_s = 0.0;
  // Contacts from t_start_s until here count for this strike: its motion
  // plus a settling time, cut short when the robot starts another action.
  double window_end_s = 0.0;
  Eigen::Vector3d attack_direction_W = Eigen::Vector3d::UnitX();
  // Measured at the striking limb's first contact with the opponent:
  bool contact = false;
  bool hit = false;      // that contact is on the target
  bool blocked = false;  // that contact is on the opponent's arm
  std::string struck_link;
  int hit_index = -1;    // into the ledger's hits
  double impulse_sign = 1.0;  // -1 when the ledger names the opponent as that hit's striker
  double t_contact_s = 0.0;
  double fist_speed_m_s = 0.0;
  double limb_momentum_kg_m_s = 0.0;  // sum m v of the limb along the attack direction
  // The most the limb could carry along it under the joint-speed limits, at
  // its configuration at the end of the first contact step (planner/momentum_bound.h).
  double limb_momentum_bound_kg_m_s = 0.0;
  // What the opponent received from that contact episode (the ledger's hit,
  // signed so that it is the impulse on the opponent): the whole episode,
  // and its impact and push phases (docs/measurements.md).
  double contact_impulse_n_s = 0.0;
  Eigen::Vector3d contact_impulse_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d impact_impulse_W = Eigen::Vector3d::Zero();
  double impact_duration_s = 0.0;
  Eigen::Vector3d push_impulse_W = Eigen::Vector3d::Zero();
  double push_duration_s = 0.0;
  Eigen::Vector3d window_impulse_W[std::size(arena::kImpulseWindows_s)] = {
      Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double peak_force_n = 0.0;
  Eigen::Vector3d struck_body_momentum_change_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d struck_link_momentum_change_W = Eigen::Vector3d::Zero();
  double closing_speed_m_s = 0.0;
  double effective_mass_kg = 0.0;
  double body_momentum_kg_m_s = 0.0;  // whole attacker along the attack direction
  // When the limb was sent back after the blow (its retract), -1: never.
  double retract_at_s = -1.0;
  // Step-and-strike and kicks: did the striker stay up afterwards?
  std::string note;
};

// What a strike came to, apart from whether it could be planned:
// "hit" (first contact on the target), "blocked" (on an arm), "elsewhere"
// (another link), "missed" (planned, no contact), "not_planned".
std::string StrikeResult(const StrikeRecord& strike);

// Everything of a running scenario that changes, as a value: the arena's
// state (arena::ArenaState), the strikes measured and in flight, the next
// action due, and in fight mode the referee and the boxers (their
// generators and what they saw last). Restored into the Simulation it was
// taken from.
class SimulationState {
 public:
  double time_s() const { return arena_.time_s(); }
  // The arena state's hash (arena::ArenaState::Hash), with the next action,
  // the referee's call count and the boxers' punch and block counts.
  std::uint64_t Hash() const;

 private:
  struct Impl;
  arena::ArenaState arena_;
  std::shared_ptr<const Impl> impl_;
  friend class Simulation;
};

class Simulation {
 public:
  // Loads the models and builds the arena. Throws ScenarioError,
  // robots::ModelError or arena::ArenaError for a setup that cannot run.
  explicit Simulation(const Scenario& scenario);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Dispatches the actions due, advances one physics step and updates the
  // strikes. Returns the arena's status (a blow-up stops the run).
  arena::StepStatus Step();
  // Starts `action` now (its at_s is set to the current time), as if the
  // scenario had it here: a pose, or a strike planned from the current
  // state and measured like the scenario's (ParseCommand makes one from text).
  void Command(Action action);
  bool done() const;  // duration reached
  // Runs to the end; returns the first failure, if any.
  arena::StepStatus RunToEnd();

  // The state now, and back to it (arena::Arena::Snapshot and Restore: a
  // run restored to a snapshot repeats, bit for bit, what followed it).
  SimulationState Snapshot();
  void Restore(const SimulationState& state);

  const Scenario& scenario() const;
  const arena::Arena& arena() const;
  const std::vector<StrikeRecord>& strikes() const;
  // With the scenario's referee: its bout so far, decided now if not over
  // (a copy: the run goes on). Without one: nothing.
  std::optional<referee::Referee> Match() const;
  // The referee as it stands (nullptr without one): the overlay's clock.
  const referee::Referee* referee() const;

  // report.json (docs/report.md): deterministic, no
  // wall-clock figures. `error` non-empty marks the run as failed.
  std::string ReportJson(const std::string& error = "", int frames = 0,
                         const std::string& frames_dir = "") const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace naobox::scenarios
