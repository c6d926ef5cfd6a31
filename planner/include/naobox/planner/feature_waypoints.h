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
// Samples that cannot be blocked are not queried: from a queried sample, a
// link whose distance bound leaves slack d can take d / m more samples,
// where m bounds how far any of its points moves per sample (sum over its
// joints of the joint's change times the most its chain can reach from that
// joint; the bound of Schwarzer, Saha and Latombe, "Adaptive dynamic
// collision checking for single and multiple articulated robots in complex
// environments", IEEE T-RO 21(3), 2005). The same bound clears a region
// round each queried sample, kept for later moves: the moves from one
// reference to neighbouring waypoints run side by side. A sample that a
// region holds for some links only is queried for the others alone (the
// region's slack, less how far the links may have moved, stands for the
// rest). The answer is the same as querying every sample. Only the moving
// links and their parents are posed: a move must not change other dofs that
// the scene's links depend on.
class JointMoveChecker {
 public:
  JointMoveChecker(const robots::RobotModel& moving, const Eigen::Isometry3d& X_WB,
                   CollisionScene* scene, std::vector<int> allowed_fixed_links,
                   double resolution_rad, double clearance_m = kTouchDistance_m);
  bool operator()(const Eigen::VectorXd& from, const Eigen::VectorXd& to) const;
  // Configurations checked so far, queried or cleared by the bound (for
  // tests and benchmarks).
  long queries() const { return *queries_; }

 private:
  struct Lever {
    int dof = -1;     // model dof
    int column = -1;  // its index in lever_dofs_
    double reach_m = 0.0;  // farthest a point of the link can be from the joint
  };
  struct ClearRegions;  // the regions cleared so far, shared by copies
  // How many samples after q (at fraction s of its move; samples_per_m: per
  // link, the samples per metre it moves) a cleared region holds with q; -1
  // when q is in none.
  int Cleared(const Eigen::VectorXd& q, double s, const std::vector<double>& samples_per_m) const;
  void AddCleared(const Eigen::VectorXd& q, const std::vector<double>& slack_m) const;
  // For a q in no region: a region that holds q for some of the links, the
  // slack each of those has left at q ((*left_m)[i]), and which links it
  // does not hold ((*query)[i]: these alone need a query); false when none.
  bool HeldInPart(const Eigen::VectorXd& q, std::vector<double>* left_m, std::vector<char>* query) const;
  const robots::RobotModel* moving_;
  std::vector<int> posed_links_;  // the scene's moving links and their parents, parents first
  std::vector<std::vector<Lever>> levers_;  // per scene moving link: its joints
  std::vector<int> lever_dofs_;  // every dof that moves a scene moving link
  Eigen::Isometry3d X_WB_;
  CollisionScene* scene_;
  std::vector<int> allowed_;
  double resolution_rad_;
  double clearance_m_;
  std::shared_ptr<long> queries_;  // shared so that copies (std::function) count together
  std::shared_ptr<ClearRegions> cleared_;
};

}  // namespace naobox::planner
