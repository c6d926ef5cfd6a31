// The recovery step (robots.*.recovery_step): when a push forward puts a
// standing robot's capture point (Pratt et al., "Capture point: a step
// toward humanoid push recovery", Humanoids 2006) out of its support
// polygon, past what the standing balance's ankle, hip and knee strategies
// bring back (scenarios/src/balance.h), the robot steps: one foot lifts,
// swings and lands flat with its ankle just beyond the capture point as
// predicted for the landing; the legs then go to a stance on both soles
// and the standing balance takes them over.
//
// The swing leg's goals come from a leg IK relative to the measured torso
// at every servo tick (the foot follows a floor-fixed path while the robot
// tips), the stance leg holds its goals; every goal is a servo trajectory
// (one tick's while swinging), so the servo layer holds it to each joint's
// speed limit and the balance stays out of the legs while it runs
// (Servo::DofOnTrajectory), taking their last goals as its nominal after.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "naobox/arena/arena.h"
#include "naobox/planner/whole_body.h"

namespace naobox::scenarios {

// One recovery step (report.json's robots.*.recovery_steps).
struct RecoveryStepRecord {
  double at_s = 0.0;  // the tick it started
  planner::Side foot = planner::Side::kLeft;
  // The capture point at the start, in the robot's start heading (x
  // forward, y left) from the soles' centre, and its margin (< 0: outside).
  Eigen::Vector2d capture_point_m = Eigen::Vector2d::Zero();
  double capture_margin_m = 0.0;
  std::string status = "stepping";  // then landed, interrupted (a later leg action) or fell
  std::optional<double> landed_at_s;
  // Where the sole came down (its origin, under the ankle; world), and the
  // capture point then relative to it, in the start heading.
  std::optional<Eigen::Vector3d> landed_W;
  std::optional<Eigen::Vector2d> capture_from_sole_m;
};

// The controller of one robot, as a value (the simulation's snapshots copy it).
struct RecoveryStepController {
  // One servo tick of robot r, before the standing balance's: while the
  // robot stands with no leg action running, starts a step when the
  // capture point leaves the support polygon; while stepping, commands the
  // legs. Does nothing while another leg action runs or the robot is down.
  void Tick(arena::Arena* arena, int r);
  // At the landing: the legs' trajectory from `q_landed` to a stance on
  // both soles, after which the balance takes them.
  void Settle(arena::Arena* arena, int r, const Eigen::VectorXd& q_landed);

  // The step under way.
  bool stepping = false;
  planner::Side foot = planner::Side::kLeft;
  double start_s = 0.0;
  bool descending = false;
  Eigen::Vector3d lift_off_W = Eigen::Vector3d::Zero();  // the swing sole when it started
  double yaw_rad = 0.0;                                   // the swing sole's heading, kept
  Eigen::Vector2d target_W = Eigen::Vector2d::Zero();     // the sole's origin lands here
  Eigen::VectorXd stance_goal;                            // the stance leg's goals, held
  std::optional<double> floor_z_m;  // the soles' height standing, taken at the first tick
  double quiet_until_s = 0.0;       // after a landing, no new step before this

  // What it did (report.json).
  std::vector<RecoveryStepRecord> steps;
  double max_step_ratio = 0.0;  // largest goal change commanded / (speed limit x tick)
};

}  // namespace naobox::scenarios
