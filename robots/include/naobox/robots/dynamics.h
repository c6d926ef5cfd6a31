// Rigid-body dynamics of one limb with its base held fixed: the joint torques
// a motion needs (recursive Newton-Euler, in world axes), for timing laws that
// must respect the drives' torque limits.
#pragma once

#include <Eigen/Core>

#include "naobox/robots/kinematics.h"
#include "naobox/robots/robot_model.h"

namespace naobox::robots {

inline const Eigen::Vector3d kGravity_W{0.0, 0.0, -9.81};  // m/s^2, world z up

// Torques (N m, one per limb.dofs entry, in that order) that the limb's
// joints apply for joint velocities qd and accelerations qdd (rad/s, rad/s^2,
// per limb dof) at the configuration `kin` was computed for. The limb's base
// link (the parent of its first link) is held still; every other dof of the
// model is still. The links' masses and inertias, gravity and each drive's
// armature (rotor inertia through its gearbox, Joint::armature_kg_m2) count;
// joint friction and damping do not. So tau = M(q) qdd + C(q, qd) qd + g(q):
// with qd = qdd = 0 it is the torque that holds the limb against gravity.
Eigen::VectorXd LimbInverseDynamics(const RobotModel& model, const Kinematics& kin, const Limb& limb,
                                    const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    const Eigen::Vector3d& gravity_W = kGravity_W);

}  // namespace naobox::robots
