// Position-only inverse kinematics of a limb's striking point (the report's
// "underconstrained Jacobian method", section III-C): the 3 x n Jacobian of
// the tip frame's origin over the limb's dofs, inverted by SVD, with the
// report's joint-limit rule. Damped least squares is an option.
#pragma once

#include <string>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naobox/robots/kinematics.h"
#include "naobox/robots/robot_model.h"

namespace naobox::planner {

enum class IkMethod {
  kPseudoInverseSvd,    // dq = J+ dp, J+ from the SVD (the report's method)
  kDampedLeastSquares,  // dq = J^T (J J^T + lambda^2 I)^-1 dp
};

struct IkOptions {
  IkMethod method = IkMethod::kPseudoInverseSvd;
  // Singular values below this (m/rad) are treated as zero in J+: the arm's
  // smallest useful lever is ~0.05 m, so 1e-4 only drops true singular
  // directions (a straight elbow), where J+ would command huge joint moves.
  double singular_value_floor_m = 1e-4;
  // lambda of damped least squares (m/rad); about a fiftieth of the arm's
  // lever, so damping only bites near singularities.
  double damping_m = 0.005;
  // The report's rule: a joint command that would pass its limit is not
  // executed; the other joints' commands are. false: commands are clamped.
  bool skip_joints_past_limits = true;
};

// Where the striking point of `limb` is: the origin of its tip frame (l_fist,
// r_fist, l_sole, r_sole, head).
Eigen::Vector3d StrikingPoint(const robots::RobotModel& model, const robots::Kinematics& kin,
                              robots::LimbId limb);

// The 3 x limb.dofs.size() Jacobian of the striking point (world), columns in
// limb.dofs order, base held fixed.
Eigen::MatrixXd StrikingPointJacobian(const robots::RobotModel& model,
                                      const robots::Kinematics& kin, robots::LimbId limb);

struct IkStepResult {
  Eigen::VectorXd q;          // the new configuration (every dof; only the limb's change)
  int skipped_joints = 0;     // joint commands not executed (would pass a limit)
};

// One IK step: the joint change that moves the striking point by dp_W (world,
// m) to first order, from configuration q whose kinematics are `kin`.
IkStepResult IkStep(const robots::RobotModel& model, const robots::Kinematics& kin,
                    robots::LimbId limb, const Eigen::VectorXd& q, const Eigen::Vector3d& dp_W,
                    const IkOptions& options = {});

// The limb's segments end to end (the sum of the chain's joint offsets, m):
// no configuration puts the tip frame farther from the first joint. Not
// robots::LimbReach, the distance in the zero pose (what `naobox model`
// prints), which is shorter where the offsets are not in line.
double LimbLengthBound(const robots::RobotModel& model, robots::LimbId limb);

enum class IkStatus {
  kConverged,    // within tolerance_m of the goal
  kUnreachable,  // the goal lies beyond the limb's reach; nothing was tried
  kStuck,        // the striking point stopped moving (joint limits, singularity)
  kIterationCap, // still moving when max_iterations ran out
};
std::string_view IkStatusName(IkStatus status);

struct IkSolveDef {
  IkOptions options;
  double step_m = 0.0005;    // Cartesian step per iteration (the report's jacobianStepSize)
  double tolerance_m = 1e-4; // converged when the striking point is this close to the goal
  int max_iterations = 5000; // the report's cap
};

struct IkResult {
  IkStatus status = IkStatus::kConverged;
  Eigen::VectorXd q;         // the last configuration reached
  double residual_m = 0.0;   // distance left from the striking point to the goal
  int iterations = 0;
  std::string message;       // empty when converged
};

// Moves the striking point of `limb` to p_W_goal in straight Cartesian steps
// (eqs. 4-10), one IK step each. Expected failures come back as a status.
IkResult SolveIk(const robots::RobotModel& model, const Eigen::Isometry3d& X_WB,
                 const Eigen::VectorXd& q_start, robots::LimbId limb,
                 const Eigen::Vector3d& p_W_goal, const IkSolveDef& def = {});

// Stuck detection shared by the IK and the punch planners: the striking point
// is stuck when, for this many consecutive iterations, it moved less than
// kStuckFraction of the commanded step.
inline constexpr int kStuckIterations = 25;  // 12.5 mm of commanded motion at the default step
inline constexpr double kStuckFraction = 0.05;  // a live joint moves the tip >= ~1/3 of the step

}  // namespace naobox::planner
