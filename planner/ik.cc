#include "naobox/planner/ik.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/SVD>

#include "ik_step.h"

namespace naobox::planner {

Eigen::Vector3d StrikingPoint(const robots::RobotModel& model, const robots::Kinematics& kin,
                              robots::LimbId limb) {
  return kin.X_WL[static_cast<size_t>(model.limb(limb).tip_link)].translation();
}

namespace {

// The most dofs a limb chain has (the legs' 6; arms 5, head 2): the
// Jacobian's columns live on the stack.
constexpr int kMaxLimbDofs = 6;
using LimbJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxLimbDofs>;

// The striking point's Jacobian over the limb's dofs, column by column as
// robots::FrameJacobian computes it (the same bits), without the whole-body
// matrix and its column selection.
void FillStrikingPointJacobian(const robots::RobotModel& model, const robots::Kinematics& kin,
                               const robots::Limb& l, LimbJacobian* J) {
  const auto n = static_cast<Eigen::Index>(l.dofs.size());
  J->setZero(3, n);
  const Eigen::Vector3d p_W = kin.X_WL[static_cast<size_t>(l.tip_link)] * Eigen::Vector3d::Zero();
  for (int link = l.tip_link; link > 0; link = model.link(link).parent_link) {
    const robots::Joint& j = model.joint(model.link(link).parent_joint);
    if (j.dof < 0) continue;
    for (Eigen::Index c = 0; c < n; ++c) {
      if (l.dofs[static_cast<size_t>(c)] != j.dof) continue;
      const Eigen::Vector3d& a = kin.axis_W[static_cast<size_t>(j.dof)];
      J->col(c) = a.cross(p_W - kin.p_WJ[static_cast<size_t>(j.dof)]);
    }
  }
}

// J+ dp from the SVD, singular values at or below `floor` dropped. Eigen's
// JacobiSVD on the stack-sized matrix takes the dynamic-size code path
// without its heap: the same bits as on a MatrixXd (checked on 2e6 random
// and near-singular Jacobians), at 0.6 of the time. (A QR of J^T solves the
// full-rank case in a fifth of the time but differs by ~1e-15 relative; the
// physics grows that into 5 % of a Table I strike's momentum.)
template <typename Matrix>
Eigen::Matrix<double, Eigen::Dynamic, 1, 0, Matrix::MaxColsAtCompileTime, 1> SvdPseudoInverseStep(
    const Matrix& J, const Eigen::Vector3d& dp, double floor) {
  Eigen::JacobiSVD<Matrix> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& s = svd.singularValues();
  // J+ = V S+ U^T, dropping the singular directions.
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1> s_inv = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>::Zero(s.size());
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    if (s[i] > floor) s_inv[i] = 1.0 / s[i];
  }
  if (s.size() < svd.matrixU().cols()) {
    // Fewer columns than rows (the head's 2 dofs): the thin U of a 3-row
    // matrix is stored in a fixed 3x3, only its first s.size() columns
    // computed. The product over all three read past V and S+ into memory
    // never written (valgrind), so such a step depended on what the stack
    // held; it takes the computed columns only.
    return svd.matrixV() * s_inv.asDiagonal() * (svd.matrixU().leftCols(s.size()).transpose() * dp);
  }
  return svd.matrixV() * s_inv.asDiagonal() * (svd.matrixU().transpose() * dp);
}

// dq = J^T (J J^T + lambda^2 I)^-1 dp, on dynamic-size matrices as before
// the fixed-size pseudo-inverse: the boxers' blocks and the swing's and
// RRT-Connect's goal postures take these steps, and keep their bits.
Eigen::VectorXd DampedLeastSquaresStep(const Eigen::MatrixXd& J, const Eigen::Vector3d& dp, double damping_m) {
  const double lambda2 = damping_m * damping_m;
  const Eigen::Matrix3d A = J * J.transpose() + lambda2 * Eigen::Matrix3d::Identity();
  return J.transpose() * A.ldlt().solve(dp);
}

}  // namespace

Eigen::MatrixXd StrikingPointJacobian(const robots::RobotModel& model,
                                      const robots::Kinematics& kin, robots::LimbId limb) {
  LimbJacobian J;
  FillStrikingPointJacobian(model, kin, model.limb(limb), &J);
  return J;
}

namespace internal {

int IkStepInPlace(const robots::RobotModel& model, const robots::Kinematics& kin, robots::LimbId limb,
                  const Eigen::Vector3d& dp_W, const IkOptions& options, Eigen::VectorXd* q) {
  const robots::Limb& l = model.limb(limb);
  Eigen::VectorXd dq;  // chains longer than kMaxLimbDofs
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLimbDofs, 1> dq_limb;
  const double* step = nullptr;
  if (l.dofs.size() > static_cast<size_t>(kMaxLimbDofs)) {
    const Eigen::MatrixXd J =
        robots::SelectColumns(robots::PointJacobian(model, kin, l.tip_link, Eigen::Vector3d::Zero()), l.dofs);
    dq = options.method == IkMethod::kPseudoInverseSvd
             ? Eigen::VectorXd(SvdPseudoInverseStep(J, dp_W, options.singular_value_floor_m))
             : DampedLeastSquaresStep(J, dp_W, options.damping_m);
    step = dq.data();
  } else {
    LimbJacobian J;
    FillStrikingPointJacobian(model, kin, l, &J);
    if (options.method == IkMethod::kPseudoInverseSvd) {
      dq_limb = SvdPseudoInverseStep(J, dp_W, options.singular_value_floor_m);
    } else {
      dq_limb = DampedLeastSquaresStep(J, dp_W, options.damping_m);
    }
    step = dq_limb.data();
  }
  int skipped = 0;
  for (size_t i = 0; i < l.dofs.size(); ++i) {
    const int dof = l.dofs[i];
    const robots::Joint& joint = model.dof_joint(dof);
    const double next = (*q)[dof] + step[i];
    if (next < joint.lower_rad || next > joint.upper_rad) {
      ++skipped;
      if (options.skip_joints_past_limits) continue;
      (*q)[dof] = std::clamp(next, joint.lower_rad, joint.upper_rad);
      continue;
    }
    (*q)[dof] = next;
  }
  robots::ApplyMimic(model, q);
  return skipped;
}

}  // namespace internal

IkStepResult IkStep(const robots::RobotModel& model, const robots::Kinematics& kin,
                    robots::LimbId limb, const Eigen::VectorXd& q, const Eigen::Vector3d& dp_W,
                    const IkOptions& options) {
  IkStepResult out;
  out.q = q;
  out.skipped_joints = internal::IkStepInPlace(model, kin, limb, dp_W, options, &out.q);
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
