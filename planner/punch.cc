#include "naobox/planner/punch.h"

#include "dof_vectors.h"
#include "ik_step.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "naobox/planner/collision.h"
#include "naobox/planner/feature_waypoints.h"
#include "naobox/planner/time_optimal.h"
#include "naobox/robots/kinematics.h"

namespace naobox::planner {
namespace {

// Index of the limb dof whose child link starts the striking part: ElbowRoll
// (arms: the forearm follows) and KneePitch (legs: the shin follows).
constexpr size_t kStrikingDofIndex = 3;

// Residual distances are looked for this far; beyond it the residual reads
// as this value (the limb is nowhere near the target). Only asked for once a
// path ends: a distance query over every link pair costs ~20x a contact query.
constexpr double kResidualHorizon_m = 1.0;

// Radius of a sphere about the shape's centre that holds the shape.
double BoundingRadius(const robots::Shape& s) {
  switch (s.type) {
    case robots::ShapeType::kBox: return 0.5 * s.box_size_m.norm();
    case robots::ShapeType::kSphere: return s.radius_m;
    case robots::ShapeType::kCylinder: return std::hypot(s.radius_m, 0.5 * s.length_m);
  }
  return 0.0;
}

using internal::Contains;
using internal::Select;

std::vector<int> WithShapes(const robots::RobotModel& model, const std::vector<int>& links) {
  std::vector<int> out;
  for (int l : links) {
    if (!model.link(l).collisions.empty()) out.push_back(l);
  }
  return out;
}

std::string Fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// The contacts of one configuration, in the plan's terms.
struct ContactState {
  bool target = false;   // an attacking link touches the target link
  int obstacle = -1;     // a limb link touches this non-target link (-1: none)
};

// The contacts after a step.
ContactState Classify(const CollisionScene& scene, const std::vector<int>& attacking, int target) {
  const CollisionScene::Touching t = scene.TouchingLinks(target, attacking);
  ContactState out;
  out.target = t.target;
  out.obstacle = t.other;
  return out;
}

// The signed distance from the attacking links to the target, capped at the
// horizon: the target's pairs only (a distance query over every pair costs
// ~200 contact queries), and only where a path ends.
double Residual(const CollisionScene& scene, const std::vector<int>& attacking, int target) {
  return scene.Distance(target, attacking, kResidualHorizon_m);
}

bool IsArc(PunchKind kind) { return kind == PunchKind::kHook || kind == PunchKind::kUppercut; }

// A hook's or an uppercut's path: from the fist p0, the quadratic Bezier
// curve to the entry point p1 - kEntryDepth_m e that arrives there along the
// unit direction e (its control point kControlFraction of its chord back
// along e), then straight on along e through the target p1 and beyond (the
// path runs on until the limb touches the target); by arc length s from p0.
// The straight run in is longer than the head's radius (0.06 m) or the
// torso's half-depth: the blow lands along e, not on the curve.
class ArcPath {
 public:
  ArcPath(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& e)
      : p1_(p1 - kEntryDepth_m * e), e_(e) {
    const Eigen::Vector3d c = p1_ - kControlFraction * (p1_ - p0).norm() * e;
    points_.reserve(kSamples + 1);
    lengths_.reserve(kSamples + 1);
    for (int i = 0; i <= kSamples; ++i) {
      const double u = static_cast<double>(i) / kSamples;
      points_.push_back((1 - u) * (1 - u) * p0 + 2 * u * (1 - u) * c + u * u * p1_);
      lengths_.push_back(i == 0 ? 0.0 : lengths_.back() + (points_[i] - points_[i - 1]).norm());
    }
  }
  double length() const { return lengths_.back(); }
  Eigen::Vector3d At(double s) const {
    if (s >= length()) return p1_ + e_ * (s - length());
    const size_t i = Segment(s);
    const double f = (s - lengths_[i]) / (lengths_[i + 1] - lengths_[i]);
    return points_[i] + f * (points_[i + 1] - points_[i]);
  }
  // The direction of travel at s (unit).
  Eigen::Vector3d Tangent(double s) const {
    if (s >= length()) return e_;
    const size_t i = Segment(s);
    return (points_[i + 1] - points_[i]).normalized();
  }

 private:
  // 0.5: the fist starts off the chord by about as much as it arrives off it.
  static constexpr double kControlFraction = 0.5;
  static constexpr double kEntryDepth_m = 0.08;
  // Samples of the curve: 0.5 mm apart on a 0.1 m punch, the IK step.
  static constexpr int kSamples = 200;
  size_t Segment(double s) const {
    const auto it = std::upper_bound(lengths_.begin(), lengths_.end(), s);
    return std::min(static_cast<size_t>(it - lengths_.begin()) - 1, lengths_.size() - 2);
  }
  Eigen::Vector3d p1_, e_;
  std::vector<Eigen::Vector3d> points_;
  std::vector<double> lengths_;
};

// The path of a hook or an uppercut from the fist at p to the target: it
// arrives off the chord by `angle_rad`, the hook turned inwards about the
// vertical (it comes round from the side of the limb's first joint,
// `shoulder`, off the attacker's root, `root`), the uppercut turned upwards
// about the horizontal across the chord (it rises into the target).
ArcPath KindArc(PunchKind kind, const Eigen::Vector3d& p, const Eigen::Vector3d& target, double angle_rad,
                const Eigen::Vector3d& root, const Eigen::Vector3d& shoulder) {
  const Eigen::Vector3d c = (target - p).normalized();
  Eigen::Vector3d axis;
  if (kind == PunchKind::kHook) {
    // The limb's side is where the shoulder stands off the chord's vertical
    // plane; a turn about +z by +angle swings a forward arrival to the left,
    // inwards for a right hook.
    const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(c);
    axis = Eigen::Vector3d::UnitZ() * (side.dot(shoulder - root) < 0.0 ? 1.0 : -1.0);
  } else {
    // About c x z the chord turns upwards for a positive angle (a vertical
    // chord: about +y, an upright punch has no uppercut).
    axis = Eigen::Vector3d::UnitZ().cross(c);
    axis = axis.squaredNorm() > 1e-12 ? Eigen::Vector3d(-axis.normalized()) : Eigen::Vector3d::UnitY();
  }
  return ArcPath(p, target, Eigen::AngleAxisd(angle_rad, axis) * c);
}

// An arc's step: towards the path's point one step on, at most this many
// steps long when the fist lags behind it (IK near a limit).
constexpr double kArcMaxStepRatio = 3.0;
// An adaptive IK step is stable when the striking point lands within this
// fraction of the step of where it was sent (the linearisation holds), and
// no joint moves more than this in it (the raw path stays fine in joint space).
constexpr double kAdaptiveStepTolerance = 0.1;
constexpr double kAdaptiveJointStep_rad = 0.1;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

int TargetLink(const robots::RobotModel& model, Target target) {
  return target == Target::kHead ? model.limb(robots::LimbId::kHead).tip_link : 0;
}

Eigen::Vector3d TargetCentroid(const robots::RobotModel& model, const robots::Kinematics& kin,
                               int link) {
  const robots::Link& l = model.link(link);
  const Eigen::Isometry3d& X_WL = kin.X_WL[static_cast<size_t>(link)];
  if (l.collisions.empty()) return X_WL * l.p_LCom;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const robots::Shape& s : l.collisions) sum += X_WL * s.X_LS.translation();
  return sum / static_cast<double>(l.collisions.size());
}

std::vector<int> AttackingLinks(const robots::RobotModel& model, robots::LimbId limb) {
  const robots::Limb& l = model.limb(limb);
  if (l.dofs.size() <= kStrikingDofIndex) return {l.tip_link};
  const int first = model.dof_joint(l.dofs[kStrikingDofIndex]).child_link;
  // Links are depth-first: the striking part is `first` and the limb links after it.
  std::vector<int> out;
  for (int link : l.links) {
    if (link >= first) out.push_back(link);
  }
  return out;
}

std::vector<Segment> ForearmSegments(const robots::RobotModel& model,
                                     const robots::Kinematics& kin) {
  std::vector<Segment> out;
  for (robots::LimbId id : {robots::LimbId::kLArm, robots::LimbId::kRArm}) {
    const robots::Limb& l = model.limb(id);
    if (l.dofs.size() <= kStrikingDofIndex) continue;
    const int forearm = model.dof_joint(l.dofs[kStrikingDofIndex]).child_link;
    out.push_back({kin.X_WL[static_cast<size_t>(forearm)].translation(),
                   kin.X_WL[static_cast<size_t>(l.tip_link)].translation()});
  }
  return out;
}

namespace {

// PlanPunch, or (check_only) its checks before planning: a plan whose status
// is kReachedTarget when they pass.
PunchPlan PlanOrCheck(const robots::RobotModel& attacker, const Eigen::Isometry3d& X_WB,
                      const Eigen::VectorXd& q_start, const OpponentGeometry& opponent,
                      const PunchRequest& request, bool check_only) {
  PunchPlan plan;
  plan.trajectory.tick_s = request.tick_s;
  auto invalid = [&plan](const std::string& why) {
    plan.status = PlanStatus::kInvalidRequest;
    plan.message = why;
    return plan;
  };
  // Broken callers get a status too: the scenario layer turns it into a message.
  if (q_start.size() != attacker.num_dofs()) {
    return invalid("start configuration has " + std::to_string(q_start.size()) + " values, the model " +
                   std::to_string(attacker.num_dofs()) + " dofs");
  }
  if (opponent.model == nullptr) return invalid("no opponent model");
  if (opponent.q.size() != opponent.model->num_dofs()) {
    return invalid("opponent configuration has " + std::to_string(opponent.q.size()) +
                   " values, its model " + std::to_string(opponent.model->num_dofs()) + " dofs");
  }
  if (!(request.step_m > 0.0) || request.max_iterations <= 0 || !(request.tick_s > 0.0) ||
      !(request.max_step_deg > 0.0) || !(request.feature_check_resolution_rad > 0.0) ||
      request.follow_through_m < 0.0 || !(request.bezier_duration_scale > 0.0) ||
      request.feature_clearance_m < 0.0) {
    return invalid("step_m, max_iterations, tick_s, max_step_deg, feature_check_resolution_rad and "
                   "bezier_duration_scale must be positive, follow_through_m and feature_clearance_m "
                   "not negative");
  }
  if (IsArc(request.kind) && request.planner != PathPlanner::kStraight) {
    return invalid("kind " + std::string(PunchKindName(request.kind)) +
                   " is an arc of its own: it goes with planner straight, not " +
                   std::string(PathPlannerName(request.planner)));
  }
  if (IsArc(request.kind) && !(request.arc_angle_deg > 0.0 && request.arc_angle_deg <= 90.0)) {
    return invalid("arc_angle_deg must lie in (0, 90] (how far off the straight line the fist arrives)");
  }
  if (request.speed_limit_rad_s.size() != 0 &&
      (request.speed_limit_rad_s.size() != attacker.num_dofs() || !(request.speed_limit_rad_s.array() > 0.0).all())) {
    return invalid("speed_limit_rad_s must be empty or hold one positive limit per dof (" +
                   std::to_string(attacker.num_dofs()) + ")");
  }
  if (!(request.adaptive_step_max_m >= 0.0 && request.adaptive_step_max_m <= 0.05)) {
    return invalid("adaptive_step_max_m must lie in [0, 0.05] m (0: the fixed step)");
  }
  if (request.torque_limit_n_m.size() != 0 &&
      (request.torque_limit_n_m.size() != attacker.num_dofs() || !(request.torque_limit_n_m.array() > 0.0).all())) {
    return invalid("torque_limit_n_m must be empty or hold one positive limit per dof (" +
                   std::to_string(attacker.num_dofs()) + ")");
  }
  const robots::Limb& limb = attacker.limb(request.limb);
  if (limb.dofs.empty() || limb.tip_link < 0) {
    return invalid("limb " + std::string(limb.name) + " has no dofs or no striking frame");
  }
  const robots::RobotModel& defender = *opponent.model;
  plan.trajectory.dofs = limb.dofs;
  plan.attacking_links = WithShapes(attacker, AttackingLinks(attacker, request.limb));
  plan.limb_links = WithShapes(attacker, limb.links);
  plan.target_link = TargetLink(defender, request.target);

  robots::Kinematics defender_kin;
  robots::ForwardKinematics(defender, opponent.X_WB, opponent.q, &defender_kin);
  plan.target_point_W = TargetCentroid(defender, defender_kin, plan.target_link);
  const std::vector<Segment> forearms = ForearmSegments(defender, defender_kin);

  robots::Kinematics kin;
  Eigen::VectorXd q = q_start;
  robots::ForwardKinematics(attacker, X_WB, q, &kin);
  Eigen::Vector3d p = StrikingPoint(attacker, kin, request.limb);
  plan.attack_direction_W = (plan.target_point_W - p).normalized();
  plan.contact_point_W = p;

  // Certainly out of reach: the limb's reach plus the striking part's size
  // around the tip frame cannot bridge the gap to the target's bounding sphere.
  {
    const Eigen::Vector3d p_root = kin.p_WJ[static_cast<size_t>(limb.dofs.front())];
    double tip_extent = 0.0;
    const int last = attacker.dof_joint(limb.dofs.back()).child_link;
    for (int link : limb.links) {
      if (link < last) continue;
      for (const robots::Shape& s : attacker.link(link).collisions) {
        const Eigen::Vector3d c = kin.X_WL[static_cast<size_t>(link)] * s.X_LS.translation();
        tip_extent = std::max(tip_extent, (c - p).norm() + BoundingRadius(s));
      }
    }
    double target_radius = 0.0;
    for (const robots::Shape& s : defender.link(plan.target_link).collisions) {
      const Eigen::Vector3d c = defender_kin.X_WL[static_cast<size_t>(plan.target_link)] * s.X_LS.translation();
      target_radius = std::max(target_radius, (c - plan.target_point_W).norm() + BoundingRadius(s));
    }
    const double gap = (plan.target_point_W - p_root).norm() - target_radius;
    const double reach = LimbLengthBound(attacker, request.limb) + tip_extent;
    if (gap > reach) {
      plan.status = PlanStatus::kUnreachable;
      plan.message = "target " + defender.link(plan.target_link).name + " is " + Fmt(gap) +
                     " m from the limb's first joint, beyond the most the limb can reach, " + Fmt(reach) +
                     " m (its segments end to end, " + Fmt(LimbLengthBound(attacker, request.limb)) +
                     " m, plus the tip's collision shapes around its frame)";
      plan.residual_m = gap - reach;
      plan.raw_waypoints.push_back(q);
      return plan;
    }
  }
  if (check_only) {
    plan.status = PlanStatus::kReachedTarget;
    return plan;
  }
  if (request.planner == PathPlanner::kSwing) {
    PlanSwing(attacker, X_WB, q_start, opponent, request, &plan);
    return plan;
  }

  CollisionScene scene(attacker, plan.limb_links, defender, opponent.X_WB, opponent.q);
  scene.SetMoving(kin);
  plan.raw_waypoints.push_back(q);
  ContactState contact = Classify(scene, plan.attacking_links, plan.target_link);
  if (request.planner == PathPlanner::kRrtConnect) {
    // RRT-Connect replaces the raw waypoints, ending at first contact
    // (rrt_connect.h); the loop below then stops at once on that contact
    // and the pipeline times the path as any other.
    PlanRrtConnect(attacker, X_WB, q_start, opponent, request, &plan);
    if (plan.status != PlanStatus::kReachedTarget || plan.raw_waypoints.empty()) return plan;
    q = plan.raw_waypoints.back();
    robots::ForwardKinematics(attacker, X_WB, q, &kin);
    p = StrikingPoint(attacker, kin, request.limb);
    scene.SetMoving(kin);
    contact = Classify(scene, plan.attacking_links, plan.target_link);
  }
  const SlicePlane axes = SlicePlane::Through(p, plan.attack_direction_W);
  std::optional<ArcPath> arc;
  double arc_s = 0.0;  // how far along the arc the path has gone
  if (IsArc(request.kind)) {
    arc.emplace(KindArc(request.kind, p, plan.target_point_W, request.arc_angle_deg * std::numbers::pi / 180.0,
                        X_WB.translation(),
                        kin.p_WJ[static_cast<size_t>(limb.dofs.front())]));
  }
  // An IK step changes the limb's dofs and those that mimic them: when no
  // dof outside the limb follows one inside, only the limb's links move.
  bool limb_moves_alone = true;
  for (int d = 0; d < attacker.num_dofs(); ++d) {
    const int master = attacker.dof_joint(d).mimic_dof;
    if (master >= 0 && Contains(limb.dofs, master) && !Contains(limb.dofs, d)) limb_moves_alone = false;
  }
  int stalled = 0;
  bool done = false;
  // Adaptive steps (straight and potential-field paths, not the arcs, whose
  // parameter advances by the fixed step): the last accepted step length.
  const bool adaptive = request.adaptive_step_max_m > request.step_m && !arc;
  double adaptive_step = request.adaptive_step_max_m;
  for (int it = 0; !done; ++it) {
    if (contact.obstacle >= 0 && plan.blocking_link < 0) {
      plan.blocking_link = contact.obstacle;
      plan.blocked_at_waypoint = static_cast<int>(plan.raw_waypoints.size()) - 1;
    }
    if (contact.target) {
      plan.status = PlanStatus::kReachedTarget;
      break;
    }
    if (contact.obstacle >= 0 && request.stop_at_obstacle) {
      plan.status = PlanStatus::kBlocked;
      plan.message = "blocked by " + defender.link(contact.obstacle).name;
      break;
    }
    if (it >= request.max_iterations) {
      plan.status = PlanStatus::kIterationCap;
      plan.message = "no contact after " + std::to_string(it) + " iterations";
      break;
    }
    const Eigen::Vector3d diff = plan.target_point_W - p;
    const double distance = diff.norm();
    // The step length: the report's fixed step, or (adaptive) the largest
    // that the clearance to the defender allows and the IK follows.
    double step = request.step_m;
    if (adaptive) {
      const std::vector<LinkContact> near = scene.Contacts(request.adaptive_step_max_m + kTouchDistance_m);
      const double clearance = near.empty() ? kInfinity : near.front().distance_m - kTouchDistance_m;
      step = std::clamp(std::min(2.0 * adaptive_step, clearance), request.step_m, request.adaptive_step_max_m);
    }
    Eigen::Vector3d dp_W;
    if (arc) {
      arc_s += request.step_m;
      dp_W = arc->At(arc_s) - p;
      const double max_step = kArcMaxStepRatio * request.step_m;
      if (dp_W.norm() > max_step) dp_W *= max_step / dp_W.norm();
    } else if (request.planner == PathPlanner::kStraight) {
      dp_W = diff / distance * step;  // eqs. 4-10
    } else {
      const Eigen::Vector3d& a = plan.attack_direction_W;
      SlicePlane slice = axes;
      slice.origin_W = p;
      const std::vector<Eigen::Vector2d> obstacles =
          ObstaclePoints(slice, forearms, request.potential_field.window_behind_m,
                         request.potential_field.window_ahead_m);
      const FieldForce f = PotentialFieldForce(request.potential_field, Eigen::Vector2d::Zero(),
                                               slice.Project(plan.target_point_W), obstacles,
                                               request.step_m);
      // The depth step of eq. 9 plus the lateral step of eqs. 12-13.
      dp_W = (a * (a.dot(diff) / distance) + slice.e1_W * f.direction.x() +
              slice.e2_W * f.direction.y()) * step;
    }
    auto ik_step = [&](const Eigen::Vector3d& dp, Eigen::VectorXd* q_io, robots::Kinematics* kin_io) {
      internal::IkStepInPlace(attacker, *kin_io, request.limb, dp, request.ik, q_io);
      if (limb_moves_alone) {
        robots::ForwardKinematicsOfLinks(attacker, *q_io, limb.links, kin_io);
      } else {
        robots::ForwardKinematics(attacker, X_WB, *q_io, kin_io);
      }
    };
    if (adaptive) {
      // The report's suggestion (section V): try a large step and halve it
      // until the inverse Jacobian is stable there, i.e. the step lands the
      // striking point within kAdaptiveStepTolerance of where it was sent
      // and moves no joint more than kAdaptiveJointStep_rad.
      for (;;) {
        Eigen::VectorXd q_try = q;
        robots::Kinematics kin_try = kin;
        ik_step(dp_W, &q_try, &kin_try);
        const Eigen::Vector3d moved = StrikingPoint(attacker, kin_try, request.limb) - p;
        const bool stable = (moved - dp_W).norm() <= kAdaptiveStepTolerance * dp_W.norm() &&
                            (q_try - q).cwiseAbs().maxCoeff() <= kAdaptiveJointStep_rad;
        if (stable || step <= request.step_m) {
          q = std::move(q_try);
          kin = std::move(kin_try);
          break;
        }
        const double shorter = std::max(request.step_m, 0.5 * step);
        dp_W *= shorter / step;
        step = shorter;
      }
      adaptive_step = step;
    } else {
      ik_step(dp_W, &q, &kin);
    }
    const Eigen::Vector3d p_next = StrikingPoint(attacker, kin, request.limb);
    stalled = (p_next - p).norm() < kStuckFraction * step ? stalled + 1 : 0;
    p = p_next;
    plan.raw_waypoints.push_back(q);
    plan.iterations = it + 1;
    scene.SetMoving(kin);
    contact = Classify(scene, plan.attacking_links, plan.target_link);
    if (stalled >= kStuckIterations && !contact.target && contact.obstacle < 0) {
      plan.status = PlanStatus::kIkStuck;
      plan.message = "the striking point stopped moving after " + std::to_string(plan.iterations) +
                     " iterations (joint limits or a singularity), " +
                     Fmt(Residual(scene, plan.attacking_links, plan.target_link)) +
                     " m from the target";
      done = true;
    }
  }
  plan.residual_m = Residual(scene, plan.attacking_links, plan.target_link);
  plan.contact_point_W = p;
  if (arc) plan.attack_direction_W = arc->Tangent(arc_s);
  if (!plan.ok()) return plan;

  // Feature waypoints: the target, and for a blocked plan the link it ends
  // on, are where the strike is meant to land.
  std::vector<int> allowed{plan.target_link};
  if (plan.status == PlanStatus::kBlocked) allowed.push_back(plan.blocking_link);
  const JointMoveChecker checker(attacker, X_WB, &scene, allowed, request.feature_check_resolution_rad,
                                 request.feature_clearance_m);
  plan.feature_indices = ExtractFeatureWaypoints(plan.raw_waypoints, checker);
  for (int i : plan.feature_indices) plan.feature_waypoints.push_back(plan.raw_waypoints[static_cast<size_t>(i)]);

  // Hit through the target (not for raw timing): the striking segment is
  // extended in joint space past the contact waypoint by the joint change
  // that moves the fist follow_through_m at the segment's mean rate, which
  // carries the fist on along its direction of motion at contact. (IK steps
  // along the attack direction were tried: at full reach they turn sideways
  // and the fist missed the head.)
  if (request.timing != Timing::kNone && request.follow_through_m > 0.0 &&
      plan.feature_waypoints.size() >= 2) {
    const Eigen::VectorXd& last = plan.feature_waypoints.back();
    const Eigen::VectorXd& before = plan.feature_waypoints[plan.feature_waypoints.size() - 2];
    robots::Kinematics kin_before;
    robots::ForwardKinematics(attacker, X_WB, before, &kin_before);
    const double fist_move = (p - StrikingPoint(attacker, kin_before, request.limb)).norm();
    if (fist_move > 0.0) {
      Eigen::VectorXd q_ft = last + (last - before) * (request.follow_through_m / fist_move);
      q_ft = robots::ClampToLimits(attacker, q_ft);
      robots::ApplyMimic(attacker, &q_ft);
      plan.follow_through.push_back(q_ft);
    }
  }

  TimingDef timing;
  timing.tick_s = request.tick_s;
  timing.max_step_rad = request.max_step_deg * std::numbers::pi / 180.0;
  timing.joint_max_step_rad =
      StepLimits(attacker, request.tick_s, request.max_step_deg, request.speed_limit_rad_s, limb.dofs);
  timing.bezier_duration_scale = request.bezier_duration_scale;
  std::vector<Eigen::VectorXd> limb_path;
  if (request.timing == Timing::kNone) {
    for (const auto& w : plan.raw_waypoints) limb_path.push_back(Select(w, limb.dofs));
    plan.trajectory.samples = WaypointSamples(limb_path, timing);
  } else {
    std::vector<Eigen::VectorXd> waypoints = plan.feature_waypoints;
    std::vector<CurveType> curves(waypoints.size() > 1 ? waypoints.size() - 1 : 0, request.curve);
    if (!curves.empty()) curves.back() = request.last_curve;
    for (size_t i = 0; i < curves.size() && i < request.segment_curves.size(); ++i) {
      curves[i] = request.segment_curves[i];
    }
    if (!plan.follow_through.empty() && waypoints.size() >= 2) {
      // Extend the striking segment to the follow-through end when that move
      // is free; else strike to the contact and follow through on a segment
      // of its own.
      const Eigen::VectorXd& before = waypoints[waypoints.size() - 2];
      if (checker(before, plan.follow_through.back())) {
        waypoints.back() = plan.follow_through.back();
      } else {
        waypoints.push_back(plan.follow_through.back());
        curves.push_back(curves.back());
      }
    }
    for (auto& w : waypoints) w = Select(w, limb.dofs);
    if (request.timing == Timing::kTimeOptimal) {
      TimeOptimalDef topp;
      topp.tick_s = request.tick_s;
      topp.speed_limit_rad_s = timing.joint_max_step_rad / request.tick_s;
      Eigen::VectorXd speed_per_dof = Eigen::VectorXd::Zero(attacker.num_dofs());
      for (size_t k = 0; k < limb.dofs.size(); ++k) speed_per_dof[limb.dofs[k]] = topp.speed_limit_rad_s[static_cast<Eigen::Index>(k)];
      topp.torque_limit_n_m = AvailableTorque(attacker, request.limb, request.torque_limit_n_m, speed_per_dof);
      TimeOptimalTiming timed = TimeOptimalSamples(attacker, X_WB, q_start, request.limb, waypoints, topp);
      if (!timed.ok) {
        plan.status = PlanStatus::kInvalidRequest;
        plan.message = timed.message;
        return plan;
      }
      plan.trajectory.samples = std::move(timed.samples);
    } else {
      plan.trajectory.samples = BezierSamples(waypoints, curves, timing);
    }
  }
  // The retract goes back the way the strike came, through its feature
  // waypoints in reverse: each of those moves was checked clear of the
  // defender (a straight line home could clip the guard it went round).
  plan.retract_start = plan.trajectory.samples.size();
  if (request.retract && !plan.trajectory.samples.empty() && plan.feature_waypoints.size() >= 2) {
    std::vector<Eigen::VectorXd> back{plan.trajectory.samples.back()};
    for (size_t i = plan.feature_waypoints.size() - 1; i-- > 0;) {
      back.push_back(Select(plan.feature_waypoints[i], limb.dofs));
    }
    std::vector<Eigen::VectorXd> samples =
        BezierSamples(back, std::vector<CurveType>(back.size() - 1, CurveType::kA), timing);
    plan.trajectory.samples.insert(plan.trajectory.samples.end(), samples.begin() + 1, samples.end());
  }
  return plan;
}

}  // namespace

PunchPlan PlanPunch(const robots::RobotModel& attacker, const Eigen::Isometry3d& X_WB,
                    const Eigen::VectorXd& q_start, const OpponentGeometry& opponent,
                    const PunchRequest& request) {
  return PlanOrCheck(attacker, X_WB, q_start, opponent, request, false);
}

std::optional<PunchPlan> CheckPunch(const robots::RobotModel& attacker, const Eigen::Isometry3d& X_WB,
                                    const Eigen::VectorXd& q_start, const OpponentGeometry& opponent,
                                    const PunchRequest& request) {
  PunchPlan plan = PlanOrCheck(attacker, X_WB, q_start, opponent, request, true);
  if (plan.status == PlanStatus::kReachedTarget) return std::nullopt;
  return plan;
}

}  // namespace naobox::planner
