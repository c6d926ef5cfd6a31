// The joint-servo layer: joint goals arrive at control ticks (poses, or
// trajectories sampled at ticks); setpoints move toward them no faster than
// each joint's speed limit (the lower of the report's 10 degrees per 20 ms
// and the URDF velocity, by default) and are interpolated per physics step.
// Pure logic: the arena turns MotorVelocity() into the velocity targets of
// the joints' drives (motors within the URDF effort, behind their gearboxes).
#pragma once

#include <numbers>
#include <vector>

#include <Eigen/Core>

#include "naobox/input/definition.h"
#include "naobox/robots/robot_model.h"
#include "naobox/robots/trajectory.h"

namespace naobox::arena {

struct ServoDef {
  double tick_s = 0.02;        // control period, s (the report's 20 ms)
  double max_step_deg = 10.0;  // largest setpoint change per tick, degrees
  // Also cap each joint at the URDF's own velocity limit where that is lower
  // (the Nao's shoulder and elbow roll: 7.19 rad/s, legs 4.16-6.40 rad/s).
  // false: the report's uniform limit on every joint.
  bool use_urdf_velocity_limits = true;
  // Tracking: motor velocity target = setpoint rate + (setpoint - q) / tau.
  double tracking_time_constant_s = 0.02;
  // Motor torque limit = effort_scale x the URDF effort.
  double effort_scale = 1.0;

  // The common speed limit, rad/s (10 deg / 20 ms = 8.727 rad/s).
  double LimitRadPerS() const { return max_step_deg * std::numbers::pi / 180.0 / tick_s; }

  // Each field's name in a scenario file and its range.
  static const std::vector<input::Field<ServoDef>>& Fields();
};

class Servo {
 public:
  Servo(const robots::RobotModel& model, const ServoDef& def, const Eigen::VectorXd& q0);

  // Hold `goal` (rad) on `dofs`, replacing any trajectory on them.
  void SetGoal(const std::vector<int>& dofs, const Eigen::VectorXd& goal);
  // Follow `trajectory` on its dofs from its start time.
  void SetTrajectory(robots::JointTrajectory trajectory);

  // At a control tick at time t_s: move the setpoints toward the goals by at
  // most the limit times one tick. Mimic joints follow their master.
  void Tick(double t_s);

  // Motor velocity target (rad/s) per dof at the end of the physics step
  // that ends at t_end_s, for measured positions q; clamped to the limit.
  Eigen::VectorXd MotorVelocity(double t_end_s, const Eigen::VectorXd& q) const;

  // The setpoint at time t_s (between the last tick and the next).
  Eigen::VectorXd Setpoint(double t_s) const;

  // Per-dof speed limit, rad/s.
  const Eigen::VectorXd& limit_rad_s() const { return limit_; }
  // Per-dof motor torque limit (N m): effort_scale x the URDF effort.
  const Eigen::VectorXd& torque_limit_n_m() const { return torque_limit_; }
  // True while a trajectory has samples left at time t_s.
  bool TrajectoryActive(double t_s) const;
  // True while `dof` follows a trajectory that has samples left at t_s.
  bool DofOnTrajectory(int dof, double t_s) const;
  // The goals the setpoints move toward (rad): held goals, and for
  // trajectory-driven dofs the sample of the last tick.
  const Eigen::VectorXd& goal() const { return goal_; }

 private:
  const robots::RobotModel* model_;
  ServoDef def_;
  Eigen::VectorXd limit_;
  Eigen::VectorXd torque_limit_;
  Eigen::VectorXd goal_;
  Eigen::VectorXd previous_;  // setpoint at the last tick
  Eigen::VectorXd next_;      // setpoint at the next tick
  double t_tick_ = 0.0;
  std::vector<robots::JointTrajectory> trajectories_;
  std::vector<int> trajectory_of_dof_;  // index into trajectories_, -1 for a held goal
};

}  // namespace naobox::arena
