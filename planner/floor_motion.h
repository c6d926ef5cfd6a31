// Internal to planner: what the quasi-static motions (whole_body.cc) and the
// ZMP walk (gait.cc) share about moving on the floor.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naobox/planner/whole_body.h"

namespace naobox::planner::internal {

// Smooth 0 -> 1 with zero end speeds (cosine), for quasi-static CoM moves
// and swing feet.
inline double Smooth(double s) { return 0.5 - 0.5 * std::cos(std::numbers::pi * std::clamp(s, 0.0, 1.0)); }

// A turn about the vertical (counter-clockwise from above).
inline Eigen::Matrix3d Yaw(double rad) {
  return Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// The angle about the vertical from a's heading to b's (rad, in (-pi, pi]).
inline double YawBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Matrix3d r = b * a.transpose();
  return std::atan2(r(1, 0), r(0, 0));
}

// The floor point midway along a sole, `inward_m` inside the sole frame's
// line (towards the other foot; the line itself is inside of the box
// centre, and the Nao's hip roll range carries the CoM no further out).
Eigen::Vector2d OverFoot(const robots::RobotModel& model, Side side, const Eigen::Isometry3d& X_WS,
                         double inward_m = 0.0);

}  // namespace naobox::planner::internal
