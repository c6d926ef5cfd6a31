#include "recovery_step.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "balance.h"
#include "moves.h"
#include "naobox/robots/kinematics.h"
#include "strikes.h"

namespace naobox::scenarios {
namespace {

// A step starts once the capture point is this far out of the support
// polygon (the hull of both soles), to the front: at the largest pushes
// the standing balance brings back by itself, the capture point comes to
// about the edge (docs/scenarios.md, "balance"). Measured over forward
// pushes of 2.5-3.2 N s in steps of 0.05: -2.5 mm stands the most (11 of
// 15); -5 mm and 0 fewer. Kicked in late (the balance holding the capture
// point at the edge for a while), a step starts from a robot already
// tipping and does not save it.
constexpr double kTriggerMargin_m = -0.0025;
// The swing: the sole follows a smooth path (smoothstep along the floor,
// half a sine up kLift_m and down) from where it lifted to the target; it
// is down again two thirds of the way through kSwing_s, and at the end
// pressed kPress_m into the floor at the target until it touches. Measured:
// a goal that jumps to the target at once throws the torso forward (the
// swing hip's reaction exceeds what the stance hip, 3 N m, holds) and the
// foot scuffs the floor.
constexpr double kLift_m = 0.04;
constexpr double kSwing_s = 0.3;
constexpr double kDownAt = 2.0 / 3.0;
constexpr double kPress_m = 0.01;
// At most this long from the start to the landing.
constexpr double kMaxStep_s = 0.5;
// The landing point is chosen for the capture point as it will be at the
// landing, kLanding_s from the start: it runs away from the centre of
// pressure (at the stance sole's edge nearest it) as exp(omega t)
// (Englsberger et al., "Bipedal walking control based on capture point
// dynamics", IROS 2011). The sole's origin (under the ankle) is put
// kAim_m beyond it: the ankle's 3 N m moves the centre of pressure at most
// 6 cm from the ankle under the robot's 52 N, well short of the toes.
constexpr double kLanding_s = 0.22;
constexpr double kAim_m = 0.02;
// Reach of a step, the stepping sole's origin from the stance sole's, in
// the start heading: forward and back (a forward step's target can fall
// behind the stance sole only if the capture point turns back), and
// sideways (the soles, 8.8 cm wide, kept apart).
constexpr double kMaxForward_m = 0.20;
constexpr double kMaxBack_m = 0.10;
constexpr double kMinWidth_m = 0.095;
constexpr double kMaxWidth_m = 0.16;
// After the landing the legs go over kSettle_s to a stance on both soles
// (the leg IK: CoM halfway between the soles' centres, torso upright);
// then the balance has them. No new step for kQuiet_s after a landing (the
// settle's time); at most kMaxSteps in a run.
constexpr double kSettle_s = 0.3;
constexpr double kQuiet_s = 0.3;
constexpr size_t kMaxSteps = 4;
// Past this tilt the step is given up (the balance's own bound).
constexpr double kUprightTilt_rad = 30.0 * std::numbers::pi / 180.0;

// The swing sole's goal pose relative to the measured torso: damped least
// squares over the swing leg's dofs but HipYawPitch (one motor for both
// hips, held), position and level attitude, the sole's yaw weighted low
// (five dofs for six rows).
Eigen::VectorXd SwingLegIk(const robots::RobotModel& model, const Eigen::Isometry3d& X_WB,
                           Eigen::VectorXd q, planner::Side side, const Eigen::Isometry3d& X_WTarget) {
  const robots::Limb& leg = model.limb(planner::LegOf(side));
  const int sole = leg.tip_link;
  const std::vector<int> dofs(leg.dofs.begin() + 1, leg.dofs.end());
  constexpr double kDamping = 0.02;
  constexpr double kYawWeight = 0.2;
  robots::Kinematics kin;
  for (int it = 0; it < 20; ++it) {
    robots::ForwardKinematics(model, X_WB, q, &kin);
    const Eigen::Isometry3d& X_WS = kin.X_WL[static_cast<size_t>(sole)];
    Eigen::Matrix<double, 6, 1> e;
    const Eigen::AngleAxisd rot(X_WTarget.linear() * X_WS.linear().transpose());
    e.head<3>() = rot.angle() * rot.axis();
    e.tail<3>() = X_WTarget.translation() - X_WS.translation();
    e[2] *= kYawWeight;
    if (e.norm() < 1e-6) break;
    Eigen::MatrixXd J = robots::SelectColumns(
        robots::FrameJacobian(model, kin, sole, Eigen::Vector3d::Zero()), dofs);
    J.row(2) *= kYawWeight;
    const Eigen::MatrixXd JJt = J * J.transpose() + kDamping * kDamping * Eigen::MatrixXd::Identity(6, 6);
    const Eigen::VectorXd dq = J.transpose() * JJt.ldlt().solve(e);
    for (size_t i = 0; i < dofs.size(); ++i) q[dofs[i]] += dq[static_cast<Eigen::Index>(i)];
    q = robots::ClampToLimits(model, q);
  }
  return q;
}

// A sole's centre (its footprint's middle) on the floor, world.
Eigen::Vector2d SoleCentre(const robots::RobotModel& model, const Eigen::Isometry3d& X_WS, planner::Side side) {
  const planner::SoleFootprint f = planner::FootprintOf(model, side);
  return (X_WS * Eigen::Vector3d(0.5 * (f.back_m + f.front_m), 0.5 * (f.right_m + f.left_m), 0.0)).head<2>();
}

double Yaw(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

Eigen::Matrix3d YawRotation(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

void RecoveryStepController::Settle(arena::Arena* arena, int r, const Eigen::VectorXd& q_landed) {
  const robots::RobotModel& model = arena->model(r);
  const arena::RobotState& s = arena->state(r);
  const double tick_s = arena->def().servo.tick_s;
  // Both soles flat on the floor where they came down, the CoM halfway
  // between their centres, the torso upright at its heading.
  auto flat = [&](planner::Side side) {
    const Eigen::Isometry3d& X = SolePose(*arena, r, side);
    Eigen::Isometry3d F = Eigen::Isometry3d::Identity();
    F.linear() = YawRotation(Yaw(X.linear()));
    F.translation() = Eigen::Vector3d(X.translation().x(), X.translation().y(), *floor_z_m);
    return F;
  };
  planner::WholeBodyGoal goal;
  goal.stance = planner::Other(foot);
  goal.X_WStance = flat(goal.stance);
  goal.X_WSwing = flat(foot);
  goal.com_xy_W = 0.5 * (SoleCentre(model, goal.X_WStance, goal.stance) + SoleCentre(model, goal.X_WSwing, foot));
  goal.R_WTorso = YawRotation(Yaw(s.X_WB.linear()));
  const planner::WholeBodyIkResult ik = planner::SolveWholeBody(model, goal, q_landed);
  const std::vector<int> leg_dofs = LegDofs(model);
  robots::JointTrajectory tr;
  tr.t_start_s = NextTick(arena->time_s(), tick_s);
  tr.tick_s = tick_s;
  tr.dofs = leg_dofs;
  const int n = std::max(1, static_cast<int>(std::lround(kSettle_s / tick_s)));
  for (int k = 0; k <= n; ++k) {
    // Smoothstep from the landing's goals to the standing ones.
    const double u = static_cast<double>(k) / n, w = u * u * (3.0 - 2.0 * u);
    Eigen::VectorXd sample(static_cast<Eigen::Index>(leg_dofs.size()));
    for (size_t i = 0; i < leg_dofs.size(); ++i) {
      const int d = leg_dofs[i];
      sample[static_cast<Eigen::Index>(i)] = q_landed[d] + w * (ik.q[d] - q_landed[d]);
    }
    tr.samples.push_back(sample);
  }
  arena->CommandTrajectory(r, std::move(tr));
}

void RecoveryStepController::Tick(arena::Arena* arena, int r) {
  const robots::RobotModel& model = arena->model(r);
  const arena::Servo& servo = arena->servo(r);
  const arena::RobotState& s = arena->state(r);
  const double t = arena->time_s();
  const double tick_s = arena->def().servo.tick_s;
  const Eigen::Matrix3d heading = arena->compiled()->start_heading(r);
  const std::vector<int> leg_dofs = LegDofs(model);
  // Our own goals are one-tick trajectories that have ended by the next
  // tick: a leg dof on a trajectory now is another action's (or the settle's).
  bool legs_busy = false;
  for (int d : leg_dofs) legs_busy = legs_busy || servo.DofOnTrajectory(d, t);
  if (legs_busy) {
    if (stepping) {
      steps.back().status = "interrupted";
      stepping = false;
    }
    return;
  }
  const BalanceMeasure m = MeasureBalance(*arena, r);
  if (!floor_z_m) floor_z_m = 0.5 * (m.sole_W[0].z() + m.sole_W[1].z());
  // The measure's points are about the soles' centre in the start heading.
  const Eigen::Vector2d& centre_h = m.centre_m;
  auto to_world = [&](const Eigen::Vector2d& p_h) {
    return (heading * Eigen::Vector3d(p_h.x() + centre_h.x(), p_h.y() + centre_h.y(), 0.0)).head<2>().eval();
  };
  auto to_heading = [&](const Eigen::Vector2d& p_W) {
    return ((heading.transpose() * Eigen::Vector3d(p_W.x(), p_W.y(), 0.0)).head<2>() - centre_h).eval();
  };
  const Eigen::Vector2d capture_W = to_world(m.capture_point_m);

  if (!stepping) {
    if (!m.upright || t + 1e-9 < quiet_until_s || steps.size() >= kMaxSteps) return;
    if (m.capture_margin_m >= kTriggerMargin_m) return;
    // Forward only. Out to a side the robot tips over the sole it loads,
    // which is the one that would have to step; back, no step tried stood
    // where the balance alone fell (the torso tips back fast, and the hip
    // extends only 28 deg to reach behind), and an earlier trigger made a
    // push the balance takes fall (measured).
    const Eigen::Vector2d& cp = m.capture_point_m;
    const double out_front = cp.x() - m.front_m;
    const double out_side = std::max(cp.y() - m.left_m, m.right_m - cp.y());
    if (out_front < out_side || out_front < m.back_m - cp.x()) return;
    // The foot farther from the capture point steps (from soles side by
    // side, the one on the other side; from a stagger, the one behind):
    // the other bears the robot as it tips.
    const double d_left = (to_heading(m.sole_W[0].head<2>()) - cp).norm();
    const double d_right = (to_heading(m.sole_W[1].head<2>()) - cp).norm();
    foot = d_right >= d_left ? planner::Side::kRight : planner::Side::kLeft;
    stepping = true;
    descending = false;
    start_s = t;
    const Eigen::Isometry3d& X_WSwing = SolePose(*arena, r, foot);
    lift_off_W = X_WSwing.translation();
    yaw_rad = Yaw(X_WSwing.linear());
    target_W = lift_off_W.head<2>();
    // The stance leg holds what the balance last commanded.
    stance_goal = servo.goal();
    RecoveryStepRecord record;
    record.at_s = t;
    record.foot = foot;
    record.capture_point_m = cp;
    record.capture_margin_m = m.capture_margin_m;
    steps.push_back(record);
  }

  const double tilt = std::acos(std::clamp(s.X_WB.linear()(2, 2), -1.0, 1.0));
  if (tilt > kUprightTilt_rad) {
    steps.back().status = "fell";  // past saving: the last goals stand
    stepping = false;
    return;
  }
  const double tau = t - start_s;
  const planner::Side stance = planner::Other(foot);
  const Eigen::Isometry3d& X_WStance = SolePose(*arena, r, stance);
  const Eigen::Isometry3d& X_WSwing = SolePose(*arena, r, foot);
  // Landed: on the floor once the swing is over (or at the latest kMaxStep_s).
  const bool landed = descending && (m.on_floor[foot == planner::Side::kLeft ? 0 : 1] || tau > kMaxStep_s);

  if (!descending) {
    // Where the capture point will be at the landing: it runs from the
    // centre of pressure, at the stance sole's nearest point.
    const planner::SoleFootprint fs = planner::FootprintOf(model, stance);
    const Eigen::Vector3d xi_S =
        X_WStance.inverse() * Eigen::Vector3d(capture_W.x(), capture_W.y(), X_WStance.translation().z());
    const Eigen::Vector3d p_S(std::clamp(xi_S.x(), fs.back_m, fs.front_m),
                              std::clamp(xi_S.y(), fs.right_m, fs.left_m), 0.0);
    const Eigen::Vector2d cop_W = (X_WStance * p_S).head<2>();
    const double omega = std::sqrt(arena->def().physics.gravity_m_s2 / std::max(m.com_height_m, 0.05));
    const double remaining_s = std::max(kLanding_s - tau, 0.0);
    const Eigen::Vector2d predicted_W = cop_W + (capture_W - cop_W) * std::exp(omega * remaining_s);
    // Within the leg's reach from the stance sole, in the start heading.
    const Eigen::Vector2d stance_h = to_heading(X_WStance.translation().head<2>());
    Eigen::Vector2d rel = to_heading(predicted_W) - stance_h;
    rel.x() += rel.x() >= 0.0 ? kAim_m : -kAim_m;
    rel.x() = std::clamp(rel.x(), -kMaxBack_m, kMaxForward_m);
    rel.y() = foot == planner::Side::kLeft ? std::clamp(rel.y(), kMinWidth_m, kMaxWidth_m)
                                           : std::clamp(rel.y(), -kMaxWidth_m, -kMinWidth_m);
    target_W = to_world(stance_h + rel);
    descending = tau >= kSwing_s;
  }

  // The swing sole's goal: level, at its own heading, on its path; at the
  // landing, flat where it is.
  Eigen::Vector2d xy = X_WSwing.translation().head<2>();
  double z = *floor_z_m;
  if (descending && !landed) {
    xy = target_W;
    z = *floor_z_m - kPress_m;
  } else if (!descending) {
    const double u = std::clamp(tau / kSwing_s, 0.0, 1.0), w = u * u * (3.0 - 2.0 * u);
    xy = lift_off_W.head<2>() + w * (target_W - lift_off_W.head<2>());
    z = *floor_z_m + kLift_m * std::sin(std::numbers::pi * std::min(1.0, u / kDownAt));
  }
  Eigen::Isometry3d X_WTarget = Eigen::Isometry3d::Identity();
  X_WTarget.linear() = YawRotation(yaw_rad);
  X_WTarget.translation() = Eigen::Vector3d(xy.x(), xy.y(), z);

  Eigen::VectorXd q = servo.goal();
  for (int d : model.limb(planner::LegOf(stance)).dofs) q[d] = stance_goal[d];
  q = SwingLegIk(model, s.X_WB, q, foot, X_WTarget);
  const Eigen::VectorXd setpoint = servo.Setpoint(t);
  for (int d : leg_dofs) {
    if (model.dof_joint(d).mimic_dof >= 0) continue;
    max_step_ratio = std::max(max_step_ratio, std::abs(q[d] - setpoint[d]) / (servo.limit_rad_s()[d] * tick_s));
  }
  if (!landed) {
    // One tick's goal as a trajectory: the balance keeps out of the legs.
    robots::JointTrajectory tr;
    tr.t_start_s = NextTick(t, tick_s);
    tr.tick_s = tick_s;
    tr.dofs = leg_dofs;
    Eigen::VectorXd sample(static_cast<Eigen::Index>(leg_dofs.size()));
    for (size_t i = 0; i < leg_dofs.size(); ++i) sample[static_cast<Eigen::Index>(i)] = q[leg_dofs[i]];
    tr.samples.push_back(sample);
    arena->CommandTrajectory(r, std::move(tr));
    return;
  }
  Settle(arena, r, q);
  RecoveryStepRecord& record = steps.back();
  record.status = "landed";
  record.landed_at_s = t;
  record.landed_W = X_WSwing.translation();
  record.capture_from_sole_m = m.capture_point_m - to_heading(X_WSwing.translation().head<2>());
  stepping = false;
  quiet_until_s = t + kQuiet_s;
}

}  // namespace naobox::scenarios
