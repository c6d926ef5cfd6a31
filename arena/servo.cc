#include "naobox/arena/servo.h"

#include <algorithm>
#include <cmath>

#include "naobox/robots/kinematics.h"

namespace naobox::arena {

const std::vector<input::Field<ServoDef>>& ServoDef::Fields() {
  static const std::vector<input::Field<ServoDef>> fields = {
      {"tick_s", &ServoDef::tick_s, {0.001, 0.1, false, "s"}},
      {"max_step_deg", &ServoDef::max_step_deg, {0.0, 90.0, true, "deg"}},
      {"use_urdf_velocity_limits", &ServoDef::use_urdf_velocity_limits, {}},
      {"tracking_time_constant_s", &ServoDef::tracking_time_constant_s, {0.001, 1.0, false, "s"}},
      {"effort_scale", &ServoDef::effort_scale, {0.0, 10.0, false, ""}},
  };
  return fields;
}

Servo::Servo(const robots::RobotModel& model, const ServoDef& def, const Eigen::VectorXd& q0)
    : model_(&model),
      def_(def),
      limit_(robots::JointSpeedLimits(model, def.LimitRadPerS(), def.use_urdf_velocity_limits)),
      torque_limit_(model.num_dofs()),
      goal_(q0),
      previous_(q0),
      next_(q0),
      trajectory_of_dof_(static_cast<size_t>(model.num_dofs()), -1) {
  for (int d = 0; d < model.num_dofs(); ++d) torque_limit_[d] = def.effort_scale * model.dof_joint(d).effort_n_m;
}

void Servo::SetGoal(const std::vector<int>& dofs, const Eigen::VectorXd& goal) {
  for (size_t i = 0; i < dofs.size(); ++i) {
    goal_[dofs[i]] = goal[static_cast<Eigen::Index>(i)];
    trajectory_of_dof_[static_cast<size_t>(dofs[i])] = -1;
  }
}

void Servo::SetTrajectory(robots::JointTrajectory trajectory) {
  const int index = static_cast<int>(trajectories_.size());
  for (int d : trajectory.dofs) trajectory_of_dof_[static_cast<size_t>(d)] = index;
  trajectories_.push_back(std::move(trajectory));
}

bool Servo::TrajectoryActive(double t_s) const {
  for (size_t i = 0; i < trajectories_.size(); ++i) {
    const robots::JointTrajectory& tr = trajectories_[i];
    bool drives = false;
    for (int d : tr.dofs) drives = drives || trajectory_of_dof_[static_cast<size_t>(d)] == static_cast<int>(i);
    if (drives && t_s <= tr.t_start_s + tr.duration_s() + 1e-9) return true;
  }
  return false;
}

bool Servo::DofOnTrajectory(int dof, double t_s) const {
  const int index = trajectory_of_dof_[static_cast<size_t>(dof)];
  if (index < 0) return false;
  const robots::JointTrajectory& tr = trajectories_[static_cast<size_t>(index)];
  return t_s <= tr.t_start_s + tr.duration_s() + 1e-9;
}

void Servo::Tick(double t_s) {
  // Goals of trajectory-driven dofs: the sample of this tick once started.
  for (int d = 0; d < model_->num_dofs(); ++d) {
    const int index = trajectory_of_dof_[static_cast<size_t>(d)];
    if (index < 0) continue;
    const robots::JointTrajectory& tr = trajectories_[static_cast<size_t>(index)];
    const double k = std::round((t_s - tr.t_start_s) / tr.tick_s);
    if (k < 0 || tr.samples.empty()) continue;
    const size_t sample = std::min(static_cast<size_t>(k), tr.samples.size() - 1);
    const auto column = std::find(tr.dofs.begin(), tr.dofs.end(), d) - tr.dofs.begin();
    goal_[d] = tr.samples[sample][column];
  }
  Eigen::VectorXd goal = goal_;
  for (int d = 0; d < model_->num_dofs(); ++d) {
    const robots::Joint& j = model_->dof_joint(d);
    if (j.mimic_dof >= 0) goal[d] = j.mimic_multiplier * goal[j.mimic_dof] + j.mimic_offset_rad;
    goal[d] = std::clamp(goal[d], j.lower_rad, j.upper_rad);
  }
  previous_ = next_;
  for (int d = 0; d < model_->num_dofs(); ++d) {
    const double max_step = limit_[d] * def_.tick_s;
    next_[d] = previous_[d] + std::clamp(goal[d] - previous_[d], -max_step, max_step);
  }
  t_tick_ = t_s;
}

Eigen::VectorXd Servo::Setpoint(double t_s) const {
  const double alpha = std::clamp((t_s - t_tick_) / def_.tick_s, 0.0, 1.0);
  return previous_ + alpha * (next_ - previous_);
}

Eigen::VectorXd Servo::MotorVelocity(double t_end_s, const Eigen::VectorXd& q) const {
  const Eigen::VectorXd rate = (next_ - previous_) / def_.tick_s;
  const Eigen::VectorXd error = Setpoint(t_end_s) - q;
  Eigen::VectorXd v = rate + error / def_.tracking_time_constant_s;
  // Past the tick's end the setpoint stops: no feed-forward beyond it.
  if (t_end_s > t_tick_ + def_.tick_s + 1e-12) v = error / def_.tracking_time_constant_s;
  for (int d = 0; d < v.size(); ++d) v[d] = std::clamp(v[d], -limit_[d], limit_[d]);
  return v;
}

}  // namespace naobox::arena
