// The report's two-dimensional potential field (section III-D, eqs. 11-13):
// in the plane perpendicular to the attack direction (the report's "XZ
// slice"; its Y, the depth of the punch, is our attack direction), obstacle
// points are where the defender's forearm segments (elbow to fist frame) cross
// the plane; they repel the fist, the projected target centroid attracts it.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace naobox::planner {

struct PotentialFieldDef {
  // The report's first radius: "an estimate of the widest part of two arms
  // side by side"; inside it the repulsion is the strong, constant one.
  double strong_radius_m = 0.08;
  // The report's second radius: between the two the soft term of eq. 11.
  double soft_radius_m = 0.10;
  // Inside strong_radius_m: |F| = strong_gain along (-cos, -sin) of the
  // obstacle direction. The report's "great force": ten times the largest
  // attraction (1), so that no attraction can pull the fist into an arm.
  double strong_gain = 10.0;
  // Eq. 11, R = -soft_gain / d^2 (m^2). The report's gain is 1 m^2, which
  // would make the soft term (100-156) stronger than the strong one; 0.005
  // m^2 makes it half the largest attraction at the outer radius, rising to
  // 0.78 at the inner one, below the strong gain: the force grows as d
  // shrinks. (Measured: 0.004-0.006 keep the path 9 mm from the guard; 0.01
  // pushes the fist down to 5 mm above the defender's torso.)
  double soft_gain_m2 = 0.005;
  // The depth window of the slice, along the attack direction from the
  // striking point (m). The report's slice is a plane (both 0): an obstacle
  // point is where a forearm crosses it. The guard's forearms stand almost in
  // that plane (near vertical, across the attack), so they would cross it
  // only in a 2 cm band of depth, with the fist already at the guard. The
  // window sees a forearm from window_ahead_m before the fist reaches it
  // until window_behind_m after, and its obstacle point is the point of the
  // forearm's part inside the window nearest to the fist, projected onto the
  // slice; with a zero window this is the report's crossing point.
  // 0.10 sees the guard when the fist is a hand's length (plus the guard's
  // own depth) away; 0.08 is too late (3 mm from the guard), 0.10-0.12 give 9 mm.
  double window_ahead_m = 0.10;
  double window_behind_m = 0.0;
};

// A plane through origin_W with unit normal normal_W (the attack direction)
// and in-plane axes e1_W (horizontal, the report's X), e2_W (the report's Z).
struct SlicePlane {
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitX();
  Eigen::Vector3d e1_W = Eigen::Vector3d::UnitY();
  Eigen::Vector3d e2_W = Eigen::Vector3d::UnitZ();

  // In-plane axes for attack direction `a_W`: e1 = normalize(z x a), e2 = a x e1
  // (for a = +x: e1 = +y, e2 = +z). A vertical a uses e1 = +y.
  static SlicePlane Through(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& a_W);
  // In-plane coordinates of the orthogonal projection of p_W (m).
  Eigen::Vector2d Project(const Eigen::Vector3d& p_W) const;
};

struct Segment {
  Eigen::Vector3d a_W, b_W;  // elbow, fist frame
};

// In-plane coordinates of the obstacle points: per segment, the point of
// its part at depths [-window_behind_m, window_ahead_m] from the plane (along
// the normal) nearest to the plane's origin, projected onto the plane. A
// segment entirely outside the window gives none. With a zero window: the
// points where the segments cross the plane.
std::vector<Eigen::Vector2d> ObstaclePoints(const SlicePlane& plane,
                                            const std::vector<Segment>& segments,
                                            double window_behind_m = 0.0,
                                            double window_ahead_m = 0.0);

struct FieldForce {
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();       // attraction
  Eigen::Vector2d obstacle = Eigen::Vector2d::Zero();   // sum of repulsions
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();  // eqs. 12-13: the normalised sum
  int strong = 0, soft = 0;  // obstacles inside each radius
};

// The field at the fist (in-plane coordinates, m). The attraction is the
// unit vector towards the projected target ("cos(goalTheta), sin(goalTheta)")
// scaled down linearly within `goal_saturation_m` of it, so that the last
// step lands on it instead of stepping across it forever.
FieldForce PotentialFieldForce(const PotentialFieldDef& def, const Eigen::Vector2d& fist,
                               const Eigen::Vector2d& target,
                               const std::vector<Eigen::Vector2d>& obstacles,
                               double goal_saturation_m);

}  // namespace naobox::planner
