#include "naobox/planner/potential_field.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace naobox::planner {

SlicePlane SlicePlane::Through(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& a_W) {
  SlicePlane plane;
  plane.origin_W = origin_W;
  plane.normal_W = a_W.normalized();
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitZ().cross(plane.normal_W);
  // A (near) vertical attack has no horizontal normal: fall back to +y.
  if (e1.norm() < 1e-9) e1 = Eigen::Vector3d::UnitY();
  plane.e1_W = e1.normalized();
  plane.e2_W = plane.normal_W.cross(plane.e1_W);
  return plane;
}

Eigen::Vector2d SlicePlane::Project(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d d = p_W - origin_W;
  return Eigen::Vector2d(e1_W.dot(d), e2_W.dot(d));
}

std::vector<Eigen::Vector2d> ObstaclePoints(const SlicePlane& plane,
                                            const std::vector<Segment>& segments,
                                            double window_behind_m, double window_ahead_m) {
  std::vector<Eigen::Vector2d> out;
  for (const Segment& s : segments) {
    const double da = plane.normal_W.dot(s.a_W - plane.origin_W);
    const double db = plane.normal_W.dot(s.b_W - plane.origin_W);
    // The parameter range [t0, t1] of the segment inside the depth window.
    double t0 = 0.0, t1 = 1.0;
    if (da == db) {
      if (da < -window_behind_m || da > window_ahead_m) continue;
    } else {
      double lo = (-window_behind_m - da) / (db - da);
      double hi = (window_ahead_m - da) / (db - da);
      if (lo > hi) std::swap(lo, hi);
      t0 = std::max(t0, lo);
      t1 = std::min(t1, hi);
      if (t0 > t1) continue;
    }
    // Nearest point to the origin of the projected piece (a point when the
    // window is a plane).
    const Eigen::Vector2d p0 = plane.Project(s.a_W + t0 * (s.b_W - s.a_W));
    const Eigen::Vector2d p1 = plane.Project(s.a_W + t1 * (s.b_W - s.a_W));
    const Eigen::Vector2d d = p1 - p0;
    const double length2 = d.squaredNorm();
    const double u = length2 > 0.0 ? std::clamp(-p0.dot(d) / length2, 0.0, 1.0) : 0.0;
    out.push_back(p0 + u * d);
  }
  return out;
}

FieldForce PotentialFieldForce(const PotentialFieldDef& def, const Eigen::Vector2d& fist,
                               const Eigen::Vector2d& target,
                               const std::vector<Eigen::Vector2d>& obstacles,
                               double goal_saturation_m) {
  FieldForce f;
  const Eigen::Vector2d to_goal = target - fist;
  const double goal_distance = to_goal.norm();
  if (goal_distance > 0.0) f.goal = to_goal / std::max(goal_distance, goal_saturation_m);
  for (const Eigen::Vector2d& o : obstacles) {
    const Eigen::Vector2d away = fist - o;
    const double d = away.norm();
    if (d >= def.soft_radius_m) continue;
    // On the obstacle itself there is no direction to flee: push along +e2
    // (up), which is where the report's repulsion (-sin) points for theta = -90.
    const Eigen::Vector2d unit = d > 1e-12 ? Eigen::Vector2d(away / d) : Eigen::Vector2d::UnitY();
    if (d < def.strong_radius_m) {
      f.obstacle += def.strong_gain * unit;
      ++f.strong;
    } else {
      f.obstacle += def.soft_gain_m2 / (d * d) * unit;  // eq. 11
      ++f.soft;
    }
  }
  // Eqs. 12-13: the sum, normalised; a sum shorter than 1 (only the scaled-down
  // attraction near the target) is kept as it is.
  const Eigen::Vector2d sum = f.goal + f.obstacle;
  const double n = sum.norm();
  f.direction = n > 1.0 ? Eigen::Vector2d(sum / n) : sum;
  return f;
}

}  // namespace naobox::planner
