// Getting up after a fall (the get_up action, robots.*.get_up): keyframed
// whole-body motions from the front and from the back, in the manner of the
// Nao's own get-up routines, played through the servo layer so that every
// joint stays within its speed limit; the physics does the rest (no forces
// but the motors', nothing placed). What each attempt came to is measured
// and recorded for the report.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naobox/arena/arena.h"
#include "naobox/robots/robot_model.h"
#include "naobox/robots/trajectory.h"

namespace naobox::scenarios {

enum class GetUpSide { kFront, kBack };
const char* GetUpSideName(GetUpSide side);  // "front", "back"

// Which side a fallen robot lies on, from its measured torso: face down
// (the torso's forward axis pointing at the floor) is the front.
GetUpSide LyingOn(const Eigen::Isometry3d& X_WB);

// One whole-body keyframe: every joint's goal (rad, by dof), reached by
// linear interpolation from the last keyframe over at least `min_s` and at
// least as long as the slowest joint's speed limit allows, then held
// `hold_s`. `on_feet`: from here on the robot stands on its soles alone, and
// the get-up balances it (GetUpRecord): open loop, a crouch's centre of
// mass is a knife's edge over the soles.
struct GetUpKeyframe {
  double min_s = 0.0;
  double hold_s = 0.0;
  Eigen::VectorXd q;
  bool on_feet = false;
};

// The keyframes of a get-up from `side` for `model` (Aldebaran joint
// names), clamped to the joint limits. The last is the guard pose.
std::vector<GetUpKeyframe> GetUpKeyframes(const robots::RobotModel& model, GetUpSide side);

// The motion from q_from through the keyframes, one sample per servo tick
// from t = 0. Between two samples no joint moves more than kSpeedShare of
// its limit (limit_rad_s x tick_s): the servo then follows it exactly.
// on_feet (if given) gets, per sample, whether its keyframe is on_feet.
robots::JointTrajectory GetUpTrajectory(const robots::RobotModel& model, const std::vector<GetUpKeyframe>& keys,
                                        const Eigen::VectorXd& q_from, double tick_s,
                                        const Eigen::VectorXd& limit_rad_s, std::vector<bool>* on_feet = nullptr);
inline constexpr double kGetUpSpeedShare = 0.9;

// Standing, as a get-up must end: the torso within kStandTilt_rad of
// vertical and at least kStandHeightShare of its height at the start of the
// run, both soles flat on the floor (their frames within kSoleHeight_m of
// it, tilted at most kSoleTilt_rad) and nothing but the feet touching it.
// The tilt and height are the referee's "up" (docs/referee.md), so that a
// get-up the report calls up is one the referee stops its count for.
inline constexpr double kStandTilt_rad = 30.0 * 3.14159265358979323846 / 180.0;
inline constexpr double kStandHeightShare = 0.8;
inline constexpr double kSoleHeight_m = 0.01;
inline constexpr double kSoleTilt_rad = 10.0 * 3.14159265358979323846 / 180.0;
bool Standing(const arena::Arena& arena, int r);

// Lying still enough to start a get-up by itself (robots.*.get_up): torso
// tilted past kDownTilt_rad, slower than kStill_m_s and kStill_rad_s.
inline constexpr double kDownTilt_rad = 45.0 * 3.14159265358979323846 / 180.0;
inline constexpr double kStill_m_s = 0.05;
inline constexpr double kStill_rad_s = 0.5;
bool DownAndStill(const arena::Arena& arena, int r);

// One get-up attempt, from its start to its verdict.
struct GetUpRecord {
  int robot = 0;
  std::string trigger;  // "action" (a get_up action) or "auto" (robots.*.get_up)
  int action_index = -1;  // the actions list's entry, when an action
  double at_s = 0.0;      // when it started
  GetUpSide side = GetUpSide::kBack;
  std::string side_from = "measured";  // or "given" (the action's side)
  // running, then up, failed, interrupted; not_down: asked of a robot that
  // stood (nothing commanded).
  std::string status = "running";
  std::string note;
  double motion_s = 0.0;      // the keyframed motion's length (after a roll: from at_s to the front get-up's end)
  double motion_end_s = 0.0;  // its last sample
  double judged_at_s = 0.0;   // motion end + kGetUpSettle_s
  std::optional<double> up_at_s;  // back on its feet: standing without a break from here to the verdict
  // At the verdict: the torso's tilt and height, the soles' frames.
  double final_tilt_deg = 0.0;
  double final_torso_height_m = 0.0;
  Eigen::Vector3d sole_W[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // left, right
  // The largest change of a commanded goal in one tick over the joint's
  // limit times the tick (the keyframes' and the balance's together): at
  // most 1, the goals are held to it.
  double max_commanded_step_ratio = 0.0;
  // The fastest joint over its limit, measured, from start to verdict.
  double max_joint_speed_ratio = 0.0;
  std::string max_joint_speed_ratio_joint;
  // The servo's setpoints (what the motors are sent), the fastest over its
  // joint's limit from start to verdict: within 1 (and a rounding).
  double max_setpoint_speed_ratio = 0.0;
  std::string max_setpoint_speed_ratio_joint;
  Eigen::VectorXd last_setpoint;
  double last_setpoint_s = 0.0;
  // What drives it: the keyframed motion (dofs in order, from motion_start_s)
  // and, on the feet, the balance: the ankles pitch the body back over the
  // soles by the centre of mass's lead on the soles' frames (PI).
  robots::JointTrajectory motion;
  std::vector<bool> on_feet;
  double motion_start_s = 0.0;
  Eigen::VectorXd last_goal;  // commanded at the last tick
  double com_integral_m_s = 0.0;
  double ankle_correction_rad = 0.0;
  long long balance_ticks = 0;  // ticks the balance corrected
  double rolled_at_s = -1.0;  // from the back: when, rolled over and still, the get-up from the front began (< 0: not yet)
};
// The verdict comes kGetUpSettle_s after the motion's last sample; up when
// standing (Standing) without a break for kGetUpHold_s by then, the
// referee's hold before "ready to box" (docs/referee.md).
inline constexpr double kGetUpSettle_s = 1.0;
inline constexpr double kGetUpHold_s = 0.5;

// Starts a get-up of robot r now (side: measured when not given), on every
// joint, from the next servo tick: the record, status "running" (or
// "not_down" with nothing commanded for a robot standing).
GetUpRecord StartGetUp(arena::Arena* arena, int r, std::optional<GetUpSide> side, const std::string& trigger,
                       int action_index);

// At each servo tick while it runs: the goals of this tick (keyframes plus
// balance), every joint, each within its speed limit of the last tick's.
// From the back the keyframes roll the robot onto its front; once they have
// ended and it lies still face down, the get-up from the front follows from
// there, in the same attempt (rolled_at_s, and the note, say when; the
// motion's end and the verdict move with it).
void TickGetUp(arena::Arena* arena, GetUpRecord* record);

// After each physics step: measures a running get-up and gives its verdict
// kGetUpSettle_s after the motion ends.
void UpdateGetUp(const arena::Arena& arena, GetUpRecord* record);

}  // namespace naobox::scenarios
