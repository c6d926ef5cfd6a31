// Kinematics over a RobotModel, Pinocchio style: free functions that take the
// model first and write into an explicit state object.
//
// Configuration q: one angle per dof (RobotModel::num_dofs(), rad). The base
// (root link) pose X_WB is given separately; Jacobians are with respect to q
// with the base held fixed, which is what the planner needs (the stance foot
// or the torso is the fixed reference).
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naobox/robots/robot_model.h"

namespace naobox::robots {

// Per-link world poses for one configuration.
struct Kinematics {
  std::vector<Eigen::Isometry3d> X_WL;  // pose of each link frame L in world W
  // For each dof: the joint axis and a point on it, in world.
  std::vector<Eigen::Vector3d> axis_W;
  std::vector<Eigen::Vector3d> p_WJ;
};

// Fills kin for configuration q (size num_dofs) with the root at X_WB.
void ForwardKinematics(const RobotModel& model, const Eigen::Isometry3d& X_WB,
                       const Eigen::VectorXd& q, Kinematics* kin);

// Recomputes only `links` (and their joints' axes and origins) for q, each
// from its parent's pose, which must already be valid: list parents first
// (e.g. a Limb::links, which is in depth-first order). Gives the same values
// as ForwardKinematics when only these links' joints changed; the root (0) is
// skipped. For planners that move one limb many times.
void ForwardKinematicsOfLinks(const RobotModel& model, const Eigen::VectorXd& q,
                              std::span<const int> links, Kinematics* kin);

// Convenience: a Kinematics for q with the root at the world origin.
Kinematics ForwardKinematics(const RobotModel& model, const Eigen::VectorXd& q);

// World position of point p_L (in link's frame).
Eigen::Vector3d PointPosition(const Kinematics& kin, int link, const Eigen::Vector3d& p_L);

// 3 x num_dofs Jacobian dp_W/dq of point p_L fixed on `link`. Columns of dofs
// that do not move the link are zero.
Eigen::Matrix3Xd PointJacobian(const RobotModel& model, const Kinematics& kin, int link,
                               const Eigen::Vector3d& p_L);

// 6 x num_dofs Jacobian of the link frame: rows 0-2 angular velocity, rows 3-5
// velocity of the point p_L, both in world.
Eigen::Matrix<double, 6, Eigen::Dynamic> FrameJacobian(const RobotModel& model,
                                                       const Kinematics& kin, int link,
                                                       const Eigen::Vector3d& p_L);

// Keeps only the columns of `dofs` (e.g. a limb chain), in that order.
Eigen::MatrixXd SelectColumns(const Eigen::MatrixXd& J, const std::vector<int>& dofs);

// Whole-body centre of mass in world and its 3 x num_dofs Jacobian.
Eigen::Vector3d CenterOfMass(const RobotModel& model, const Kinematics& kin);
Eigen::Matrix3Xd CenterOfMassJacobian(const RobotModel& model, const Kinematics& kin);

// Centre of mass of a set of links (e.g. a limb) and their total mass.
Eigen::Vector3d CenterOfMassOf(const RobotModel& model, const Kinematics& kin,
                               const std::vector<int>& links, double* mass_kg = nullptr);

// Σ m v of `links` (kg m/s, world) for base twist (v_WB at the root origin,
// w_WB) and joint velocities qdot: the momentum of a limb.
Eigen::Vector3d LinearMomentum(const RobotModel& model, const Kinematics& kin,
                               const std::vector<int>& links, const Eigen::Vector3d& v_WB,
                               const Eigen::Vector3d& w_WB, const Eigen::VectorXd& qdot);

// Velocity (world) of point p_L on link for the same base twist and qdot.
Eigen::Vector3d PointVelocity(const RobotModel& model, const Kinematics& kin, int link,
                              const Eigen::Vector3d& p_L, const Eigen::Vector3d& v_WB,
                              const Eigen::Vector3d& w_WB, const Eigen::VectorXd& qdot);

// Applies the model's <mimic> rules in place (q[mimic] = k q[master] + offset).
void ApplyMimic(const RobotModel& model, Eigen::VectorXd* q);

// Clamps every dof into its [lower, upper] range.
Eigen::VectorXd ClampToLimits(const RobotModel& model, const Eigen::VectorXd& q);

// Per-dof speed limits (rad/s): `uniform_rad_s` for every joint, or, with
// `use_urdf_velocity`, the lower of it and the joint's URDF velocity limit.
Eigen::VectorXd JointSpeedLimits(const RobotModel& model, double uniform_rad_s,
                                 bool use_urdf_velocity);

}  // namespace naobox::robots
