// Closed-loop standing balance (robots.*.balance): at every servo tick
// while the robot stands with no leg action running, the centre of mass
// and its velocity are measured from the physics and the legs' setpoints
// are corrected so that the capture point (Pratt et al., "Capture point: a
// step toward humanoid push recovery", Humanoids 2006) returns over the
// centre of the support polygon.
//
// - Ankle strategy: the whole body leans about the ankles (ankle pitch and
//   roll, the hips turned back by as much so the torso stays upright),
//   integrating the capture point's offset from the polygon's centre: the
//   CoM settles over the centre, its velocity damped.
// - When the capture point comes within kSaturationMargin_m of the
//   polygon's edge the ankles can do no more (the centre of pressure is at
//   the edge), and the hips and knees take over while it is there, each
//   measured to help (docs/scenarios.md, "balance"): falling forward the
//   torso bends forward at the hips, whose reaction pushes the hips back
//   (the hip strategy: Horak and Nashner, J. Neurophysiol. 1986); to a side
//   the hip rolls lean the torso towards the fall, the same reaction
//   sideways, and the leg on that side straightens, lifting the hip the
//   robot tips over; falling back both knees bend, lowering the CoM, which
//   shortens the capture point's lead v / omega = v sqrt(z / g) (CoM height
//   variation: Koolen et al., Humanoids 2016).
//
// - During a kick the support polygon is the stance sole alone: the stance
//   ankle leans against the measured capture point's offset from the kick
//   plan's CoM (the stance hip turned back by as much), on top of the
//   plan's goals (GuidedTick).
// - During a step, a walk or a step_strike's step, both ankles lean alike
//   against the measured capture point's offset from the plan's (the hips
//   turned back by as much): the legs move as a parallelogram, so the
//   pelvis shifts over the soles and a swinging foot keeps its place on the
//   floor and its attitude.
//
// Every correction is a servo goal, so the servo layer holds it to each
// joint's speed limit.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "naobox/arena/arena.h"
#include "naobox/planner/whole_body.h"
#include "naobox/robots/trajectory.h"

namespace naobox::scenarios {

// What the controller measured at one tick, in the robot's start heading
// (x forward, y left) about the support polygon's centre.
struct BalanceMeasure {
  bool upright = false;  // torso within 30 degrees of vertical, a sole on the floor
  Eigen::Vector2d com_m = Eigen::Vector2d::Zero();  // CoM on the floor
  Eigen::Vector2d com_velocity_m_s = Eigen::Vector2d::Zero();
  Eigen::Vector2d capture_point_m = Eigen::Vector2d::Zero();  // com + velocity / omega
  double com_height_m = 0.0;                                  // above the soles
  double com_margin_m = 0.0;  // CoM to the polygon's edge, positive inside
  double capture_margin_m = 0.0;
  // The polygon's extent about its centre: back (< 0), front, right (< 0), left.
  double back_m = 0.0, front_m = 0.0, right_m = 0.0, left_m = 0.0;
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();  // that centre, in the start heading
  Eigen::Vector3d sole_W[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // left, right
  bool on_floor[2] = {false, false};  // the foot touches the floor (the ledger), left, right
};

BalanceMeasure MeasureBalance(const arena::Arena& arena, int r);

// A leg motion under way that the balance follows: a kick
// (StrikeTracker::ActiveKick), or a step, walk or step_strike's step
// (BalanceController::FollowLegs). Points into the motion, valid for the
// tick it is asked at.
struct LegGuide {
  const robots::JointTrajectory* trajectory = nullptr;  // as commanded (the plan, or its retract's tail)
  size_t sample = 0;                                    // of `trajectory` at this tick
  size_t plan_sample = 0;                               // the same sample in the plan
  const std::vector<Eigen::Vector3d>* com_W = nullptr;  // the plan's CoM at each of its ticks
  // A kick's stance side: only that leg is corrected (the other must
  // strike). None: a step or walk, both legs lean alike.
  std::optional<planner::Side> stance;
  // Samples [hold_from, hold_to) of the plan through which the lean is
  // held where it was (zero from the motion's first tick): a step_strike's
  // step until its punch's approach ends, the punch being aimed from the
  // body the step plans.
  size_t hold_from = 0, hold_to = 0;
};

// The controller of one robot, as a value (the simulation's snapshots copy it).
struct BalanceController {
  // The leg goals it corrects: the servo's when the legs were last left
  // alone (a pose's, or where a step or walk ended). Empty while a leg
  // action runs.
  std::optional<Eigen::VectorXd> nominal;
  double lean_forward_rad = 0.0;  // the ankle strategy's integral
  double lean_left_rad = 0.0;
  // How far each edge's hip and knee strategy is engaged, 0 to 1.
  double strategy_front = 0.0, strategy_back = 0.0, strategy_left = 0.0, strategy_right = 0.0;

  // What it saw while it ran (report.json's robots.*.balance).
  long long ticks = 0;
  long long strategy_ticks = 0;  // ticks with the hip or leg strategy on
  double min_com_margin_m = 1e9;
  double min_capture_margin_m = 1e9;
  double final_com_margin_m = 0.0;
  // Where the soles stood when it took over (after the last leg action).
  std::optional<Eigen::Vector3d> sole_start_W[2];
  double max_sole_drift_m = 0.0;

  // One servo tick of robot r: commands the corrected leg goals, or, while
  // a leg action it does not follow runs or the robot is down, nothing.
  //
  // During a kick (`kick` given) it balances on the stance sole instead:
  // the stance leg's ankle pitch and roll (the hip turned back by as much)
  // follow the plan's goals plus a lean against the measured capture
  // point's offset from the plan's CoM (docs/scenarios.md, "balance").
  // During a followed step or walk (FollowLegs) both legs get that lean.
  void Tick(arena::Arena* arena, int r, const std::optional<LegGuide>& kick = std::nullopt);

  // A step or walk just commanded on the legs (`legs`, every leg dof) with
  // its plan's CoM at each of its ticks: from the next tick to its last the
  // balance follows it. Dropped by LegsCommanded.
  struct FollowedLegs {
    robots::JointTrajectory legs;
    std::vector<Eigen::Vector3d> com_W;
    size_t hold_from = 0, hold_to = 0;  // as LegGuide's
  };
  void FollowLegs(FollowedLegs motion);
  std::optional<FollowedLegs> followed;

  // During a kick, step or walk: the capture point's offset at the motion's
  // first tick (the model's standing error, which the plan does not know),
  // and what it saw (report.json's robots.*.balance.kick_* and step_*).
  bool in_motion = false;
  std::optional<Eigen::Vector2d> motion_error0;
  long long kick_ticks = 0;
  double kick_max_lean_rad = 0.0;
  double kick_max_capture_error_m = 0.0;
  long long step_ticks = 0;
  double step_max_lean_rad = 0.0;
  double step_max_capture_error_m = 0.0;
  double lean_forward_now_rad = 0.0, lean_left_now_rad = 0.0;  // the last tick's lean
  void GuidedTick(arena::Arena* arena, int r, const LegGuide& guide);
  // A leg action (or a pose with legs) was just commanded: drop the nominal
  // and any motion followed.
  void LegsCommanded();
  // A leg trajectory runs: the nominal is taken again when it ends.
  void DropNominal();
};

}  // namespace naobox::scenarios
