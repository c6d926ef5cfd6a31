#include "naobox/robots/summary.h"

#include <algorithm>
#include <cmath>

namespace naobox::robots {

Aabb ShapeBounds(const Shape& shape, const Eigen::Isometry3d& X_WS) {
  Aabb box;
  const Eigen::Matrix3d& R = X_WS.linear();
  const Eigen::Vector3d c = X_WS.translation();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  switch (shape.type) {
    case ShapeType::kBox:
      // Half extent of a rotated box along each world axis: |R| * half size.
      half = R.cwiseAbs() * (0.5 * shape.box_size_m);
      break;
    case ShapeType::kSphere:
      half = Eigen::Vector3d::Constant(shape.radius_m);
      break;
    case ShapeType::kCylinder: {
      // Disc of radius r with axis a: extent along world axis i is r*sqrt(1 - a_i^2).
      const Eigen::Vector3d a = R.col(2);
      for (int i = 0; i < 3; ++i) {
        half[i] = 0.5 * shape.length_m * std::abs(a[i]) +
                  shape.radius_m * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
      }
      break;
    }
  }
  box.Extend(c - half);
  box.Extend(c + half);
  return box;
}

Aabb CollisionBounds(const RobotModel& model, const Kinematics& kin) {
  Aabb all;
  for (size_t l = 0; l < model.links().size(); ++l) {
    for (const Shape& s : model.links()[l].collisions) {
      const Aabb b = ShapeBounds(s, kin.X_WL[l] * s.X_LS);
      all.Extend(b.min);
      all.Extend(b.max);
    }
  }
  return all;
}

double StandingHeight(const RobotModel& model) {
  const Kinematics kin = ForwardKinematics(model, Eigen::VectorXd::Zero(model.num_dofs()));
  const double sole_z = std::min(kin.X_WL[static_cast<size_t>(model.limb(LimbId::kLLeg).tip_link)].translation().z(),
                                 kin.X_WL[static_cast<size_t>(model.limb(LimbId::kRLeg).tip_link)].translation().z());
  return CollisionBounds(model, kin).max.z() - sole_z;
}

double LimbReach(const RobotModel& model, LimbId limb_id) {
  const Limb& limb = model.limb(limb_id);
  const Kinematics kin = ForwardKinematics(model, Eigen::VectorXd::Zero(model.num_dofs()));
  const Eigen::Vector3d first = kin.p_WJ[static_cast<size_t>(limb.dofs.front())];
  return (kin.X_WL[static_cast<size_t>(limb.tip_link)].translation() - first).norm();
}

}  // namespace naobox::robots
