#include "naobox/planner/feature_waypoints.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "naobox/robots/kinematics.h"

namespace naobox::planner {

std::vector<int> ExtractFeatureWaypoints(const std::vector<Eigen::VectorXd>& path,
                                         const MoveCheck& move_is_free) {
  std::vector<int> stack;
  if (path.empty()) return stack;
  int reference = static_cast<int>(path.size()) - 1;
  stack.push_back(reference);
  int last_free = -1;  // furthest-back waypoint reached from the reference so far
  for (int i = reference - 1; i >= 0;) {
    if (move_is_free(path[static_cast<size_t>(reference)], path[static_cast<size_t>(i)])) {
      last_free = i;
      --i;
      continue;
    }
    // Blocked: the last free one (or the blocked neighbour itself) is a feature.
    reference = last_free >= 0 ? last_free : i;
    stack.push_back(reference);
    last_free = -1;
    i = reference - 1;
  }
  if (stack.back() != 0) stack.push_back(0);
  std::reverse(stack.begin(), stack.end());
  return stack;
}

JointMoveChecker::JointMoveChecker(const robots::RobotModel& moving, const Eigen::Isometry3d& X_WB,
                                   CollisionScene* scene, std::vector<int> allowed_fixed_links,
                                   double resolution_rad, double clearance_m)
    : moving_(&moving),
      X_WB_(X_WB),
      scene_(scene),
      allowed_(std::move(allowed_fixed_links)),
      resolution_rad_(resolution_rad),
      clearance_m_(clearance_m),
      queries_(std::make_shared<long>(0)) {}

bool JointMoveChecker::operator()(const Eigen::VectorXd& from, const Eigen::VectorXd& to) const {
  double largest = 0.0;
  for (Eigen::Index i = 0; i < from.size(); ++i) largest = std::max(largest, std::abs(to[i] - from[i]));
  const int intervals = std::max(1, static_cast<int>(std::ceil(largest / resolution_rad_ - 1e-9)));
  robots::Kinematics kin;
  for (int k = 0; k <= intervals; ++k) {
    const double s = static_cast<double>(k) / intervals;
    const Eigen::VectorXd q = from + s * (to - from);
    robots::ForwardKinematics(*moving_, X_WB_, q, &kin);
    scene_->SetMoving(kin);
    ++*queries_;
    if (scene_->FirstTouchedExcept(allowed_, clearance_m_) >= 0) return false;
  }
  return true;
}

}  // namespace naobox::planner
