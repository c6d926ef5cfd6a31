// Whole-body kinematics with a planted foot, and the stepping motion of the
// report's step-and-strike (section III-H): centre-of-mass keyframes (shift
// over the stance foot, step the other foot forward, transfer the weight onto
// it), solved by leg IK that keeps both soles flat and the stance foot fixed.
#pragma once

#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naobox/robots/kinematics.h"
#include "naobox/robots/robot_model.h"
#include "naobox/robots/trajectory.h"

namespace naobox::planner {

enum class Side { kLeft, kRight };

// The sole frame of a side's leg (l_sole, r_sole).
robots::LimbId LegOf(Side side);
Side Other(Side side);

// Torso (root) pose implied by configuration q when the sole of `stance` is
// at X_WS: the floating base follows from the planted foot.
Eigen::Isometry3d TorsoFromStance(const robots::RobotModel& model, const Eigen::VectorXd& q,
                                  Side stance, const Eigen::Isometry3d& X_WS);

// Jacobians (each 3 x num_dofs, world) of configuration q with the sole of
// `stance` planted (its twist zero, the floating base following it): the
// angular velocity of the other sole and of the torso, and the velocity of
// the other sole's origin and of the centre of mass. The planner's leg IK
// uses them; a test checks them against finite differences of
// TorsoFromStance.
struct StanceJacobians {
  Eigen::Matrix3Xd swing_angular, swing_linear, com_linear, torso_angular;
};
StanceJacobians PlantedJacobians(const robots::RobotModel& model, const robots::Kinematics& kin, Side stance);

// The support rectangle of one sole, in that sole's frame (the foot's
// collision box footprint): x from back to front, y from right to left.
struct SoleFootprint {
  double back_m = -0.05, front_m = 0.11;
  double right_m = -0.044, left_m = 0.044;
};
SoleFootprint FootprintOf(const robots::RobotModel& model, Side side);

// Signed distance (m) from p (on the floor, world) to the edge of the convex
// support polygon of the given soles: positive inside.
double SupportMargin(const robots::RobotModel& model, const std::vector<Side>& soles,
                     const std::vector<Eigen::Isometry3d>& X_WS, const Eigen::Vector2d& p_W);

// Goals for the leg IK. Arms and head keep their angles.
struct WholeBodyGoal {
  Side stance = Side::kLeft;
  Eigen::Isometry3d X_WStance = Eigen::Isometry3d::Identity();  // planted sole
  Eigen::Isometry3d X_WSwing = Eigen::Isometry3d::Identity();   // where the other sole goes
  Eigen::Vector2d com_xy_W = Eigen::Vector2d::Zero();           // CoM on the floor
  Eigen::Matrix3d R_WTorso = Eigen::Matrix3d::Identity();       // torso attitude
  // Weight of the swing sole's orientation: 1 holds it like the other tasks;
  // below 1 it only pulls (a foot in the air may tilt where the leg's limits
  // ask), and it no longer counts in the residual.
  double swing_orientation_weight = 1.0;
  // true: the swing leg keeps its joint angles (and HipYawPitch, shared by
  // both hips, stays put); only the stance leg moves, for the CoM and the
  // torso attitude. The swing sole goal is ignored.
  bool hold_swing_leg = false;
};

struct WholeBodyIkOptions {
  int max_iterations = 60;
  double tolerance = 1e-7;   // m and rad, on every task row
  double damping = 1e-3;     // damped least squares lambda
};

struct WholeBodyIkResult {
  bool converged = false;
  Eigen::VectorXd q;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  double residual = 0.0;     // largest task error left (m or rad)
  int iterations = 0;
  std::string worst_task;    // "swing sole position", "centre of mass", ...
  std::vector<std::string> joints_at_limits;  // leg joints on a limit at the end

  // "residual 0.0023 in centre of mass; at limits: RHipRoll".
  std::string Describe() const;
};

// Leg IK over both legs (11 independent dofs: HipYawPitch is one motor):
// swing sole pose (6), CoM over the floor (2), torso roll and pitch (2; yaw
// follows), with the stance sole fixed. Jacobians are the foundation's, re-rooted at the stance
// sole. Joint limits are respected by clamping.
WholeBodyIkResult SolveWholeBody(const robots::RobotModel& model, const WholeBodyGoal& goal,
                                 const Eigen::VectorXd& q_init,
                                 const WholeBodyIkOptions& options = {});

struct StepDef {
  Side stepping = Side::kLeft;  // the foot that steps
  double step_m = 0.04;         // how far it moves forward (x of the torso frame); < 0: back
  double left_m = 0.0;          // and to the left (y of the torso frame, on the floor); < 0: right
  double turn_rad = 0.0;        // the foot's turn about the vertical, counter-clockwise from above
  double lift_m = 0.012;        // sole clearance during the swing
  double shift_s = 0.6;         // CoM from between the feet to over the stance foot
  // Over the stance foot, the CoM sits this far inside the sole's line
  // (towards the other foot): less hip shift, so the swing leg's ankle roll
  // reaches further out. 2 cm lets a foot step 3 cm out sideways (0 cm: 1 cm
  // fails, the ankle roll at its limit), with 1.8 cm of support margin.
  double com_inward_m = 0.0;
  double swing_s = 0.5;         // the stepping foot in the air
  // CoM from the stance foot onto the stepped foot. Measured in physics:
  // 0.35 s throws the robot over (the CoM accelerates at ~2 m/s^2, moving the
  // ZMP 6 cm); 0.6 s stands with 1 degree of tilt.
  double transfer_s = 0.6;
  // Where the transfer ends, as a fraction of the way from the stance foot's
  // centre to the stepped foot's centre (0.5: between the feet).
  double transfer_fraction = 0.5;
  // The CoM stays at least this far inside the support polygon.
  double com_margin_m = 0.01;
  double settle_s = 0.3;        // hold at the end
  double tick_s = 0.02;
  double max_step_deg = 10.0;   // the servo limit per tick
  // Per model dof (rad/s), overriding max_step_deg / tick_s (empty: uniform).
  Eigen::VectorXd speed_limit_rad_s;
};

enum class StepStatus { kOk, kIkFailed, kOutsideSupport, kTooFast };

struct StepPlan {
  StepStatus status = StepStatus::kOk;
  std::string message;
  robots::JointTrajectory trajectory;          // every dof at each tick (the legs change)
  std::vector<Eigen::Isometry3d> X_WB;         // predicted torso pose at each tick
  std::vector<Eigen::Vector3d> com_W;          // predicted CoM at each tick
  double transfer_start_s = 0.0, transfer_end_s = 0.0;  // relative to the plan's start
  double min_support_margin_m = 0.0;           // over the whole plan
  Eigen::Isometry3d X_WStepped = Eigen::Isometry3d::Identity();  // where the foot lands
};

// Plans the step from the robot's current state (torso X_WB, configuration
// q0, both soles on the floor).
StepPlan PlanStep(const robots::RobotModel& model, const Eigen::Isometry3d& X_WB,
                  const Eigen::VectorXd& q0, const StepDef& def);

std::string StepStatusName(StepStatus status);

// A walk as single steps (PlanStep), each foot ending `move_m` further along
// the floor's forward direction than it started (< 0: back). The feet never
// split more than `max_split_m` along it, so the longest step, from one
// staggered stance to the other, is twice that: a walk whose feet pass,
// gaining max_split_m per step. From level feet (within 5 mm) `lead` steps
// first; from a staggered stance the foot behind goes first forward, the one in front back.
// Positions are along the forward direction, from any common origin.
struct Footstep {
  Side foot = Side::kLeft;
  double to_m = 0.0;  // where the foot lands, along forward
};
std::vector<Footstep> PlanFootsteps(double left_m, double right_m, double move_m, double max_split_m,
                                    Side lead);

// A walk of the robot's place (the midpoint of its soles) and heading: the
// place moves forward_m and left_m in its start heading and turns turn_rad
// (counter-clockwise from above). Straight forward or back the feet pass
// (PlanFootsteps); sideways or turning they part and close in pairs, the foot
// on the side of the move or turn first, each pair an equal share within
// the per-step limits. Each foot keeps its start pose relative to the place
// (stance width, stagger, toe-out).
struct WalkDef {
  double forward_m = 0.0;
  double left_m = 0.0;
  double turn_rad = 0.0;
  double stride_m = 0.1;        // forward: a foot's longest step (the feet split half of it)
  double side_step_m = 0.03;    // sideways: the most the feet part
  double turn_step_rad = std::numbers::pi / 9;  // turning: the most a foot turns in one step (20 deg)
  Side lead = Side::kLeft;      // the first foot, straight from level feet
};
struct WalkStep {
  Side foot = Side::kLeft;
  Eigen::Isometry3d X_WSole = Eigen::Isometry3d::Identity();  // where the sole lands
  // The step's StepDef::com_inward_m: sideways and turning steps need the
  // swing leg's ankle roll that a CoM right over the stance foot uses up.
  double com_inward_m = 0.0;
};
// `heading_W` is the robot's floor forward at the start (unit, z = 0).
std::vector<WalkStep> PlanWalk(const Eigen::Isometry3d& X_WLeftSole, const Eigen::Isometry3d& X_WRightSole,
                               const Eigen::Vector3d& heading_W, const WalkDef& def);

// The step (foot, step_m, left_m, turn_rad in `def`; the rest kept) that
// takes the sole now at X_WSole to `goal`, for a robot whose torso is at X_WB.
void AimStep(const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_WSole, const WalkStep& goal, StepDef* def);

// The report's other attacking limb: weight on the stance leg, the other leg
// (shin and foot) kicks the opponent with the sole, then comes back.
//
// The Nao's hip flexes to 88 degrees and its torso box starts 1 cm above
// the hip, so a leg swung up from below meets the opponent's bent knees and
// thighs before its torso. The torso kick leans the torso back (the hip's
// range then raises the thigh above horizontal), folds the knee before the
// thigh rises (the foot stays tucked behind the knee) and strikes by
// unfolding the knee alone: the heel rises over the opponent's thighs and
// meets the torso near the top of its arc (docs/results.md, "Kick").
struct KickDef {
  Side kicking = Side::kRight;
  // Phases, in order (durations in s):
  double shift_s = 0.8;      // CoM over the stance foot; the arms open, clear of the knee
  double chamber_s = 0.5;    // the sole lifted chamber_height_m and forward chamber_forward_m
  double chamber_height_m = 0.03;
  double chamber_forward_m = 0.03;
  // The knee folds to cocked_knee_rad, the ankle to cocked_ankle_rad, with
  // the thigh where the chamber left it: rising with the knee open, the foot
  // swings forward into the opponent's shins. 0: fold and raise together.
  double fold_s = 0.4;
  double cock_s = 0.4;       // the thigh up to the extended hip angle, knee folded
  double cocked_knee_rad = 2.1;
  double cocked_ankle_rad = -1.1;  // toes up: the foot tucked along the shin
  // The strike: a joint-space move from the cocked leg to the extended one
  // (hip at extended_hip_pitch_rad, knee straight, this ankle angle: 0 puts
  // the sole square to the shin), timed by curve B (fast_end) or A, held to
  // the servo limit and stretched by extend_duration_scale. The hip is
  // already up, so the knee alone moves and the servos drive it at their
  // limit (1); swung up together with the hip, the 3 N m hip motors could
  // not lift the leg that fast.
  double extended_ankle_rad = 0.0;
  // The thigh's angle in the strike; NaN: the hip pitch's limit (the leg as
  // high as the hip allows, for the torso). A low kick sets it lower.
  double extended_hip_pitch_rad = std::numeric_limits<double>::quiet_NaN();
  bool fast_end = true;
  double extend_duration_scale = 1.0;
  double hold_s = 0.2;                  // extended (an executor may cut it short: KickPlan::retract_start)
  double retract_duration_scale = 2.0;  // back to the cocked leg, then the chamber (curve A)
  // The sole back on the floor where it was, the torso back upright: over
  // 0.5 s the lean's return rocks the robot onto its toes and both soles
  // lift; over 1 s the foot lands 2 cm inside its place and the stance foot
  // slides 1 cm as the weight comes back; over 1.5 s, 4 mm (measured, CoM
  // 2 cm inside the sole's edge).
  double lower_s = 1.5;
  double unshift_s = 0.8;               // CoM back between the feet
  // The plan is refused unless the extended foot (its collision shapes)
  // passes the target's face by this.
  double min_penetration_m = 0.01;
  // In the air the kicking foot follows the hips this fraction of the way
  // towards the stance side (held where it stood, the leg would need more hip
  // and ankle roll than the Nao has; all the way, it would rub the stance leg).
  double airborne_follow = 0.6;
  // The torso leans back this much (about its own y axis, from the chamber
  // on): 0.35 rad lifts the thigh 17 degrees above horizontal at the hip's
  // limit; 0.45 leaves the stance leg no solution with the CoM over its sole.
  double lean_back_rad = 0.35;
  double com_margin_m = 0.005;  // CoM inside the stance sole by at least this
  // CoM goal: this far inside the stance sole's inner edge (at 2 cm the
  // stance foot slid 4 mm as the kicking foot came down; 3 cm, 2 mm).
  double com_inset_m = 0.03;
  double tick_s = 0.02;
  double max_step_deg = 10.0;
  // Per model dof (rad/s), overriding max_step_deg / tick_s (empty: uniform).
  Eigen::VectorXd speed_limit_rad_s;
};

struct KickPlan {
  StepStatus status = StepStatus::kOk;
  std::string message;
  robots::JointTrajectory trajectory;    // every dof at each tick
  std::vector<Eigen::Isometry3d> X_WB;   // predicted torso pose at each tick
  std::vector<Eigen::Vector3d> com_W;    // predicted CoM at each tick (the stance sole planted)
  double extend_start_s = 0.0, extend_end_s = 0.0;  // relative to the plan's start
  // The first sample of the leg's return (after the hold): an executor that
  // sees the blow land can resume from the return sample nearest to where
  // the robot is.
  size_t retract_start = 0;
  double min_support_margin_m = 0.0;
  Eigen::Vector3d attack_direction_W = Eigen::Vector3d::UnitX();
  Eigen::Vector3d sole_goal_W = Eigen::Vector3d::Zero();
  // How far the extended foot's collision shapes pass the target's face
  // along attack_direction_W (the plan's reach; negative: short).
  double reach_past_face_m = 0.0;
};

// The low kick (a scenario's `target: thigh`): `def` with the torso
// upright and the thigh lower, so that the foot meets the opponent's thigh
// at the top of its arc.
KickDef LowKick(KickDef def);

// Plans a kick at a target whose near face is at `face_W` (e.g. the front of
// the opponent's torso box, world), from torso pose X_WB and configuration q0.
KickPlan PlanKick(const robots::RobotModel& model, const Eigen::Isometry3d& X_WB,
                  const Eigen::VectorXd& q0, const Eigen::Vector3d& face_W, const KickDef& def);

}  // namespace naobox::planner
