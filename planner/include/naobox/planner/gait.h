// A dynamic walk: the centre of mass planned by ZMP preview control on the
// linear inverted pendulum (Kajita et al., "Biped walking pattern generation
// by using preview control of zero-moment point", ICRA 2003), the feet
// placed by PlanWalk, and the legs by the whole-body IK at every servo tick.
// The ZMP (the point where the floor's reaction has no horizontal moment)
// stays on the standing sole while the other swings, so the centre of mass
// need not stop over it as in the quasi-static step (PlanStep).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naobox/planner/whole_body.h"
#include "naobox/robots/robot_model.h"
#include "naobox/robots/trajectory.h"

namespace naobox::planner {

// The cart-table model of one horizontal axis, sampled every dt_s: state
// (position, velocity, acceleration) of the centre of mass at height z_c,
// input its jerk, output the ZMP p = c - (z_c / g) c''. The preview
// controller's gains (Katayama et al. 1985, as Kajita et al. 2003 use them):
// u_k = -Ki sum_{i<=k} (p_i - p_ref_i) - Kx x_k - sum_{j=1..N} Gp_j p_ref_{k+j}.
struct PreviewGains {
  double dt_s = 0.0, com_height_m = 0.0;
  double Ki = 0.0;
  Eigen::RowVector3d Kx = Eigen::RowVector3d::Zero();
  Eigen::VectorXd Gp;  // N preview gains, for the references 1..N samples ahead
};
// Q weighs the ZMP's tracking error, R the jerk (Kajita's 1 and 1e-6).
PreviewGains ComputePreviewGains(double dt_s, double com_height_m, double preview_s, double Q = 1.0,
                                 double R = 1e-6);

// The centre of mass that makes the ZMP follow `zmp_ref` (one sample per
// dt_s; past its end the last one holds), from rest at c0. Also the ZMP it
// gives (the model's, not the reference).
struct PreviewResult {
  std::vector<Eigen::Vector2d> com, zmp;
};
PreviewResult PreviewCom(const PreviewGains& gains, const std::vector<Eigen::Vector2d>& zmp_ref,
                         const Eigen::Vector2d& c0);

struct GaitDef {
  // A step every 0.4 s. Measured in physics (tests/scenarios/
  // move_action_test.cc): 0.3 + 0.1 s walks and turns within 1.5 mm of the
  // plan; shorter steps put the planned ZMP off the soles (0.25 + 0.05 s
  // from the arena's settled guard: by 1.3 cm).
  double single_support_s = 0.3;  // one foot in the air
  double double_support_s = 0.1;  // the ZMP moving from one sole to the next
  double start_s = 0.4;           // the ZMP from between the feet onto the first standing sole
  double end_s = 0.4;             // the ZMP back between the feet
  double settle_s = 0.6;          // holding still at the end, the centre of mass coming to rest
  double lift_m = 0.015;          // sole clearance in the swing
  double preview_s = 1.6;         // how far ahead the controller looks
  // The ZMP on a standing sole: its centre along the sole, this far inside
  // the sole frame's line (towards the other foot).
  double zmp_inward_m = 0.01;
  double tick_s = 0.02;
  double max_step_deg = 10.0;     // the servo limit per tick
  // Per model dof (rad/s), overriding max_step_deg / tick_s (empty: uniform).
  Eigen::VectorXd speed_limit_rad_s;
};

struct GaitPlan {
  StepStatus status = StepStatus::kOk;
  std::string message;
  robots::JointTrajectory trajectory;                 // every dof at each tick
  std::vector<Eigen::Isometry3d> X_WB;                // predicted torso pose at each tick
  std::vector<Eigen::Vector2d> com_W, zmp_W;          // planned, at each tick
  std::vector<double> landed_s;                       // when each footstep lands (from the plan's start)
  double min_zmp_margin_m = 0.0;                      // the planned ZMP inside the support, at worst
};

// Plans the whole walk from the robot's state (torso X_WB, configuration q0,
// both soles on the floor) through `footsteps` (PlanWalk's: alternating feet).
GaitPlan PlanGait(const robots::RobotModel& model, const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q0,
                  const std::vector<WalkStep>& footsteps, const GaitDef& def);

}  // namespace naobox::planner
