// Internal to planner: small helpers on index lists and configurations that
// punch.cc and swing.cc share.
#pragma once

#include <algorithm>
#include <vector>

#include <Eigen/Core>

namespace naobox::planner::internal {

inline bool Contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// The entries of `dofs` (in that order) of a full configuration q.
inline Eigen::VectorXd Select(const Eigen::VectorXd& q, const std::vector<int>& dofs) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(dofs.size()));
  for (size_t i = 0; i < dofs.size(); ++i) out[static_cast<Eigen::Index>(i)] = q[dofs[i]];
  return out;
}

}  // namespace naobox::planner::internal
