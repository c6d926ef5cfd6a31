#include "naobox/planner/ik.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/SVD>

namespace naobox::planner {

Eigen::Vector3d StrikingPoint(const robots::RobotModel& model, const robots::Kinematics& kin,
                              robots::LimbId limb) {
  return kin.X_WL[static_cast<size_t>(model.limb(limb).tip_link)].translation();
}

Eigen::MatrixXd StrikingPointJacobian(const robots::RobotModel& model,
                                      const robots::Kinematics& kin, robots::LimbId limb) {
  const robots::Limb& l = model.limb(limb);
  return robots::SelectColumns(robots::PointJacobian(model, kin, l.tip_link, Eigen::Vector3d::Zero()),
                               l.dofs);
}

IkStepResult IkStep(const robots::RobotModel& model, const robots::Kinematics& kin,
                    robots::LimbId limb, const Eigen::VectorXd& q, const Eigen::Vector3d& dp_W,
                    const IkOptions& options) {
  const robots::Limb& l = model.limb(limb);
  const Eigen::MatrixXd J = StrikingPointJacobian(model, kin, limb);
  Eigen::VectorXd dq;
  if (options.method == IkMethod::kPseudoInverseSvd) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd& s = svd.singularValues();
    // J+ = V S+ U^T, dropping the singular directions.
    Eigen::VectorXd s_inv = Eigen::VectorXd::Zero(s.size());
    for (Eigen::Index i = 0; i < s.size(); ++i) {
      if (s[i] > options.singular_value_floor_m) s_inv[i] = 1.0 / s[i];
    }
    dq = svd.matrixV() * s_inv.asDiagonal() * (svd.matrixU().transpose() * dp_W);
  } else {
    const double lambda2 = options.damping_m * options.damping_m;
    const Eigen::Matrix3d A = J * J.transpose() + lambda2 * Eigen::Matrix3d::Identity();
    dq = J.transpose() * A.ldlt().solve(dp_W);
  }
  IkStepResult out;
  out.q = q;
  for (size_t i = 0; i < l.dofs.size(); ++i) {
    const int dof = l.dofs[i];
    const robots::Joint& joint = model.dof_joint(dof);
    const double next = q[dof] + dq[static_cast<Eigen::Index>(i)];
    if (next < joint.lower_rad || next > joint.upper_rad) {
      ++out.skipped_joints;
      if (options.skip_joints_past_limits) continue;
      out.q[dof] = std::clamp(next, joint.lower_rad, joint.upper_rad);
      continue;
    }
    out.q[dof] = next;
  }
  robots::ApplyMimic(model, &out.q);
  return out;
}

double LimbLengthBound(const robots::RobotModel& model, robots::LimbId limb) {
  const robots::Limb& l = model.limb(limb);
  // Walk up from the tip to the first joint's child, summing joint offsets.
  const int first_joint = model.dof_joint(l.dofs.front()).child_link;
  double reach = 0.0;
  for (int link = l.tip_link; link != first_joint && link > 0;) {
    const robots::Link& lk = model.link(link);
    reach += model.joint(lk.parent_joint).X_PJ.translation().norm();
    link = lk.parent_link;
  }
  return reach;
}

std::string_view IkStatusName(IkStatus status) {
  switch (status) {
    case IkStatus::kConverged: return "converged";
    case IkStatus::kUnreachable: return "unreachable";
    case IkStatus::kStuck: return "stuck";
    case IkStatus::kIterationCap: return "iteration_cap";
  }
  return "?";
}

IkResult SolveIk(const robots::RobotModel& model, const Eigen::Isometry3d& X_WB,
                 const Eigen::VectorXd& q_start, robots::LimbId limb,
                 const Eigen::Vector3d& p_W_goal, const IkSolveDef& def) {
  IkResult out;
  out.q = q_start;
  robots::Kinematics kin;
  robots::ForwardKinematics(model, X_WB, out.q, &kin);
  const robots::Limb& l = model.limb(limb);
  const Eigen::Vector3d p_WS = kin.p_WJ[static_cast<size_t>(l.dofs.front())];  // limb root
  Eigen::Vector3d p = StrikingPoint(model, kin, limb);
  out.residual_m = (p_W_goal - p).norm();
  const double reach = LimbLengthBound(model, limb);
  if ((p_W_goal - p_WS).norm() > reach) {
    out.status = IkStatus::kUnreachable;
    std::ostringstream os;
    os << "goal is " << (p_W_goal - p_WS).norm() << " m from the limb's first joint, beyond its reach of "
       << reach << " m";
    out.message = os.str();
    return out;
  }
  int stalled = 0;
  while (out.residual_m > def.tolerance_m) {
    if (out.iterations >= def.max_iterations) {
      out.status = IkStatus::kIterationCap;
      out.message = "iteration cap reached";
      return out;
    }
    const Eigen::Vector3d diff = p_W_goal - p;
    const double step = std::min(def.step_m, out.residual_m);
    out.q = IkStep(model, kin, limb, out.q, diff / out.residual_m * step, def.options).q;
    robots::ForwardKinematics(model, X_WB, out.q, &kin);
    const Eigen::Vector3d p_next = StrikingPoint(model, kin, limb);
    stalled = (p_next - p).norm() < kStuckFraction * step ? stalled + 1 : 0;
    p = p_next;
    out.residual_m = (p_W_goal - p).norm();
    ++out.iterations;
    if (stalled >= kStuckIterations) {
      out.status = IkStatus::kStuck;
      out.message = "the striking point stopped moving (joint limits or a singularity)";
      return out;
    }
  }
  out.status = IkStatus::kConverged;
  return out;
}

}  // namespace naobox::planner
