// Feature-waypoint extraction (the report's section III-F, Figure 3): the
// fewest waypoints of a path that still avoid the obstacles when joined by
// straight joint-space moves.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naobox/planner/collision.h"
#include "naobox/robots/robot_model.h"

namespace naobox::planner {

// Whether the straight joint-space move between two configurations is free.
using MoveCheck = std::function<bool(const Eigen::VectorXd& from, const Eigen::VectorXd& to)>;

// Indices into `path` of its feature waypoints, in path order; the first is
// 0 and the last path.size() - 1 (a single index for a one-waypoint path,
// none for an empty one). From the goal, in reverse: the reference waypoint
// is extended to earlier waypoints while the move from it stays free; at the
// first blocked one, the last free waypoint is pushed and becomes the
// reference; until the start. Neighbouring waypoints count as connected (the
// planner stepped between them), so a blocked neighbour is pushed itself.
std::vector<int> ExtractFeatureWaypoints(const std::vector<Eigen::VectorXd>& path,
                                         const MoveCheck& move_is_free);

// Joint-space straight moves of `moving` (root at X_WB) checked in `scene`:
// sampled so that no dof changes more than resolution_rad between samples
// (ends included); a move is blocked when a moving link comes closer than
// clearance_m to a fixed link that is not in `allowed_fixed_links`.
class JointMoveChecker {
 public:
  JointMoveChecker(const robots::RobotModel& moving, const Eigen::Isometry3d& X_WB,
                   CollisionScene* scene, std::vector<int> allowed_fixed_links,
                   double resolution_rad, double clearance_m = kTouchDistance_m);
  bool operator()(const Eigen::VectorXd& from, const Eigen::VectorXd& to) const;
  // Collision queries made so far (for tests and benchmarks).
  long queries() const { return *queries_; }

 private:
  const robots::RobotModel* moving_;
  Eigen::Isometry3d X_WB_;
  CollisionScene* scene_;
  std::vector<int> allowed_;
  double resolution_rad_;
  double clearance_m_;
  std::shared_ptr<long> queries_;  // shared so that copies (std::function) count together
};

}  // namespace naobox::planner
