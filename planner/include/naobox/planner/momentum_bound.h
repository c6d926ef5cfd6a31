// How much momentum a limb can carry under the joint-speed limits alone: the
// yardstick for how hard a strike hits (docs/planner.md, "The momentum bound").
//
// With the robot's base still, the limb's linear momentum (the links its
// joints move) is p = G(q) qdot with G = sum_i m_i J_ci(q), J_ci the Jacobian
// of link i's centre of mass. Along a unit direction d, d.p = g(q).qdot with
// g = G^T d, and over the box |qdot_j| <= v_lim,j the largest value is
//   bound(q, d) = sum_j v_lim,j |g_j(q)|,   at qdot_j = v_lim,j sign(g_j).
// Torque limits, the servo's acceleration and the body's own motion are left
// out: no strike of this limb from q can carry more along d.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "naobox/robots/kinematics.h"
#include "naobox/robots/robot_model.h"

namespace naobox::planner {

struct MomentumBound {
  double bound_kg_m_s = 0.0;
  Eigen::VectorXd g;     // kg m per rad, per model dof: d . (dp/dqdot_j); zero off the limb
  Eigen::VectorXd qdot;  // rad/s, per model dof: the speeds that attain the bound
};

// At the configuration `kin` (ForwardKinematics) along the unit d_W.
// `speed_limit_rad_s` has one entry per model dof (arena::Servo::limit_rad_s,
// robots::JointSpeedLimits). Throws std::invalid_argument for a zero or
// non-finite direction or limits of the wrong size.
MomentumBound LimbMomentumBound(const robots::RobotModel& model, const robots::Kinematics& kin, robots::LimbId limb,
                                const Eigen::Vector3d& d_W, const Eigen::VectorXd& speed_limit_rad_s);

struct BoundSearchOptions {
  int samples = 4096;          // random configurations within the joint limits
  std::uint64_t seed = 1;      // the same seed, the same result
  double min_step_rad = 1e-4;  // the refinement's last step
};

struct BoundSearchResult {
  bool found = false;          // some sampled configuration had the tip ahead
  double bound_kg_m_s = 0.0;
  Eigen::VectorXd q;           // per model dof: the limb's joints at the best, the rest as given
  Eigen::Vector3d p_tip_B = Eigen::Vector3d::Zero();  // the striking point, root frame
  int evaluated = 0;           // configurations whose bound was computed
};

// The largest bound along d_B (root frame) over the limb's configurations
// within its joint limits whose striking point (the limb's tip frame) lies
// ahead of the limb's first joint along d_B: random samples, then a
// coordinate search from the best. The other joints stay at q_rest.
BoundSearchResult MaximizeLimbMomentumBound(const robots::RobotModel& model, robots::LimbId limb,
                                            const Eigen::Vector3d& d_B, const Eigen::VectorXd& speed_limit_rad_s,
                                            const Eigen::VectorXd& q_rest, const BoundSearchOptions& options = {});

}  // namespace naobox::planner
