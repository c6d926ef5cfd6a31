#include "naobox/robots/kinematics.h"

#include <algorithm>
#include <stdexcept>

namespace naobox::robots {
namespace {

size_t At(int i) { return static_cast<size_t>(i); }

// The pose of `link` (not the root) from its parent's, and its joint's axis
// and origin: one code path for the whole-body and the partial update, so
// that both give the same bits.
void UpdateLinkPose(const RobotModel& model, const Eigen::VectorXd& q, int link, Kinematics* kin) {
  const Joint& j = model.joint(model.link(link).parent_joint);
  const Eigen::Isometry3d X_WJ = kin->X_WL[At(j.parent_link)] * j.X_PJ;
  if (j.type == JointType::kRevolute) {
    kin->X_WL[At(link)] = X_WJ * Eigen::AngleAxisd(q[j.dof], j.axis_J);
    kin->axis_W[At(j.dof)] = X_WJ.linear() * j.axis_J;
    kin->p_WJ[At(j.dof)] = X_WJ.translation();
  } else {
    kin->X_WL[At(link)] = X_WJ;
  }
}

}  // namespace

void ForwardKinematics(const RobotModel& model, const Eigen::Isometry3d& X_WB,
                       const Eigen::VectorXd& q, Kinematics* kin) {
  if (q.size() != model.num_dofs()) {
    throw std::invalid_argument("ForwardKinematics: q has " + std::to_string(q.size()) +
                                " entries, the model has " + std::to_string(model.num_dofs()) +
                                " dofs");
  }
  const auto links = model.links();
  kin->X_WL.resize(links.size());
  kin->axis_W.resize(At(model.num_dofs()));
  kin->p_WJ.resize(At(model.num_dofs()));
  kin->X_WL[0] = X_WB;
  for (size_t i = 1; i < links.size(); ++i) UpdateLinkPose(model, q, static_cast<int>(i), kin);
}

void ForwardKinematicsOfLinks(const RobotModel& model, const Eigen::VectorXd& q,
                              std::span<const int> links, Kinematics* kin) {
  for (int link : links) {
    if (link > 0) UpdateLinkPose(model, q, link, kin);
  }
}

Kinematics ForwardKinematics(const RobotModel& model, const Eigen::VectorXd& q) {
  Kinematics kin;
  ForwardKinematics(model, Eigen::Isometry3d::Identity(), q, &kin);
  return kin;
}

Eigen::Vector3d PointPosition(const Kinematics& kin, int link, const Eigen::Vector3d& p_L) {
  return kin.X_WL.at(At(link)) * p_L;
}

Eigen::Matrix3Xd PointJacobian(const RobotModel& model, const Kinematics& kin, int link,
                               const Eigen::Vector3d& p_L) {
  return FrameJacobian(model, kin, link, p_L).bottomRows<3>();
}

Eigen::Matrix<double, 6, Eigen::Dynamic> FrameJacobian(const RobotModel& model,
                                                       const Kinematics& kin, int link,
                                                       const Eigen::Vector3d& p_L) {
  Eigen::Matrix<double, 6, Eigen::Dynamic> J =
      Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, model.num_dofs());
  const Eigen::Vector3d p_W = PointPosition(kin, link, p_L);
  for (int l = link; l > 0; l = model.link(l).parent_link) {
    const Joint& j = model.joint(model.link(l).parent_joint);
    if (j.dof < 0) continue;
    const Eigen::Vector3d& a = kin.axis_W[At(j.dof)];
    J.block<3, 1>(0, j.dof) = a;
    J.block<3, 1>(3, j.dof) = a.cross(p_W - kin.p_WJ[At(j.dof)]);
  }
  return J;
}

Eigen::MatrixXd SelectColumns(const Eigen::MatrixXd& J, const std::vector<int>& dofs) {
  Eigen::MatrixXd out(J.rows(), static_cast<Eigen::Index>(dofs.size()));
  for (size_t c = 0; c < dofs.size(); ++c) out.col(static_cast<Eigen::Index>(c)) = J.col(dofs[c]);
  return out;
}

Eigen::Vector3d CenterOfMassOf(const RobotModel& model, const Kinematics& kin,
                               const std::vector<int>& links, double* mass_kg) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (int l : links) {
    const Link& link = model.link(l);
    sum += link.mass_kg * (kin.X_WL[At(l)] * link.p_LCom);
    mass += link.mass_kg;
  }
  if (mass_kg) *mass_kg = mass;
  return mass > 0.0 ? Eigen::Vector3d(sum / mass) : Eigen::Vector3d::Zero();
}

Eigen::Vector3d CenterOfMass(const RobotModel& model, const Kinematics& kin) {
  std::vector<int> all(model.links().size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return CenterOfMassOf(model, kin, all);
}

Eigen::Matrix3Xd CenterOfMassJacobian(const RobotModel& model, const Kinematics& kin) {
  Eigen::Matrix3Xd J = Eigen::Matrix3Xd::Zero(3, model.num_dofs());
  const int n = static_cast<int>(model.links().size());
  for (int l = 0; l < n; ++l) {
    const Link& link = model.link(l);
    if (link.mass_kg <= 0.0) continue;
    J += link.mass_kg * PointJacobian(model, kin, l, link.p_LCom);
  }
  return J / model.total_mass_kg();
}

Eigen::Vector3d PointVelocity(const RobotModel& model, const Kinematics& kin, int link,
                              const Eigen::Vector3d& p_L, const Eigen::Vector3d& v_WB,
                              const Eigen::Vector3d& w_WB, const Eigen::VectorXd& qdot) {
  const Eigen::Vector3d p_W = PointPosition(kin, link, p_L);
  Eigen::Vector3d v = v_WB + w_WB.cross(p_W - kin.X_WL[0].translation());
  for (int l = link; l > 0; l = model.link(l).parent_link) {
    const Joint& j = model.joint(model.link(l).parent_joint);
    if (j.dof < 0) continue;
    v += kin.axis_W[At(j.dof)].cross(p_W - kin.p_WJ[At(j.dof)]) * qdot[j.dof];
  }
  return v;
}

Eigen::Vector3d LinearMomentum(const RobotModel& model, const Kinematics& kin,
                               const std::vector<int>& links, const Eigen::Vector3d& v_WB,
                               const Eigen::Vector3d& w_WB, const Eigen::VectorXd& qdot) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int l : links) {
    const Link& link = model.link(l);
    if (link.mass_kg <= 0.0) continue;
    p += link.mass_kg * PointVelocity(model, kin, l, link.p_LCom, v_WB, w_WB, qdot);
  }
  return p;
}

void ApplyMimic(const RobotModel& model, Eigen::VectorXd* q) {
  for (int d = 0; d < model.num_dofs(); ++d) {
    const Joint& j = model.dof_joint(d);
    if (j.mimic_dof >= 0) (*q)[d] = j.mimic_multiplier * (*q)[j.mimic_dof] + j.mimic_offset_rad;
  }
}

Eigen::VectorXd ClampToLimits(const RobotModel& model, const Eigen::VectorXd& q) {
  Eigen::VectorXd out = q;
  for (int d = 0; d < model.num_dofs(); ++d) {
    const Joint& j = model.dof_joint(d);
    out[d] = std::clamp(out[d], j.lower_rad, j.upper_rad);
  }
  return out;
}

Eigen::VectorXd JointSpeedLimits(const RobotModel& model, double uniform_rad_s,
                                 bool use_urdf_velocity) {
  Eigen::VectorXd limit = Eigen::VectorXd::Constant(model.num_dofs(), uniform_rad_s);
  if (use_urdf_velocity) {
    for (int d = 0; d < model.num_dofs(); ++d) {
      limit[d] = std::min(limit[d], model.dof_joint(d).velocity_rad_s);
    }
  }
  return limit;
}

}  // namespace naobox::robots
