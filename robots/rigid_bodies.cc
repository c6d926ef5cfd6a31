#include "naobox/robots/rigid_bodies.h"

#include <Eigen/Eigenvalues>

namespace naobox::robots {

RigidBodies MergeFixedLinks(const RobotModel& model) {
  RigidBodies out;
  const int n = static_cast<int>(model.links().size());
  out.body_of_link.assign(static_cast<size_t>(n), -1);
  out.X_BL.assign(static_cast<size_t>(n), Eigen::Isometry3d::Identity());
  for (int l = 0; l < n; ++l) {
    const Link& link = model.link(l);
    const bool starts_body =
        link.parent_joint < 0 || model.joint(link.parent_joint).type == JointType::kRevolute;
    if (starts_body) {
      RigidBody body;
      body.link = l;
      body.parent_body = link.parent_link < 0 ? -1 : out.body_of_link[static_cast<size_t>(link.parent_link)];
      out.body_of_link[static_cast<size_t>(l)] = static_cast<int>(out.bodies.size());
      out.bodies.push_back(body);
    } else {
      // Fixed joint: same body as the parent; links are in depth-first order.
      const int parent = link.parent_link;
      out.body_of_link[static_cast<size_t>(l)] = out.body_of_link[static_cast<size_t>(parent)];
      out.X_BL[static_cast<size_t>(l)] = out.X_BL[static_cast<size_t>(parent)] * model.joint(link.parent_joint).X_PJ;
    }
    out.bodies[static_cast<size_t>(out.body_of_link[static_cast<size_t>(l)])].links.push_back(l);
  }

  for (RigidBody& body : out.bodies) {
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    for (int l : body.links) {
      const Link& link = model.link(l);
      body.mass_kg += link.mass_kg;
      weighted += link.mass_kg * (out.X_BL[static_cast<size_t>(l)] * link.p_LCom);
    }
    const Eigen::Vector3d com = body.mass_kg > 0 ? Eigen::Vector3d(weighted / body.mass_kg)
                                                 : Eigen::Vector3d::Zero();
    // Parallel-axis theorem: I_com = sum R I_i R^T + m_i (|d|^2 E - d d^T).
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    for (int l : body.links) {
      const Link& link = model.link(l);
      if (link.mass_kg <= 0.0) continue;
      const Eigen::Isometry3d& X = out.X_BL[static_cast<size_t>(l)];
      const Eigen::Vector3d d = X * link.p_LCom - com;
      inertia += X.linear() * link.I_Com_L * X.linear().transpose() +
                 link.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
    Eigen::Matrix3d axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);  // keep a rotation
    body.X_LI = Eigen::Isometry3d::Identity();
    body.X_LI.translation() = com;
    body.X_LI.linear() = axes;
    body.principal_moments = eig.eigenvalues();
  }
  return out;
}

}  // namespace naobox::robots
