#include "naobox/planner/gait.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <Eigen/Dense>

#include "naobox/planner/timing.h"
#include "naobox/robots/kinematics.h"
#include "floor_motion.h"

namespace naobox::planner {

namespace {

// The cart-table model sampled every dt_s: x' = A x + B u, ZMP p = C x, for
// x = (position, velocity, acceleration) and u the jerk.
struct CartTableModel {
  Eigen::Matrix3d A;
  Eigen::Vector3d B;
  Eigen::RowVector3d C;
};
CartTableModel CartTable(double dt, double com_height_m) {
  constexpr double kGravity = 9.81;
  CartTableModel m;
  m.A << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  m.B = Eigen::Vector3d(dt * dt * dt / 6, dt * dt / 2, dt);
  m.C = Eigen::RowVector3d(1, 0, -com_height_m / kGravity);
  return m;
}

}  // namespace

PreviewGains ComputePreviewGains(double dt_s, double com_height_m, double preview_s, double Q, double R) {
  if (!(dt_s > 0.0 && com_height_m > 0.0 && preview_s >= dt_s)) {
    throw std::invalid_argument("ComputePreviewGains: dt, CoM height and preview must be > 0");
  }
  const auto [A, B, C] = CartTable(dt_s, com_height_m);
  // The system augmented with the ZMP error's sum (integral action).
  Eigen::Matrix4d At = Eigen::Matrix4d::Zero();
  At(0, 0) = 1;
  At.block<1, 3>(0, 1) = C * A;
  At.block<3, 3>(1, 1) = A;
  Eigen::Vector4d Bt;
  Bt << C.dot(B), B;
  Eigen::Matrix4d Qt = Eigen::Matrix4d::Zero();
  Qt(0, 0) = Q;
  // The discrete algebraic Riccati equation, by fixed-point iteration: it
  // converges in a few hundred steps for these well-conditioned systems.
  Eigen::Matrix4d P = Qt;
  for (int it = 0; it < 10000; ++it) {
    const double s = R + Bt.dot(P * Bt);
    const Eigen::Matrix4d next =
        At.transpose() * P * At - (At.transpose() * P * Bt) * (Bt.transpose() * P * At) / s + Qt;
    const double change = (next - P).cwiseAbs().maxCoeff();
    P = next;
    if (change < 1e-12 * std::max(1.0, P.cwiseAbs().maxCoeff())) break;
  }
  const double s = R + Bt.dot(P * Bt);
  const Eigen::RowVector4d K = (Bt.transpose() * P * At) / s;
  PreviewGains g;
  g.dt_s = dt_s;
  g.com_height_m = com_height_m;
  g.Ki = K(0);
  g.Kx = K.tail<3>();
  const int n = std::max(1, static_cast<int>(std::lround(preview_s / dt_s)));
  g.Gp.resize(n);
  const Eigen::Matrix4d Ac = At - Bt * K;
  Eigen::Vector4d X = -Ac.transpose() * P * Eigen::Vector4d::UnitX();
  g.Gp[0] = -g.Ki;
  for (int j = 1; j < n; ++j) {
    g.Gp[j] = Bt.dot(X) / s;
    X = Ac.transpose() * X;
  }
  return g;
}

PreviewResult PreviewCom(const PreviewGains& g, const std::vector<Eigen::Vector2d>& zmp_ref,
                         const Eigen::Vector2d& c0) {
  const auto [A, B, C] = CartTable(g.dt_s, g.com_height_m);
  PreviewResult out;
  if (zmp_ref.empty()) return out;
  const auto ref = [&](size_t k, int axis) { return zmp_ref[std::min(k, zmp_ref.size() - 1)][axis]; };
  for (int axis = 0; axis < 2; ++axis) {
    Eigen::Vector3d x(c0[axis], 0.0, 0.0);
    double error_sum = 0.0;
    for (size_t k = 0; k < zmp_ref.size(); ++k) {
      if (axis == 0) {
        out.com.emplace_back(x[0], 0.0);
        out.zmp.emplace_back(C.dot(x), 0.0);
      } else {
        out.com[k].y() = x[0];
        out.zmp[k].y() = C.dot(x);
      }
      error_sum += C.dot(x) - ref(k, axis);
      double u = -g.Ki * error_sum - g.Kx.dot(x);
      for (Eigen::Index j = 0; j < g.Gp.size(); ++j) u -= g.Gp[j] * ref(k + 1 + static_cast<size_t>(j), axis);
      x = A * x + B * u;
    }
  }
  return out;
}

namespace {

size_t At(int link) { return static_cast<size_t>(link); }

using internal::OverFoot;
using internal::Smooth;
using internal::Yaw;
using internal::YawBetween;

// One tick's plan: which sole is planted for the IK, where the other goes,
// and whether it is in the air.
struct TickGoal {
  Side stance = Side::kLeft;
  Eigen::Isometry3d X_WStance, X_WOther;
  bool airborne = false;
  Eigen::Vector2d zmp_ref;
};

}  // namespace

GaitPlan PlanGait(const robots::RobotModel& model, const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q0,
                  const std::vector<WalkStep>& footsteps, const GaitDef& def) {
  GaitPlan plan;
  robots::Kinematics kin0;
  robots::ForwardKinematics(model, X_WB, q0, &kin0);
  Eigen::Isometry3d sole[2] = {kin0.X_WL[At(model.limb(robots::LimbId::kLLeg).tip_link)],
                               kin0.X_WL[At(model.limb(robots::LimbId::kRLeg).tip_link)]};
  const auto index = [](Side s) { return s == Side::kLeft ? 0 : 1; };
  if (X_WB.linear()(2, 2) < 0.5) {  // the torso more than 60 degrees from upright
    plan.status = StepStatus::kIkFailed;
    plan.message = "the robot is not upright: no walk";
    return plan;
  }
  for (size_t k = 1; k < footsteps.size(); ++k) {
    if (footsteps[k].foot == footsteps[k - 1].foot) throw std::invalid_argument("PlanGait: footsteps must alternate");
  }
  const Eigen::Vector3d com0 = robots::CenterOfMass(model, kin0);
  const double floor_z = 0.5 * (sole[0].translation().z() + sole[1].translation().z());
  const double com_height = com0.z() - floor_z;

  // The timeline, tick by tick: the ZMP reference and the feet.
  const double dt = def.tick_s;
  const auto ticks = [&](double s) { return std::max(1, static_cast<int>(std::lround(s / dt))); };
  std::vector<TickGoal> timeline;
  const auto push_shift = [&](int n, Side stance, const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
    for (int i = 1; i <= n; ++i) {
      TickGoal g;
      g.stance = stance;
      g.X_WStance = sole[index(stance)];
      g.X_WOther = sole[1 - index(stance)];
      g.zmp_ref = from + Smooth(static_cast<double>(i) / n) * (to - from);
      timeline.push_back(g);
    }
  };
  TickGoal first;
  first.stance = footsteps.empty() ? Side::kLeft : Other(footsteps.front().foot);
  first.X_WStance = sole[index(first.stance)];
  first.X_WOther = sole[1 - index(first.stance)];
  first.zmp_ref = com0.head<2>();
  timeline.push_back(first);
  Eigen::Vector2d zmp = com0.head<2>();
  for (size_t k = 0; k < footsteps.size(); ++k) {
    const WalkStep& step = footsteps[k];
    const Side stance = Other(step.foot);
    const Eigen::Vector2d on_stance = OverFoot(model, stance, sole[index(stance)], def.zmp_inward_m);
    push_shift(ticks(k == 0 ? def.start_s : def.double_support_s), stance, zmp, on_stance);
    zmp = on_stance;
    // The swing: from where the foot is to its goal, lifted, turning.
    const Eigen::Isometry3d from = sole[index(step.foot)];
    const double turn = YawBetween(from.linear(), step.X_WSole.linear());
    const int n = ticks(def.single_support_s);
    for (int i = 1; i <= n; ++i) {
      const double s = static_cast<double>(i) / n;
      TickGoal g;
      g.stance = stance;
      g.X_WStance = sole[index(stance)];
      g.X_WOther = from;
      g.X_WOther.translation() += Smooth(s) * (step.X_WSole.translation() - from.translation());
      g.X_WOther.translation().z() += def.lift_m * std::sin(std::numbers::pi * s);
      g.X_WOther.linear() = Yaw(Smooth(s) * turn) * from.linear();
      g.airborne = i < n;
      g.zmp_ref = zmp;
      timeline.push_back(g);
    }
    sole[index(step.foot)] = step.X_WSole;
    plan.landed_s.push_back(static_cast<double>(timeline.size() - 1) * dt);
  }
  const Side last_stance = footsteps.empty() ? Side::kLeft : Other(footsteps.back().foot);
  const Eigen::Vector2d between = 0.5 * (OverFoot(model, Side::kLeft, sole[0]) + OverFoot(model, Side::kRight, sole[1]));
  push_shift(ticks(def.end_s), last_stance, zmp, between);
  push_shift(ticks(def.settle_s), last_stance, between, between);

  std::vector<Eigen::Vector2d> zmp_ref;
  for (const TickGoal& g : timeline) zmp_ref.push_back(g.zmp_ref);
  const PreviewGains gains = ComputePreviewGains(dt, com_height, def.preview_s);
  const PreviewResult preview = PreviewCom(gains, zmp_ref, com0.head<2>());

  // The planned ZMP on the soles (both while both are down), before any leg
  // is solved for: a walk the pendulum cannot make is refused as such.
  plan.min_zmp_margin_m = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < timeline.size(); ++k) {
    const TickGoal& t = timeline[k];
    const double margin = t.airborne ? SupportMargin(model, {t.stance}, {t.X_WStance}, preview.zmp[k])
                                     : SupportMargin(model, {t.stance, Other(t.stance)}, {t.X_WStance, t.X_WOther},
                                                     preview.zmp[k]);
    plan.min_zmp_margin_m = std::min(plan.min_zmp_margin_m, margin);
  }
  if (plan.min_zmp_margin_m < 0.0) {
    plan.status = StepStatus::kOutsideSupport;
    plan.message = "the planned ZMP leaves the support polygon by " + std::to_string(-plan.min_zmp_margin_m) +
                   " m: lengthen the phases";
    return plan;
  }

  // The legs, tick by tick, within the servo limit.
  std::vector<int> all(static_cast<size_t>(model.num_dofs()));
  for (size_t d = 0; d < all.size(); ++d) all[d] = static_cast<int>(d);
  const Eigen::VectorXd max_step = StepLimits(model, dt, def.max_step_deg, def.speed_limit_rad_s, all);
  // As the quasi-static step's: far below what the servos track.
  constexpr double kIkAcceptance = 1e-4;
  const Eigen::Matrix3d R_torso0 = X_WB.linear();
  const Eigen::Matrix3d R_left0 = kin0.X_WL[At(model.limb(robots::LimbId::kLLeg).tip_link)].linear();
  const Eigen::Matrix3d R_right0 = kin0.X_WL[At(model.limb(robots::LimbId::kRLeg).tip_link)].linear();
  std::vector<Eigen::VectorXd> samples;
  Eigen::VectorXd q = q0;
  for (size_t k = 0; k < timeline.size(); ++k) {
    const TickGoal& t = timeline[k];
    WholeBodyGoal goal;
    goal.stance = t.stance;
    goal.X_WStance = t.X_WStance;
    goal.X_WSwing = t.X_WOther;
    goal.com_xy_W = preview.com[k];
    // The torso turns with the feet: the mean of their turns so far.
    const Eigen::Matrix3d& R_l = t.stance == Side::kLeft ? t.X_WStance.linear() : t.X_WOther.linear();
    const Eigen::Matrix3d& R_r = t.stance == Side::kLeft ? t.X_WOther.linear() : t.X_WStance.linear();
    goal.R_WTorso = Yaw(0.5 * (YawBetween(R_left0, R_l) + YawBetween(R_right0, R_r))) * R_torso0;
    const WholeBodyIkResult ik = SolveWholeBody(model, goal, q);
    const double time = static_cast<double>(k) * dt;
    if (!ik.converged && ik.residual > kIkAcceptance) {
      plan.status = StepStatus::kIkFailed;
      plan.message = "leg IK did not converge at t = " + std::to_string(time) + " s (" + ik.Describe() + ")";
      return plan;
    }
    Eigen::Index fastest = 0;
    if (k > 0 && (ik.q - q).cwiseAbs().cwiseQuotient(max_step).maxCoeff(&fastest) > 1.0 + 1e-9) {
      plan.status = StepStatus::kTooFast;
      plan.message = model.dof_name(static_cast<int>(fastest)) + " would move " +
                     std::to_string(std::abs(ik.q[fastest] - q[fastest])) + " rad in one tick (limit " +
                     std::to_string(max_step[fastest]) + ") at t = " + std::to_string(time) +
                     " s; lengthen the phases";
      return plan;
    }
    q = ik.q;
    samples.push_back(q);
    plan.X_WB.push_back(TorsoFromStance(model, q, t.stance, t.X_WStance));
    plan.com_W.push_back(preview.com[k]);
    plan.zmp_W.push_back(preview.zmp[k]);
  }
  plan.trajectory = robots::FullTrajectory(std::move(samples), dt);
  return plan;
}

}  // namespace naobox::planner
