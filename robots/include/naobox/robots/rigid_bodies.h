// The rigid bodies a physics engine sees: each link moved by a revolute joint
// (and the root), with every link below it through fixed joints merged in
// (fists, soles). Mass properties are combined exactly.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "naobox/robots/robot_model.h"

namespace naobox::robots {

struct RigidBody {
  int link = -1;                 // the body's own link (root or child of a revolute joint)
  int parent_body = -1;          // index into the body list; -1 for the root body
  std::vector<int> links;        // `link` and every link merged into it, in link order
  double mass_kg = 0.0;
  // Principal inertial frame I in the body's link frame L: origin at the
  // combined CoM, axes along the principal axes (right-handed).
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Zero();  // kg m^2, about X_LI's axes
};

struct RigidBodies {
  std::vector<RigidBody> bodies;  // parents before children; bodies[0] is the root
  // For every link: its body and the link frame in the body's link frame.
  std::vector<int> body_of_link;
  std::vector<Eigen::Isometry3d> X_BL;  // link L in body link frame B
};

RigidBodies MergeFixedLinks(const RobotModel& model);

}  // namespace naobox::robots
