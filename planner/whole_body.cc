#include "naobox/planner/whole_body.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Dense>

#include "naobox/planner/timing.h"
#include "floor_motion.h"

namespace naobox::planner {

Eigen::Vector2d internal::OverFoot(const robots::RobotModel& model, Side side, const Eigen::Isometry3d& X_WS,
                                   double inward_m) {
  const SoleFootprint f = FootprintOf(model, side);
  const double y = side == Side::kLeft ? -inward_m : inward_m;
  return (X_WS * Eigen::Vector3d(0.5 * (f.back_m + f.front_m), y, 0.0)).head<2>();
}

namespace {

using internal::OverFoot;
using internal::Smooth;
using internal::Yaw;
using internal::YawBetween;

}  // namespace
namespace {

size_t At(int i) { return static_cast<size_t>(i); }

Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

// Rotation vector taking R to R_goal (world frame).
Eigen::Vector3d RotationError(const Eigen::Matrix3d& R_goal, const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R_goal * R.transpose());
  return aa.axis() * aa.angle();
}


// The legs' independent unknowns: each leg dof, with a mimic joint folded
// into its master.
struct LegUnknowns {
  struct Move {
    int dof;
    double factor;  // d q[dof] = factor * d unknown (the mimic multiplier; 1 for the master)
  };
  std::vector<int> dofs;                 // one per unknown (the master for a mimic pair)
  std::vector<std::vector<Move>> moves;  // dofs each unknown moves
};

LegUnknowns LegDofs(const robots::RobotModel& model) {
  LegUnknowns u;
  for (robots::LimbId leg : {robots::LimbId::kLLeg, robots::LimbId::kRLeg}) {
    for (int d : model.limb(leg).dofs) {
      const robots::Joint& j = model.dof_joint(d);
      if (j.mimic_dof >= 0) {
        const auto it = std::find(u.dofs.begin(), u.dofs.end(), j.mimic_dof);
        if (it != u.dofs.end()) {
          u.moves[static_cast<size_t>(it - u.dofs.begin())].push_back({d, j.mimic_multiplier});
          continue;
        }
      }
      u.dofs.push_back(d);
      u.moves.push_back({{d, 1.0}});
    }
  }
  return u;
}

}  // namespace

robots::LimbId LegOf(Side side) { return side == Side::kLeft ? robots::LimbId::kLLeg : robots::LimbId::kRLeg; }
Side Other(Side side) { return side == Side::kLeft ? Side::kRight : Side::kLeft; }

Eigen::Isometry3d TorsoFromStance(const robots::RobotModel& model, const Eigen::VectorXd& q,
                                  Side stance, const Eigen::Isometry3d& X_WS) {
  const robots::Kinematics kin = robots::ForwardKinematics(model, q);
  const Eigen::Isometry3d& X_BS = kin.X_WL[At(model.limb(LegOf(stance)).tip_link)];
  return X_WS * X_BS.inverse();
}

SoleFootprint FootprintOf(const robots::RobotModel& model, Side side) {
  // The foot's collision box (the last box of the sole-carrying link), in the sole frame.
  const int sole = model.limb(LegOf(side)).tip_link;
  const robots::Link& sole_link = model.link(sole);
  const robots::Joint& fixed = model.joint(sole_link.parent_joint);
  const robots::Link& foot = model.link(fixed.parent_link);
  SoleFootprint f;
  for (const robots::Shape& s : foot.collisions) {
    if (s.type != robots::ShapeType::kBox) continue;
    const Eigen::Isometry3d X_SS = fixed.X_PJ.inverse() * s.X_LS;  // shape in the sole frame
    const Eigen::Vector3d c = X_SS.translation();
    const Eigen::Vector3d h = (X_SS.linear().cwiseAbs() * s.box_size_m) / 2.0;
    f.back_m = c.x() - h.x();
    f.front_m = c.x() + h.x();
    f.right_m = c.y() - h.y();
    f.left_m = c.y() + h.y();
  }
  return f;
}

double SupportMargin(const robots::RobotModel& model, const std::vector<Side>& soles,
                     const std::vector<Eigen::Isometry3d>& X_WS, const Eigen::Vector2d& p_W) {
  // Corners of every sole rectangle on the floor, then their convex hull.
  std::vector<Eigen::Vector2d> pts;
  for (size_t i = 0; i < soles.size(); ++i) {
    const SoleFootprint f = FootprintOf(model, soles[i]);
    for (double x : {f.back_m, f.front_m}) {
      for (double y : {f.right_m, f.left_m}) pts.push_back((X_WS[i] * Eigen::Vector3d(x, y, 0)).head<2>());
    }
  }
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull;  // Andrew's monotone chain, counter-clockwise
  for (int pass = 0; pass < 2; ++pass) {
    const size_t base = hull.size();
    for (size_t k = 0; k < pts.size(); ++k) {
      const Eigen::Vector2d& p = pass == 0 ? pts[k] : pts[pts.size() - 1 - k];
      while (hull.size() >= base + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0) hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();
  }
  double margin = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < hull.size(); ++k) {
    const Eigen::Vector2d a = hull[k], b = hull[(k + 1) % hull.size()];
    const Eigen::Vector2d edge = (b - a).normalized();
    const Eigen::Vector2d inward(-edge.y(), edge.x());
    margin = std::min(margin, (p_W - a).dot(inward));
  }
  return margin;
}

StanceJacobians PlantedJacobians(const robots::RobotModel& model, const robots::Kinematics& kin, Side stance) {
  // Base-fixed Jacobians, re-rooted at the planted sole (its twist is zero):
  // w_B = -Jw_S qdot, and a point p moves with Jv_p - Jv_S + [p - p_S]x Jw_S.
  const int stance_link = model.limb(LegOf(stance)).tip_link;
  const int swing_link = model.limb(LegOf(Other(stance))).tip_link;
  const auto J_S = robots::FrameJacobian(model, kin, stance_link, Eigen::Vector3d::Zero());
  const auto J_W = robots::FrameJacobian(model, kin, swing_link, Eigen::Vector3d::Zero());
  const Eigen::Vector3d p_S = kin.X_WL[At(stance_link)].translation();
  const Eigen::Vector3d p_W = kin.X_WL[At(swing_link)].translation();
  const Eigen::Vector3d com = robots::CenterOfMass(model, kin);
  StanceJacobians J;
  J.swing_angular = J_W.topRows<3>() - J_S.topRows<3>();
  J.swing_linear = J_W.bottomRows<3>() - J_S.bottomRows<3>() + Skew(p_W - p_S) * J_S.topRows<3>();
  J.com_linear = robots::CenterOfMassJacobian(model, kin) - J_S.bottomRows<3>() + Skew(com - p_S) * J_S.topRows<3>();
  J.torso_angular = -J_S.topRows<3>();
  return J;
}

WholeBodyIkResult SolveWholeBody(const robots::RobotModel& model, const WholeBodyGoal& goal,
                                 const Eigen::VectorXd& q_init, const WholeBodyIkOptions& options) {
  LegUnknowns unknowns = LegDofs(model);
  if (goal.hold_swing_leg) {
    const auto& swing_dofs = model.limb(LegOf(Other(goal.stance))).dofs;
    LegUnknowns stance_only;
    for (size_t u = 0; u < unknowns.dofs.size(); ++u) {
      bool moves_swing = false;
      for (const auto& m : unknowns.moves[u]) {
        moves_swing = moves_swing || std::find(swing_dofs.begin(), swing_dofs.end(), m.dof) != swing_dofs.end();
      }
      if (moves_swing) continue;
      stance_only.dofs.push_back(unknowns.dofs[u]);
      stance_only.moves.push_back(unknowns.moves[u]);
    }
    unknowns = stance_only;
  }
  const int n = static_cast<int>(unknowns.dofs.size());
  const int swing_link = model.limb(LegOf(Other(goal.stance))).tip_link;
  WholeBodyIkResult result;
  result.q = q_init;
  robots::ApplyMimic(model, &result.q);
  robots::Kinematics kin;
  // Swing sole 6, CoM xy 2, torso roll and pitch 2. Torso yaw is left free:
  // with one HipYawPitch motor for both hips, a start whose feet are not
  // exactly mirror-yawed cannot hold both the swing sole's and the torso's yaw.
  constexpr int kRows = 10;
  for (int it = 0; it <= options.max_iterations; ++it) {
    result.X_WB = TorsoFromStance(model, result.q, goal.stance, goal.X_WStance);
    robots::ForwardKinematics(model, result.X_WB, result.q, &kin);
    const Eigen::Isometry3d& X_WSw = kin.X_WL[At(swing_link)];
    const Eigen::Vector3d com = robots::CenterOfMass(model, kin);
    Eigen::Matrix<double, kRows, 1> e;
    e.segment<3>(0) = RotationError(goal.X_WSwing.linear(), X_WSw.linear());
    e.segment<3>(3) = goal.X_WSwing.translation() - X_WSw.translation();
    e.segment<2>(6) = goal.com_xy_W - com.head<2>();
    e.segment<2>(8) = RotationError(goal.R_WTorso, result.X_WB.linear()).head<2>();
    const double swing_weight = goal.hold_swing_leg ? 0.0 : 1.0;
    e.segment<3>(3) *= swing_weight;
    const bool soft_orientation = goal.hold_swing_leg || goal.swing_orientation_weight < 1.0;
    if (soft_orientation) e.segment<3>(0) *= goal.hold_swing_leg ? 0.0 : goal.swing_orientation_weight;
    Eigen::Index worst = 0;
    result.residual = e.tail<kRows - 3>().cwiseAbs().maxCoeff(&worst);
    worst += 3;
    if (!soft_orientation && e.head<3>().cwiseAbs().maxCoeff() > result.residual) {
      result.residual = e.head<3>().cwiseAbs().maxCoeff(&worst);
    }
    result.worst_task = worst < 3 ? "swing sole orientation" : worst < 6 ? "swing sole position"
                        : worst < 8 ? "centre of mass" : "torso attitude";
    result.iterations = it;
    if (result.residual < options.tolerance) {
      result.converged = true;
      break;
    }
    if (it == options.max_iterations) break;

    const StanceJacobians J_planted = PlantedJacobians(model, kin, goal.stance);
    Eigen::MatrixXd J_full(kRows, model.num_dofs());
    J_full.block(0, 0, 3, model.num_dofs()) =
        (goal.hold_swing_leg ? 0.0 : goal.swing_orientation_weight) * J_planted.swing_angular;
    J_full.block(3, 0, 3, model.num_dofs()) = swing_weight * J_planted.swing_linear;
    J_full.block(6, 0, 2, model.num_dofs()) = J_planted.com_linear.topRows<2>();
    J_full.block(8, 0, 2, model.num_dofs()) = J_planted.torso_angular.topRows<2>();
    Eigen::MatrixXd J(kRows, n);
    for (int u = 0; u < n; ++u) {
      J.col(u).setZero();
      for (const auto& m : unknowns.moves[At(u)]) J.col(u) += m.factor * J_full.col(m.dof);
    }
    const Eigen::MatrixXd A = J * J.transpose() + options.damping * options.damping *
                                                      Eigen::MatrixXd::Identity(kRows, kRows);
    const Eigen::VectorXd du = J.transpose() * A.ldlt().solve(e);
    for (int u = 0; u < n; ++u) {
      for (const auto& m : unknowns.moves[At(u)]) result.q[m.dof] += m.factor * du[u];
    }
    result.q = robots::ClampToLimits(model, result.q);
  }
  // Joint limits are the usual reason for a residual: name the joints on one.
  constexpr double kOnLimit_rad = 1e-9;
  for (int u = 0; u < n; ++u) {
    const robots::Joint& j = model.dof_joint(unknowns.dofs[At(u)]);
    const double v = result.q[unknowns.dofs[At(u)]];
    if (v <= j.lower_rad + kOnLimit_rad || v >= j.upper_rad - kOnLimit_rad) result.joints_at_limits.push_back(j.name);
  }
  return result;
}

std::string WholeBodyIkResult::Describe() const {
  std::string s = "residual " + std::to_string(residual) + " in " + worst_task;
  if (!joints_at_limits.empty()) {
    s += "; at limits:";
    for (const auto& j : joints_at_limits) s += " " + j;
  }
  return s;
}

std::string StepStatusName(StepStatus status) {
  switch (status) {
    case StepStatus::kOk: return "ok";
    // Report values, in the form of PlanStatusName's; the plan's message says more.
    case StepStatus::kIkFailed: return "leg_ik_failed";
    case StepStatus::kOutsideSupport: return "com_outside_support";
    case StepStatus::kTooFast: return "over_servo_limit";
  }
  return "?";
}

namespace {

std::vector<int> AllDofs(const robots::RobotModel& model) {
  std::vector<int> dofs(static_cast<size_t>(model.num_dofs()));
  for (size_t d = 0; d < dofs.size(); ++d) dofs[d] = static_cast<int>(d);
  return dofs;
}

template <typename Def>
Eigen::VectorXd AllStepLimits(const robots::RobotModel& model, const Def& def) {
  return StepLimits(model, def.tick_s, def.max_step_deg, def.speed_limit_rad_s, AllDofs(model));
}

// Builds a whole-body motion tick by tick with the stance sole planted:
// phases of Cartesian goals solved by leg IK each tick, or joint-space moves;
// every tick checked against the servo limit and the support polygon.
class MotionBuilder {
 public:
  MotionBuilder(const robots::RobotModel& model, Side stance, const Eigen::Isometry3d& X_WStance,
                const Eigen::VectorXd& q0, double tick_s, Eigen::VectorXd max_step_rad, double margin_m)
      : model_(&model),
        stance_(stance),
        X_WStance_(X_WStance),
        q_(q0),
        tick_(tick_s),
        max_step_(std::move(max_step_rad)),
        margin_(margin_m) {}

  // Ticks over `duration_s`; goal(s, &g) fills the goal at progress s in (0, 1].
  // `swing_sole_W(s)` tells where the other sole is (for the support polygon);
  // in single support only the stance sole counts.
  // During the next Phase, the joints `dofs` blend smoothly to `goal`: joints
  // the IK does not move (arms; the swing leg with hold_swing_leg), whose
  // motion the CoM task accounts for.
  void BlendJoints(const std::vector<int>& dofs, const Eigen::VectorXd& goal) {
    blend_dofs_ = dofs;
    blend_from_ = q_;
    blend_to_ = goal;
  }

  template <typename GoalFn>
  bool Phase(double duration_s, GoalFn goal, bool single_support) {
    const int ticks = std::max(1, static_cast<int>(std::lround(duration_s / tick_)));
    for (int k = first_ ? 0 : 1; k <= ticks; ++k) {
      WholeBodyGoal g;
      g.stance = stance_;
      g.X_WStance = X_WStance_;
      const double s = static_cast<double>(k) / ticks;
      goal(s, &g);
      Eigen::VectorXd q_start = q_;
      for (int d : blend_dofs_) q_start[d] = blend_from_[d] + Smooth(s) * (blend_to_[d] - blend_from_[d]);
      const WholeBodyIkResult ik = SolveWholeBody(*model_, g, q_start);
      if (!ik.converged && ik.residual > kIkAcceptance) {
        return Fail(StepStatus::kIkFailed, "leg IK did not converge at t = " + std::to_string(time_s()) +
                                               " s (" + ik.Describe() + ")");
      }
      if (!Push(ik.q, single_support, g.X_WSwing)) return false;
    }
    blend_dofs_.clear();
    return true;
  }

  // A straight joint-space move to q_goal timed by `curve`, held to the limit.
  bool JointMove(const Eigen::VectorXd& q_goal, const BezierCurve& curve, bool single_support,
                 const Eigen::Isometry3d& X_WSwing, double duration_scale = 1.0) {
    TimingDef timing;
    timing.tick_s = tick_;
    timing.joint_max_step_rad = max_step_;
    timing.bezier_duration_scale = duration_scale;
    for (const Eigen::VectorXd& q : TimeSegment(q_, q_goal, curve, timing)) {
      if (!Push(q, single_support, X_WSwing)) return false;
    }
    return true;
  }

  double time_s() const { return samples_.empty() ? 0.0 : static_cast<double>(samples_.size() - 1) * tick_; }
  const Eigen::VectorXd& q() const { return q_; }
  StepStatus status() const { return status_; }
  const std::string& message() const { return message_; }
  std::vector<Eigen::VectorXd>& samples() { return samples_; }
  std::vector<Eigen::Isometry3d>& X_WB() { return X_WB_; }
  std::vector<Eigen::Vector3d>& com() { return com_; }
  double min_margin() const { return min_margin_; }

 private:
  // Leg IK accepted at 0.1 mm / 0.1 mrad: far below what the servos track.
  static constexpr double kIkAcceptance = 1e-4;

  bool Fail(StepStatus status, std::string message) {
    status_ = status;
    message_ = std::move(message);
    return false;
  }

  bool Push(const Eigen::VectorXd& q, bool single_support, const Eigen::Isometry3d& X_WSwing) {
    Eigen::Index fastest = 0;
    if (!first_ && (q - q_).cwiseAbs().cwiseQuotient(max_step_).maxCoeff(&fastest) > 1.0 + 1e-9) {
      return Fail(StepStatus::kTooFast,
                  model_->dof_name(static_cast<int>(fastest)) + " would move " +
                      std::to_string(std::abs(q[fastest] - q_[fastest])) +
                      " rad in one tick (limit " + std::to_string(max_step_[fastest]) + ") at t = " +
                      std::to_string(time_s()) + " s; lengthen the phases");
    }
    first_ = false;
    q_ = q;
    const Eigen::Isometry3d X_WB = TorsoFromStance(*model_, q, stance_, X_WStance_);
    robots::Kinematics kin;
    robots::ForwardKinematics(*model_, X_WB, q, &kin);
    const Eigen::Vector3d com = robots::CenterOfMass(*model_, kin);
    const double margin = single_support
                              ? SupportMargin(*model_, {stance_}, {X_WStance_}, com.head<2>())
                              : SupportMargin(*model_, {stance_, Other(stance_)}, {X_WStance_, X_WSwing},
                                              com.head<2>());
    min_margin_ = std::min(min_margin_, margin);
    samples_.push_back(q);
    X_WB_.push_back(X_WB);
    com_.push_back(com);
    if (margin < margin_) {
      return Fail(StepStatus::kOutsideSupport,
                  "the centre of mass comes within " + std::to_string(margin) +
                      " m of the support edge at t = " + std::to_string(time_s()) + " s (margin " +
                      std::to_string(margin_) + " m)");
    }
    return true;
  }

  const robots::RobotModel* model_;
  Side stance_;
  Eigen::Isometry3d X_WStance_;
  Eigen::VectorXd q_;
  double tick_;
  Eigen::VectorXd max_step_;  // per dof, rad per tick
  double margin_;
  bool first_ = true;
  StepStatus status_ = StepStatus::kOk;
  std::string message_;
  std::vector<Eigen::VectorXd> samples_;
  std::vector<Eigen::Isometry3d> X_WB_;
  std::vector<Eigen::Vector3d> com_;
  double min_margin_ = std::numeric_limits<double>::infinity();
  std::vector<int> blend_dofs_;
  Eigen::VectorXd blend_from_, blend_to_;
};

// The torso's forward direction on the floor; zero when the torso points
// (nearly) straight up or down, as after a fall.
Eigen::Vector3d FloorForward(const Eigen::Isometry3d& X_WB) {
  Eigen::Vector3d forward = X_WB.linear().col(0);
  forward.z() = 0;
  constexpr double kMinHorizontal = 0.5;  // cos 60 deg: beyond that the robot is down
  return forward.norm() < kMinHorizontal ? Eigen::Vector3d::Zero() : Eigen::Vector3d(forward.normalized());
}

// Where a one-foot motion starts: both soles, the floor's forward direction,
// the CoM. False when the robot is not upright.
struct StanceStart {
  Eigen::Isometry3d X_WStance, X_WSwing0;
  Eigen::Vector3d forward;
  Eigen::Vector2d com0;
};

bool StartOnStance(const robots::RobotModel& model, const Eigen::Isometry3d& X_WB,
                   const Eigen::VectorXd& q0, Side stance, StanceStart* start) {
  robots::Kinematics kin0;
  robots::ForwardKinematics(model, X_WB, q0, &kin0);
  start->X_WStance = kin0.X_WL[At(model.limb(LegOf(stance)).tip_link)];
  start->X_WSwing0 = kin0.X_WL[At(model.limb(LegOf(Other(stance))).tip_link)];
  start->forward = FloorForward(X_WB);
  start->com0 = robots::CenterOfMass(model, kin0).head<2>();
  return !start->forward.isZero();
}

}  // namespace

StepPlan PlanStep(const robots::RobotModel& model, const Eigen::Isometry3d& X_WB,
                  const Eigen::VectorXd& q0, const StepDef& def) {
  StepPlan plan;
  const Side stance = Other(def.stepping);
  StanceStart start;
  if (!StartOnStance(model, X_WB, q0, stance, &start)) {
    plan.status = StepStatus::kIkFailed;
    plan.message = "the robot is not upright: no step";
    return plan;
  }
  const Eigen::Isometry3d& X_WStance = start.X_WStance;
  const Eigen::Isometry3d& X_WSwing0 = start.X_WSwing0;
  const Eigen::Vector3d& forward = start.forward;
  const Eigen::Vector3d lateral(-forward.y(), forward.x(), 0.0);
  // The swing sole at fraction s of its way: moved, and turned about the vertical.
  const auto swung = [&](double s) {
    Eigen::Isometry3d X = X_WSwing0;
    X.translation() += (s * def.step_m) * forward + (s * def.left_m) * lateral;
    X.linear() = Eigen::AngleAxisd(s * def.turn_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * X_WSwing0.linear();
    return X;
  };
  const Eigen::Isometry3d X_WLanded = swung(1.0);
  plan.X_WStepped = X_WLanded;

  const Eigen::Vector2d com0 = start.com0;
  const Eigen::Vector2d over_stance = OverFoot(model, stance, X_WStance, def.com_inward_m);
  const Eigen::Vector2d over_landed = OverFoot(model, def.stepping, X_WLanded);
  const Eigen::Vector2d com_end = over_stance + def.transfer_fraction * (over_landed - over_stance);
  const Eigen::Matrix3d R_torso = X_WB.linear();

  MotionBuilder b(model, stance, X_WStance, q0, def.tick_s, AllStepLimits(model, def), def.com_margin_m);
  const bool ok =
      b.Phase(def.shift_s, [&](double s, WholeBodyGoal* g) {
        g->X_WSwing = X_WSwing0;
        g->com_xy_W = com0 + Smooth(s) * (over_stance - com0);
        g->R_WTorso = R_torso;
      }, false) &&
      b.Phase(def.swing_s, [&](double s, WholeBodyGoal* g) {
        g->X_WSwing = swung(Smooth(s));
        g->X_WSwing.translation().z() += def.lift_m * std::sin(std::numbers::pi * s);
        g->com_xy_W = over_stance;
        g->R_WTorso = R_torso;
      }, true) &&
      [&] {
        plan.transfer_start_s = b.time_s();
        return b.Phase(def.transfer_s, [&](double s, WholeBodyGoal* g) {
          g->X_WSwing = X_WLanded;
          g->com_xy_W = over_stance + Smooth(s) * (com_end - over_stance);
          g->R_WTorso = R_torso;
        }, false);
      }() &&
      [&] {
        plan.transfer_end_s = b.time_s();
        return b.Phase(def.settle_s, [&](double, WholeBodyGoal* g) {
          g->X_WSwing = X_WLanded;
          g->com_xy_W = com_end;
          g->R_WTorso = R_torso;
        }, false);
      }();
  plan.status = b.status();
  plan.message = b.message();
  plan.min_support_margin_m = b.min_margin();
  if (!ok) return plan;
  plan.trajectory = robots::FullTrajectory(std::move(b.samples()), def.tick_s);
  plan.X_WB = std::move(b.X_WB());
  plan.com_W = std::move(b.com());
  return plan;
}

std::vector<Footstep> PlanFootsteps(double left_m, double right_m, double move_m, double max_split_m,
                                    Side lead) {
  if (!(max_split_m > 0.0)) throw std::invalid_argument("PlanFootsteps: max_split_m must be > 0");
  // A foot closer than this to where it is sent does not step.
  constexpr double kArrived_m = 1e-6;
  if (std::abs(move_m) <= kArrived_m && std::abs(left_m - right_m) <= kArrived_m) return {};
  double at[2] = {left_m, right_m};
  const double goal[2] = {left_m + move_m, right_m + move_m};
  const auto index = [](Side s) { return s == Side::kLeft ? 0 : 1; };
  // The foot that leads from a staggered stance: behind when going forward.
  // Feet within 5 mm of each other count as level (measured feet are never
  // exactly so).
  constexpr double kLevel_m = 0.005;
  Side foot = lead;
  if (std::abs(left_m - right_m) > kLevel_m) {
    const bool left_behind = left_m < right_m;
    foot = left_behind == (move_m > 0) ? Side::kLeft : Side::kRight;
  }
  // Even steps: the split that covers the distance in as few as the limit
  // allows, rather than full ones and a short last.
  const double split =
      std::abs(move_m) <= kArrived_m ? max_split_m : std::abs(move_m) / std::ceil(std::abs(move_m) / max_split_m - 1e-9);
  std::vector<Footstep> steps;
  // Each pass moves one foot to its goal or as far as the split allows; a
  // pass that moves nothing is the other foot's turn. Both at their goals in
  // at most |move_m| / max_split_m + 2 steps.
  const int most = static_cast<int>(std::ceil(std::abs(move_m) / max_split_m)) + 4;
  for (int pass = 0; pass < 2 * most; ++pass) {
    const int i = index(foot), other = 1 - i;
    if (std::abs(at[0] - goal[0]) <= kArrived_m && std::abs(at[1] - goal[1]) <= kArrived_m) break;
    const double to = std::clamp(goal[i], at[other] - split, at[other] + split);
    if (std::abs(to - at[i]) > kArrived_m) {
      steps.push_back({foot, to});
      at[i] = to;
    }
    foot = Other(foot);
  }
  return steps;
}

namespace {

// Measured (tests/scenarios/move_action_test.cc): 2 cm lets a foot step 3 cm out.
constexpr double kSidewaysComInward_m = 0.02;

}  // namespace

std::vector<WalkStep> PlanWalk(const Eigen::Isometry3d& X_WLeftSole, const Eigen::Isometry3d& X_WRightSole,
                               const Eigen::Vector3d& heading_W, const WalkDef& def) {
  const Eigen::Isometry3d* start[2] = {&X_WLeftSole, &X_WRightSole};
  const Eigen::Vector3d place0 = 0.5 * (X_WLeftSole.translation() + X_WRightSole.translation());
  std::vector<WalkStep> steps;
  if (def.left_m == 0.0 && def.turn_rad == 0.0) {
    const auto along = [&](int i) { return heading_W.dot(start[i]->translation() - place0); };
    for (const Footstep& f : PlanFootsteps(along(0), along(1), def.forward_m, 0.5 * def.stride_m, def.lead)) {
      const int i = f.foot == Side::kLeft ? 0 : 1;
      WalkStep step{f.foot, *start[i], 0.0};
      step.X_WSole.translation() += (f.to_m - along(i)) * heading_W;
      steps.push_back(step);
    }
    return steps;
  }
  if (!(def.stride_m > 0.0 && def.side_step_m > 0.0 && def.turn_step_rad > 0.0)) {
    throw std::invalid_argument("PlanWalk: the per-step limits must be > 0");
  }
  // In pairs: the place moves by an equal share each pair, and each foot
  // goes to its start pose relative to the place.
  const double pairs = std::max({std::ceil(std::abs(def.forward_m) / (0.5 * def.stride_m) - 1e-9),
                                 std::ceil(std::abs(def.left_m) / def.side_step_m - 1e-9),
                                 std::ceil(std::abs(def.turn_rad) / def.turn_step_rad - 1e-9), 1.0});
  const Eigen::Vector3d lateral(-heading_W.y(), heading_W.x(), 0.0);
  const Eigen::Vector3d move_W = def.forward_m * heading_W + def.left_m * lateral;
  // Parting first: the foot on the side of the turn, or of the sidestep.
  Side first = def.lead;
  if (def.turn_rad != 0.0) {
    first = def.turn_rad > 0.0 ? Side::kLeft : Side::kRight;
  } else if (def.left_m != 0.0) {
    first = def.left_m > 0.0 ? Side::kLeft : Side::kRight;
  }
  for (int k = 1; k <= static_cast<int>(pairs); ++k) {
    const double u = k / pairs;
    const Eigen::Matrix3d turn = Yaw(u * def.turn_rad);
    const Eigen::Vector3d place = place0 + u * move_W;
    for (Side foot : {first, Other(first)}) {
      const Eigen::Isometry3d& X0 = *start[foot == Side::kLeft ? 0 : 1];
      WalkStep step{foot, X0, kSidewaysComInward_m};
      step.X_WSole.linear() = turn * X0.linear();
      step.X_WSole.translation() = place + turn * (X0.translation() - place0);
      steps.push_back(step);
    }
  }
  return steps;
}

void AimStep(const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_WSole, const WalkStep& goal, StepDef* def) {
  Eigen::Vector3d forward = X_WB.linear().col(0);
  forward.z() = 0.0;
  // Upright or not: a fallen robot's step is refused by PlanStep, but its
  // numbers stay finite.
  forward = forward.norm() > 1e-6 ? Eigen::Vector3d(forward.normalized()) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d lateral(-forward.y(), forward.x(), 0.0);
  const Eigen::Vector3d offset = goal.X_WSole.translation() - X_WSole.translation();
  def->stepping = goal.foot;
  def->step_m = forward.dot(offset);
  def->left_m = lateral.dot(offset);
  def->turn_rad = YawBetween(X_WSole.linear(), goal.X_WSole.linear());
  def->com_inward_m = goal.com_inward_m;
}

namespace {

// The furthest point of a collision shape (at X_WS) along the unit direction d.
double FurthestAlong(const robots::Shape& shape, const Eigen::Isometry3d& X_WS, const Eigen::Vector3d& d) {
  const Eigen::Vector3d d_S = X_WS.linear().transpose() * d;
  double extent = 0.0;
  switch (shape.type) {
    case robots::ShapeType::kBox:
      extent = 0.5 * shape.box_size_m.cwiseProduct(d_S.cwiseAbs()).sum();
      break;
    case robots::ShapeType::kSphere:
      extent = shape.radius_m;
      break;
    case robots::ShapeType::kCylinder:
      extent = 0.5 * shape.length_m * std::abs(d_S.z()) +
               shape.radius_m * std::sqrt(std::max(0.0, 1.0 - d_S.z() * d_S.z()));
      break;
  }
  return X_WS.translation().dot(d) + extent;
}

}  // namespace

// A kicking foot in the air only leans towards flat: the Nao's ankle roll
// range cannot keep it flat with the weight over the other foot.
constexpr double kAirborneSoleWeight = 0.1;
constexpr double kLimitClearance_rad = 0.02;  // keep joint goals off their limit stops
// Arms during a kick: elbows lifted and out, clear of the raised knee.
const std::vector<std::pair<std::string_view, double>> kKickArms = {
    {"LShoulderPitch", -0.9}, {"LShoulderRoll", 0.45}, {"LElbowYaw", -1.2}, {"LElbowRoll", -1.3},
    {"RShoulderPitch", -0.9}, {"RShoulderRoll", -0.45}, {"RElbowYaw", 1.2}, {"RElbowRoll", 1.3}};

KickDef LowKick(KickDef def) {
  def.lean_back_rad = 0.0;
  def.extended_hip_pitch_rad = -1.4;
  return def;
}

KickPlan PlanKick(const robots::RobotModel& model, const Eigen::Isometry3d& X_WB,
                  const Eigen::VectorXd& q0, const Eigen::Vector3d& face_W, const KickDef& def) {
  KickPlan plan;
  const Side stance = Other(def.kicking);
  StanceStart start;
  if (!StartOnStance(model, X_WB, q0, stance, &start)) {
    plan.status = StepStatus::kIkFailed;
    plan.message = "the robot is not upright: no kick";
    return plan;
  }
  const Eigen::Isometry3d& X_WStance = start.X_WStance;
  const Eigen::Isometry3d& X_WSwing0 = start.X_WSwing0;
  const Eigen::Vector3d& forward = start.forward;
  plan.attack_direction_W = forward;

  const Eigen::Vector2d com0 = start.com0;
  // The CoM goes just inside the stance sole's inner edge: far enough in for
  // the margin, no further, so that the hips shift (and the kicking leg must
  // roll) as little as possible.
  const SoleFootprint f = FootprintOf(model, stance);
  const double inner = stance == Side::kLeft ? f.right_m + def.com_inset_m : f.left_m - def.com_inset_m;
  const Eigen::Vector2d over_stance =
      (X_WStance * Eigen::Vector3d(0.5 * (f.back_m + f.front_m), inner, 0.0)).head<2>();
  const Eigen::Matrix3d R_torso = X_WB.linear();
  // Leaning back is a rotation about the torso's own y axis, away from the target.
  const Eigen::Matrix3d R_lean = Eigen::AngleAxisd(-def.lean_back_rad, R_torso.col(1)).toRotationMatrix() * R_torso;

  // In the air the kicking foot follows the hips part of the way towards the
  // stance side: held where it stood, the leg would need more ankle and hip
  // roll than the Nao has.
  const Eigen::Vector3d lateral(-forward.y(), forward.x(), 0.0);
  const double hip_shift = lateral.head<2>().dot(over_stance - com0);
  Eigen::Isometry3d X_WChamber = X_WSwing0;
  X_WChamber.translation() += def.airborne_follow * hip_shift * lateral;
  X_WChamber.translation() += def.chamber_forward_m * forward;
  X_WChamber.translation().z() += def.chamber_height_m;
  Eigen::Isometry3d X_WExtended = X_WChamber;  // set once the extended pose is solved

  // The raised knee would strike the robot's own elbows in guard: the arms
  // open and lift while the weight shifts, and come back at the end.
  std::vector<int> arm_dofs;
  Eigen::VectorXd arms_open = q0;
  for (robots::LimbId arm : {robots::LimbId::kLArm, robots::LimbId::kRArm}) {
    for (int d : model.limb(arm).dofs) arm_dofs.push_back(d);
  }
  for (const auto& [joint, angle] : kKickArms) {
    const int d = model.FindDof(joint);
    if (d >= 0) arms_open[d] = angle;
  }
  arms_open = robots::ClampToLimits(model, arms_open);

  MotionBuilder b(model, stance, X_WStance, q0, def.tick_s, AllStepLimits(model, def), def.com_margin_m);
  b.BlendJoints(arm_dofs, arms_open);
  bool ok =
      b.Phase(def.shift_s, [&](double s, WholeBodyGoal* g) {
        g->X_WSwing = X_WSwing0;
        g->com_xy_W = com0 + Smooth(s) * (over_stance - com0);
        g->R_WTorso = R_torso;
      }, false) &&
      b.Phase(def.chamber_s, [&](double s, WholeBodyGoal* g) {
        g->swing_orientation_weight = kAirborneSoleWeight;
        g->X_WSwing = X_WSwing0;
        g->X_WSwing.translation() += Smooth(s) * (X_WChamber.translation() - X_WSwing0.translation());
        g->com_xy_W = over_stance;
        const Eigen::AngleAxisd lean(R_lean * R_torso.transpose());
        g->R_WTorso = Eigen::AngleAxisd(Smooth(s) * lean.angle(), lean.axis()).toRotationMatrix() * R_torso;
      }, true);
  if (ok) {
    // The extended configuration, in joint space: the kicking leg straight
    // at the extended hip angle (by default as high as the hip allows), the
    // sole facing the target; the stance leg keeps the CoM over the stance
    // foot with the torso leaned back. The torso is higher than the Nao's
    // hip: only a leg raised above horizontal brings the foot up to it.
    WholeBodyGoal g;
    g.stance = stance;
    g.X_WStance = X_WStance;
    g.com_xy_W = over_stance;
    g.R_WTorso = R_lean;
    g.hold_swing_leg = true;
    Eigen::VectorXd q_extended = b.q();
    const robots::Limb& leg = model.limb(LegOf(def.kicking));
    for (int d : leg.dofs) {
      const robots::Joint& j = model.dof_joint(d);
      if (j.name.find("HipPitch") != std::string::npos) {
        q_extended[d] = std::isnan(def.extended_hip_pitch_rad)
                            ? j.lower_rad + kLimitClearance_rad
                            : std::clamp(def.extended_hip_pitch_rad, j.lower_rad + kLimitClearance_rad,
                                         j.upper_rad - kLimitClearance_rad);
      }
      if (j.name.find("KneePitch") != std::string::npos) q_extended[d] = std::max(j.lower_rad, 0.0) + kLimitClearance_rad;
      if (j.name.find("AnklePitch") != std::string::npos) q_extended[d] = def.extended_ankle_rad;
    }
    WholeBodyIkResult extended = SolveWholeBody(model, g, q_extended);
    if (!extended.converged && extended.residual > 1e-4) {
      plan.status = StepStatus::kIkFailed;
      plan.message = "the stance leg cannot balance the extended kick: " + extended.Describe();
      return plan;
    }
    robots::Kinematics kin_ext;
    robots::ForwardKinematics(model, extended.X_WB, extended.q, &kin_ext);
    X_WExtended = kin_ext.X_WL[At(leg.tip_link)];
    plan.sole_goal_W = X_WExtended.translation();
    // The reach is the foot's, not the sole frame's: with the leg raised
    // the heel's edge leads the sole by a few centimetres.
    const int foot = model.link(leg.tip_link).parent_link;
    double reach = X_WExtended.translation().dot(forward);
    for (const robots::Shape& shape : model.link(foot).collisions) {
      reach = std::max(reach, FurthestAlong(shape, kin_ext.X_WL[At(foot)] * shape.X_LS, forward));
    }
    plan.reach_past_face_m = reach - face_W.dot(forward);
    const double short_by = -plan.reach_past_face_m;
    if (short_by > -def.min_penetration_m) {
      plan.status = StepStatus::kIkFailed;
      plan.message = "the kick cannot reach the target: the extended foot passes its face by " +
                     std::to_string(-short_by) + " m, less than " + std::to_string(def.min_penetration_m) +
                     " m (move the robots closer)";
      return plan;
    }
    const Eigen::VectorXd q_chamber = b.q();
    // Cock the leg: knee folded (first, with fold_s), then the thigh up to
    // the extended hip angle, so that the strike only unfolds the knee and
    // the foot rises in front of the knee (swept up from below with the
    // thigh it would meet the opponent's shins first).
    Eigen::VectorXd q_cocked = q_extended;
    for (int d : leg.dofs) {
      const robots::Joint& j = model.dof_joint(d);
      if (j.name.find("KneePitch") != std::string::npos) q_cocked[d] = std::min(def.cocked_knee_rad, j.upper_rad - kLimitClearance_rad);
      if (j.name.find("AnklePitch") != std::string::npos) q_cocked[d] = def.cocked_ankle_rad;
    }
    if (def.fold_s > 0.0) {
      // The knee and ankle fold first, the thigh still where the chamber left it.
      Eigen::VectorXd q_folded = b.q();
      for (int d : leg.dofs) {
        const std::string& name = model.dof_joint(d).name;
        if (name.find("KneePitch") != std::string::npos || name.find("AnklePitch") != std::string::npos) {
          q_folded[d] = q_cocked[d];
        }
      }
      b.BlendJoints(leg.dofs, q_folded);
      if (!b.Phase(def.fold_s, [&](double, WholeBodyGoal* h) { *h = g; }, true)) {
        plan.status = b.status();
        plan.message = b.message();
        return plan;
      }
    }
    b.BlendJoints(leg.dofs, q_cocked);
    if (!b.Phase(def.cock_s, [&](double, WholeBodyGoal* h) { *h = g; }, true)) {
      plan.status = b.status();
      plan.message = b.message();
      return plan;
    }
    const Eigen::VectorXd q_cocked_solved = b.q();
    plan.extend_start_s = b.time_s();
    // The strike: a joint-space move from the chamber to the extended pose,
    // timed by the curve and held to the servo limit. The chamber is high
    // enough (knee up, foot tucked) that the path never dips the toes into
    // the floor.
    ok = b.JointMove(extended.q, Curve(def.fast_end ? CurveType::kB : CurveType::kA), true, X_WExtended,
                     def.extend_duration_scale);
    plan.extend_end_s = b.time_s();
    ok = ok && b.Phase(def.hold_s, [&](double, WholeBodyGoal* h) { *h = g; }, true);
    plan.retract_start = b.samples().size();
    ok = ok && b.JointMove(q_cocked_solved, Curve(CurveType::kA), true, X_WChamber, def.retract_duration_scale) &&
         b.JointMove(q_chamber, Curve(CurveType::kA), true, X_WChamber, def.retract_duration_scale) &&
         b.Phase(def.lower_s, [&](double s, WholeBodyGoal* h) {
           // Airborne until the last tick, which must land flat.
           h->swing_orientation_weight = s < 1.0 ? kAirborneSoleWeight : 1.0;
           h->X_WSwing = X_WChamber;
           h->X_WSwing.translation() += Smooth(s) * (X_WSwing0.translation() - X_WChamber.translation());
           h->com_xy_W = over_stance;
           const Eigen::AngleAxisd lean(R_torso * R_lean.transpose());
           h->R_WTorso = Eigen::AngleAxisd(Smooth(s) * lean.angle(), lean.axis()).toRotationMatrix() * R_lean;
         }, true) &&
         (b.BlendJoints(arm_dofs, q0), true) &&
         b.Phase(def.unshift_s, [&](double s, WholeBodyGoal* h) {
           h->X_WSwing = X_WSwing0;
           h->com_xy_W = over_stance + Smooth(s) * (com0 - over_stance);
           h->R_WTorso = R_torso;
         }, false);
  }
  plan.status = b.status();
  plan.message = b.message();
  plan.min_support_margin_m = b.min_margin();
  if (!ok) return plan;
  plan.trajectory = robots::FullTrajectory(std::move(b.samples()), def.tick_s);
  plan.X_WB = std::move(b.X_WB());
  plan.com_W = std::move(b.com());
  return plan;
}

}  // namespace naobox::planner
