#include "naobox/robots/dynamics.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace naobox::robots {

Eigen::VectorXd LimbInverseDynamics(const RobotModel& model, const Kinematics& kin, const Limb& limb,
                                    const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    const Eigen::Vector3d& gravity_W) {
  const auto n = static_cast<Eigen::Index>(limb.dofs.size());
  if (qd.size() != n || qdd.size() != n) {
    throw std::invalid_argument("LimbInverseDynamics: " + limb.name + " has " + std::to_string(n) +
                                " dofs, got qd of " + std::to_string(qd.size()) + " and qdd of " +
                                std::to_string(qdd.size()));
  }
  const size_t num_links = model.links().size();
  // Per link: index into limb.dofs of its joint's dof (-1: fixed or not the
  // limb's), whether it is in the limb, and its motion: angular velocity and
  // acceleration, linear acceleration of its origin (world).
  std::vector<int> limb_dof_of_link(num_links, -1);
  std::vector<char> in_limb(num_links, 0);
  for (int link : limb.links) in_limb[static_cast<size_t>(link)] = 1;
  for (Eigen::Index k = 0; k < n; ++k) {
    const int dof = limb.dofs[static_cast<size_t>(k)];
    for (int link : limb.links) {
      const Link& l = model.link(link);
      if (l.parent_joint >= 0 && model.joint(l.parent_joint).dof == dof) {
        limb_dof_of_link[static_cast<size_t>(link)] = static_cast<int>(k);
      }
    }
  }
  std::vector<Eigen::Vector3d> w(num_links, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> dw(num_links, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> a(num_links, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> f(num_links, Eigen::Vector3d::Zero());  // force on the link from its parent
  std::vector<Eigen::Vector3d> m(num_links, Eigen::Vector3d::Zero());  // moment about its origin, ditto

  // Forward: velocities and accelerations, parents first (a revolute child's
  // origin lies on its joint axis, so the joint's own rate does not move it).
  for (int link : limb.links) {
    const size_t L = static_cast<size_t>(link);
    const int parent = model.link(link).parent_link;
    if (parent >= 0 && in_limb[static_cast<size_t>(parent)]) {
      const size_t P = static_cast<size_t>(parent);
      const Eigen::Vector3d r = kin.X_WL[L].translation() - kin.X_WL[P].translation();
      w[L] = w[P];
      dw[L] = dw[P];
      a[L] = a[P] + dw[P].cross(r) + w[P].cross(w[P].cross(r));
    }
    if (const int k = limb_dof_of_link[L]; k >= 0) {
      const Eigen::Vector3d& z = kin.axis_W[static_cast<size_t>(limb.dofs[static_cast<size_t>(k)])];
      dw[L] += z * qdd[k] + w[L].cross(z * qd[k]);
      w[L] += z * qd[k];
    }
  }
  // Backward: each link's Newton-Euler balance about its origin, children
  // (visited first) passing theirs to the parent.
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(n);
  for (auto it = limb.links.rbegin(); it != limb.links.rend(); ++it) {
    const size_t L = static_cast<size_t>(*it);
    const Link& l = model.link(*it);
    const Eigen::Matrix3d& R = kin.X_WL[L].linear();
    const Eigen::Vector3d r_c = R * l.p_LCom;
    const Eigen::Matrix3d I_W = R * l.I_Com_L * R.transpose();
    const Eigen::Vector3d a_c = a[L] + dw[L].cross(r_c) + w[L].cross(w[L].cross(r_c));
    const Eigen::Vector3d f_inertial = l.mass_kg * (a_c - gravity_W);
    f[L] += f_inertial;
    m[L] += I_W * dw[L] + w[L].cross(I_W * w[L]) + r_c.cross(f_inertial);
    if (const int k = limb_dof_of_link[L]; k >= 0) {
      const int dof = limb.dofs[static_cast<size_t>(k)];
      tau[k] = kin.axis_W[static_cast<size_t>(dof)].dot(m[L]) +
               model.joint(l.parent_joint).armature_kg_m2() * qdd[k];
    }
    const int parent = l.parent_link;
    if (parent >= 0 && in_limb[static_cast<size_t>(parent)]) {
      const size_t P = static_cast<size_t>(parent);
      f[P] += f[L];
      m[P] += m[L] + (kin.X_WL[L].translation() - kin.X_WL[P].translation()).cross(f[L]);
    }
  }
  return tau;
}

}  // namespace naobox::robots
