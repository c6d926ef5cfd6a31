// Time-optimal timing of a joint-space path under each joint's speed and
// torque limits, by reachability analysis (TOPP-RA: H. Pham and Q.-C. Pham,
// "A New Approach to Time-Optimal Path Parameterization Based on
// Reachability Analysis", IEEE Trans. Robotics 34(3), 2018).
//
// The path is straight joint-space segments between waypoints, q(s) = a +
// s (b - a), s in [0, 1]. Along it the joint torques are affine in the path
// acceleration u = s'' and the squared path speed x = s'^2:
//   tau(s) = M(q) q' u + (C(q, q') q') x + g(q),   q' = b - a,
// (the limb's rigid-body dynamics with its base still, drives' armature in
// M), and each joint's speed limit bounds x. On a grid of s, TOPP-RA's
// backward pass computes the set of x from which the path's end can still be
// reached; the forward pass then takes the largest feasible u at each
// gridpoint. A straight segment has no curvature, but a corner between two
// has unbounded curvature: followed exactly, the path stops there
// (stop_at_corners); by default it turns each corner at the speed whose
// change of direction the drives can make in one servo tick. The last
// segment ends at rest, or (end_at_rest false, a strike passing through its
// target) at the fastest speed the limits allow there.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naobox/robots/robot_model.h"

namespace naobox::planner {

struct TimeOptimalDef {
  double tick_s = 0.02;  // the samples' period (the servo's control tick)
  // Per limb dof (the waypoints' entries): the speed limit (rad/s) and the
  // torque the drive has for the motion (N m).
  Eigen::VectorXd speed_limit_rad_s;
  Eigen::VectorXd torque_limit_n_m;
  int grid_per_segment = 100;  // gridpoints of s per segment, ends included: N + 1
  bool end_at_rest = false;
  // true: the path stops at each inner waypoint (exact: a corner has
  // unbounded curvature). false: it turns each corner at the speed whose
  // change of direction the drives can make in one tick (the servo's
  // setpoints are linear between ticks), cutting it by a fraction of a tick's
  // travel.
  bool stop_at_corners = false;
};

struct TimeOptimalTiming {
  bool ok = false;
  std::string message;  // why not, when !ok
  // Limb configurations at ticks from t = 0 (the first waypoint); the last
  // sample is the last waypoint, up to one tick after the previous one.
  std::vector<Eigen::VectorXd> samples;
  double duration_s = 0.0;           // the path's duration (<= (samples - 1) ticks)
  Eigen::VectorXd end_velocity_rad_s;  // joint velocities at the path's end
  // The largest |tau_j| / torque_limit_j over the grid (<= 1 when ok).
  double peak_torque_fraction = 0.0;
};

// Times `waypoints` (limb dofs, limb.dofs order) of `limb` of `model`, whose
// other dofs hold q_rest (full configuration) and whose root is at X_WB
// (gravity is world -z).
TimeOptimalTiming TimeOptimalSamples(const robots::RobotModel& model, const Eigen::Isometry3d& X_WB,
                                     const Eigen::VectorXd& q_rest, robots::LimbId limb,
                                     const std::vector<Eigen::VectorXd>& waypoints,
                                     const TimeOptimalDef& def);

// The torque each limb dof's drive has for the motion (N m): the motor's
// limit (torque_limit_n_m per model dof, or the URDF effort when empty) less
// the joint's Coulomb friction and its viscous damping at the speed limit.
Eigen::VectorXd AvailableTorque(const robots::RobotModel& model, robots::LimbId limb,
                                const Eigen::VectorXd& torque_limit_n_m,
                                const Eigen::VectorXd& speed_limit_rad_s);

}  // namespace naobox::planner
