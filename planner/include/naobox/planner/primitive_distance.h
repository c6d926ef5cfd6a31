// Distances between the collision primitives of the robot models (sphere,
// cylinder, box) placed in world, without Bullet: exact closest points where
// they are cheap (sphere-sphere, sphere-box, sphere-cylinder, the axes of two
// cylinders), and a lower bound on the distance for every pair, which the
// planner's collision scene uses to skip Bullet queries that cannot report a
// contact. Formulas: C. Ericson, Real-Time Collision Detection (Morgan
// Kaufmann, 2005), sections 5.1.2 (point-segment), 5.1.4 (point-OBB), 5.1.9
// (segment-segment) and 4.4 / 5.2.1 (separating axes).
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naobox/robots/robot_model.h"

namespace naobox::planner {

// A primitive in world: a robots::Shape placed by X_WS. Cylinders are along
// the shape's z axis, as in the URDF.
struct WorldPrimitive {
  robots::ShapeType type = robots::ShapeType::kSphere;
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();  // columns: the shape's axes in world
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();  // box: half sizes; cylinder: (r, r, L/2)
  double radius_m = 0.0;  // sphere, cylinder
  // Radius of the sphere about center_W that holds the shape.
  double bounding_radius_m = 0.0;

  static WorldPrimitive Place(const robots::Shape& shape, const Eigen::Isometry3d& X_WS);
};

struct ClosestPoints {
  double distance_m = 0.0;  // signed for sphere pairs; 0 when a point is inside a box
  Eigen::Vector3d on_a_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d on_b_W = Eigen::Vector3d::Zero();
  // Unit witness normal from a to b (the direction that separates them
  // fastest); zero when it is undefined (coincident centres, a point inside).
  Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();
};

// The point of segment [a, b] nearest to p (Ericson 5.1.2).
Eigen::Vector3d ClosestPointOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                      const Eigen::Vector3d& b);
// Closest points of segments [p1, q1] and [p2, q2] (Ericson 5.1.9); parallel
// segments get one of the closest pairs.
ClosestPoints SegmentSegment(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                             const Eigen::Vector3d& p2, const Eigen::Vector3d& q2);
// The point of a box nearest to p (Ericson 5.1.4): p itself when inside.
Eigen::Vector3d ClosestPointOnBox(const Eigen::Vector3d& p, const WorldPrimitive& box);
// The point of a solid cylinder nearest to p: p itself when inside.
Eigen::Vector3d ClosestPointOnCylinder(const Eigen::Vector3d& p, const WorldPrimitive& cylinder);

// Exact closest points of sphere `a` and any primitive `b`, the sphere's
// surface included (distance negative when they overlap, down to -radius
// when the centre is inside a box or cylinder).
ClosestPoints SphereDistance(const WorldPrimitive& a, const WorldPrimitive& b);

// A lower bound on the distance between the solids a and b (m; <= 0 when
// they may overlap): exact for pairs with a sphere, and for cylinder pairs
// whose closest points lie on their curved sides; separating-axis gaps
// otherwise. Never above the true distance (up to rounding, ~1e-15 m).
// A bound above enough_m may come back early, before the rest of the axes
// are tried: the same value wherever it is at most enough_m.
double DistanceLowerBound(const WorldPrimitive& a, const WorldPrimitive& b, double enough_m = INFINITY);

}  // namespace naobox::planner
