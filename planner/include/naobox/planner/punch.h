// The report's punch pipeline (section III) as one pure function: from the
// attacker's model and start configuration, the defender's geometry and a
// request, to a plan: a path of IK waypoints (straight line or potential
// field), its feature waypoints, and joint goals at servo ticks. The planner
// never steps physics; its collision checks use the physics' own shapes.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naobox/planner/ik.h"
#include "naobox/planner/potential_field.h"
#include "naobox/planner/rrt_connect.h"
#include "naobox/planner/swing.h"
#include "naobox/planner/timing.h"
#include "naobox/robots/robot_model.h"
#include "naobox/robots/trajectory.h"

namespace naobox::planner {

enum class Target {
  kHead,   // the defender's head link (the Head limb's tip)
  kTorso,  // the defender's root link
};
enum class PathPlanner {
  kStraight,        // eqs. 4-10: straight Cartesian steps towards the target centroid
  kPotentialField,  // eqs. 11-13: the same depth step, lateral steps from the field
  kSwing,           // every joint at its speed limit through a momentum-chosen posture (swing.h)
  kRrtConnect,      // RRT-Connect in the limb's joint space to IK goals, shortcut (rrt_connect.h)
};
// The punch's path shape, boxing's four punches. Jab and cross are the
// straight punches (by convention the lead and the rear hand; either hand
// throws either): the path planner's own path. Hook and uppercut are curves
// from the fist to the target centroid that arrive PunchRequest::arc_angle_deg
// off the straight line: the hook turned inwards in the horizontal plane (the
// fist swings out to the punching arm's side and comes round the guard), the
// uppercut turned upwards in the vertical plane (the fist dips and rises
// into the target).
enum class PunchKind { kJab, kCross, kHook, kUppercut };
enum class Timing {
  kNone,    // one raw waypoint per servo tick (the report's unaccelerated punches)
  kBezier,  // feature waypoints joined by Bezier time-scaling curves
  // The feature waypoints timed as fast as every joint's speed and torque
  // limits allow (TOPP-RA, time_optimal.h): at rest at the inner waypoints,
  // the strike arriving at the fastest feasible speed.
  kTimeOptimal,
};

struct PunchRequest {
  robots::LimbId limb = robots::LimbId::kRArm;
  Target target = Target::kHead;
  PathPlanner planner = PathPlanner::kStraight;
  // Hook and uppercut take the straight planner's IK steps along their arc.
  PunchKind kind = PunchKind::kJab;
  // How far off the straight line a hook or an uppercut arrives (deg). At
  // 45 a right hook cannot reach round to the head at 0.26 m: the arm's
  // reach runs out (docs/planner.md, "The repertoire").
  double arc_angle_deg = 30.0;
  // Bezier, as the scenario format's default: raw timing is the report's
  // literal execution, one tiny step per tick (a push, not a blow).
  Timing timing = Timing::kBezier;

  // Path (the report's values).
  double step_m = 0.0005;    // Cartesian step per iteration (the report's jacobianStepSize)
  // The report's proposed improvement (section V): when above step_m, each
  // iteration tries a step up to twice the last one (at most this long, m,
  // and no longer than the clearance to the defender) and halves it, down to
  // step_m, until the inverse Jacobian is stable there (the step lands the
  // striking point within 10% of where it was sent and moves no joint more
  // than 0.1 rad). Straight and potential-field paths; 0: the fixed step.
  double adaptive_step_max_m = 0.0;
  int max_iterations = 5000; // the report's iteration cap
  IkOptions ik;
  PotentialFieldDef potential_field;
  // A contact of the limb with a defender link other than the target ends the
  // path there with status kBlocked: the physics will stop the fist at that
  // link. false: the path goes on through it, as the report's planner (which
  // only looked for the target) did; the first such contact is still reported.
  bool stop_at_obstacle = true;

  // Feature waypoints: joint-space moves are checked at this resolution (no
  // dof changes more than this between checked configurations; 0.005 rad
  // moves a point 0.22 m from the shoulder by at most 1.1 mm per joint).
  double feature_check_resolution_rad = 0.005;
  // ... and must keep this far from the defender's links other than the
  // target (m). The report's check is contact only (0); executed at speed,
  // the arm strays from the joint-space line by a few millimetres (servo lag
  // and torque limits differ per joint).
  double feature_clearance_m = 0.005;

  // Bezier timing: the curve of every segment but the last, and of the last
  // one (the strike). The report's sentence read literally is B then A (the
  // fist slows at impact); B everywhere keeps it fast at impact but stops
  // dead at every intermediate waypoint (a B segment ends at the limit, the
  // next starts from rest), which in physics back-drives the shoulder past
  // the servo limit. A then B (the report's labels swapped) measured best:
  // docs/planner.md compares the three in physics.
  CurveType curve = CurveType::kA;
  CurveType last_curve = CurveType::kB;
  // Per segment, overriding the two above where given (segment i joins
  // feature waypoints i and i + 1; segments past the list's end keep them).
  std::vector<CurveType> segment_curves;
  double bezier_duration_scale = 1.0;  // see TimingDef

  // Hit through the target (Bezier and time-optimal timing): the striking segment ends this
  // far past the first-contact waypoint, continued by IK steps along the
  // attack direction, so that the servos still drive the fist when it
  // arrives instead of settling onto the contact point (m; 0 stops at first
  // contact). Raw timing is the report's execution and ends at first contact.
  double follow_through_m = 0.01;
  // Back to the start configuration after the strike, through the feature
  // waypoints in reverse (curve A on each move, held to the servo limit): a
  // strike ends, and the limb does not lean on the opponent. false: the limb
  // holds where the strike ended.
  bool retract = true;

  // The swing planner's own settings (its timing is its own: at the limits).
  SwingDef swing;
  // The RRT-Connect planner's own settings (its raw waypoints are timed as the others').
  RrtConnectDef rrt;

  // Servo (the report's 10 degrees per 20 ms).
  double tick_s = 0.02;
  double max_step_deg = 10.0;
  // Per model dof (rad/s), overriding max_step_deg / tick_s: each joint's
  // own speed limit (the servo's). Empty: max_step_deg per tick everywhere.
  Eigen::VectorXd speed_limit_rad_s;
  // Per model dof (N m): each drive's motor torque limit (the servo's),
  // for time-optimal timing. Empty: the URDF efforts.
  Eigen::VectorXd torque_limit_n_m;
};

// The defender, held in place while the punch is planned.
struct OpponentGeometry {
  const robots::RobotModel* model = nullptr;  // not owned
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // its root link in world
  Eigen::VectorXd q;                                       // its configuration
};

enum class PlanStatus {
  kReachedTarget,   // the limb touches the target link at the last raw waypoint
  kBlocked,         // stopped at first contact with another link (stop_at_obstacle)
  kIterationCap,    // max_iterations ran out before any contact
  kIkStuck,         // the striking point stopped moving (joint limits, singularity)
  kUnreachable,     // the target lies beyond the limb's reach: nothing was planned
  kInvalidRequest,  // a request the planner cannot take (bad sizes, no such limb)
};
std::string_view PlanStatusName(PlanStatus status);

struct PunchPlan {
  PlanStatus status = PlanStatus::kInvalidRequest;
  std::string message;  // what happened, for people; empty when the target was reached
  // Signed distance from the attacking limb to the target link at the last
  // raw waypoint (<= 0 on contact), m.
  double residual_m = 0.0;
  int iterations = 0;  // planner iterations (IK steps) taken

  // Every configuration of the path (full q, every dof): the start first, one
  // per IK step, the last one at first contact (or where the planner stopped).
  std::vector<Eigen::VectorXd> raw_waypoints;
  // The feature waypoints (full q), start and last raw waypoint included, and
  // their indices into raw_waypoints. Filled for every timing.
  std::vector<Eigen::VectorXd> feature_waypoints;
  std::vector<int> feature_indices;
  // The follow-through configurations after the last raw waypoint (full q).
  std::vector<Eigen::VectorXd> follow_through;

  // Links (defender) and links (attacker) the plan is about.
  int target_link = -1;
  std::vector<int> attacking_links;  // elbow to tip: contact with the target
  std::vector<int> limb_links;       // the whole limb: contact with obstacles
  // First contact with a non-target defender link: the link and the raw
  // waypoint index (-1 when none).
  int blocking_link = -1;
  int blocked_at_waypoint = -1;

  // The trajectory: joint goals of the limb's dofs at servo ticks from the
  // plan's start (t_start_s = 0), samples[0] being the start configuration.
  // Empty unless the status is kReachedTarget or kBlocked.
  robots::JointTrajectory trajectory;
  // The first sample of the retract (samples.size() when there is none):
  // an executor that sees the blow land early can resume from the retract
  // sample nearest to where the limb is.
  size_t retract_start = 0;

  // Unit: fist to target at the start; for an arc, the path's direction
  // where it ends (at first contact), the direction the blow lands in.
  Eigen::Vector3d attack_direction_W = Eigen::Vector3d::UnitX();
  Eigen::Vector3d target_point_W = Eigen::Vector3d::Zero();       // the target centroid
  Eigen::Vector3d contact_point_W = Eigen::Vector3d::Zero();      // striking point at the last raw waypoint

  // Swing plans: the posture's score, the momentum along the attack
  // direction of the joints still driving SwingDef::drive_margin_s after the
  // first touch (base still), and the bound there (kg m/s); 0 for the other
  // planners.
  double swing_momentum_kg_m_s = 0.0;
  double swing_bound_kg_m_s = 0.0;

  bool ok() const { return status == PlanStatus::kReachedTarget || status == PlanStatus::kBlocked; }
  double duration_s() const { return trajectory.duration_s(); }
};

// Plans a punch of `request.limb` of `attacker` (root at X_WB, start
// configuration q_start) at the opponent. Expected failures are a status
// with a message, never an exception.
PunchPlan PlanPunch(const robots::RobotModel& attacker, const Eigen::Isometry3d& X_WB,
                    const Eigen::VectorXd& q_start, const OpponentGeometry& opponent,
                    const PunchRequest& request);

// PlanPunch's checks before it plans, alone (no path, no IK): the request's
// sizes and ranges, and whether the target is certainly beyond the limb's
// reach. The refusal PlanPunch would return (kInvalidRequest or
// kUnreachable, with its message), or nothing when it would plan.
std::optional<PunchPlan> CheckPunch(const robots::RobotModel& attacker, const Eigen::Isometry3d& X_WB,
                                    const Eigen::VectorXd& q_start, const OpponentGeometry& opponent,
                                    const PunchRequest& request);

// The target link and its centroid: the centre of its collision shapes
// (their mean), world.
int TargetLink(const robots::RobotModel& model, Target target);
Eigen::Vector3d TargetCentroid(const robots::RobotModel& model, const robots::Kinematics& kin,
                               int link);

// The links of `limb` that strike (the report's "from the elbow to the tip"
// for arms, "the shin and foot" for legs): the links moved by its fourth dof
// (ElbowRoll, KneePitch). For the head: the head.
std::vector<int> AttackingLinks(const robots::RobotModel& model, robots::LimbId limb);
// The defender's forearm segments (elbow to fist frame) of both arms, world.
std::vector<Segment> ForearmSegments(const robots::RobotModel& model, const robots::Kinematics& kin);

// Names for the scenario format. Parse* return false for an unknown name.
std::string_view TargetName(Target target);
std::string_view PathPlannerName(PathPlanner planner);
std::string_view TimingName(Timing timing);
std::string_view PunchKindName(PunchKind kind);
bool ParseTarget(std::string_view name, Target* target);          // "head", "torso"
bool ParsePlanner(std::string_view name, PathPlanner* planner);   // "straight", "potential_field", "swing", "rrt_connect"
bool ParseTiming(std::string_view name, Timing* timing);          // "none", "bezier", "topp"
bool ParsePunchKind(std::string_view name, PunchKind* kind);      // "jab", "cross", "hook", "uppercut"
bool ParseCurveType(std::string_view name, CurveType* type);      // "A", "B"
const std::vector<std::string>& TargetNames();
const std::vector<std::string>& PlannerNames();
const std::vector<std::string>& TimingNames();
const std::vector<std::string>& PunchKindNames();
const std::vector<std::string>& CurveTypeNames();

}  // namespace naobox::planner
