// Collision queries of the planner: some links of a moving robot (the
// attacking limb) against the links of a robot held in place (the defender),
// on exactly the shapes the physics uses (naobox::bullet::MakeLinkShape) and
// with Bullet's collision module (no dynamics). Bullet stays behind this header.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "naobox/robots/kinematics.h"
#include "naobox/robots/robot_model.h"

namespace naobox::planner {

// Two shapes "touch" when Bullet's signed distance between them is at most
// this: 0 means surface contact or penetration, as the physics' contact does.
inline constexpr double kTouchDistance_m = 0.0;

// Every answer is Bullet's, but Bullet is only asked about pairs of links
// whose analytic lower bound on the distance (planner/primitive_distance.h)
// is within the query distance plus this. Bullet's shapes lie inside the
// solids (margins round corners inwards) and its GJK is accurate to ~1e-6 m
// (tested), so a pair farther than that cannot be reported.
inline constexpr double kBulletScreenMargin_m = 1e-4;

struct LinkContact {
  int moving_link = -1;  // link of the moving robot
  int fixed_link = -1;   // link of the robot held in place
  double distance_m = 0.0;  // signed; negative when penetrating
};

class CollisionScene {
 public:
  // `moving_links`: the links of `moving` that are checked (links without
  // collision shapes are ignored). The fixed robot is placed once with its
  // root at X_WF in configuration q_fixed; all its links with shapes take part.
  CollisionScene(const robots::RobotModel& moving, std::vector<int> moving_links,
                 const robots::RobotModel& fixed, const Eigen::Isometry3d& X_WF,
                 const Eigen::VectorXd& q_fixed);
  ~CollisionScene();
  CollisionScene(const CollisionScene&) = delete;
  CollisionScene& operator=(const CollisionScene&) = delete;

  // Places the moving links at the poses of `kin` (a ForwardKinematics of the
  // moving robot).
  void SetMoving(const robots::Kinematics& kin);
  void SetMoving(const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q);

  // Every pair within max_distance_m (>= kTouchDistance_m), closest first.
  std::vector<LinkContact> Contacts(double max_distance_m = kTouchDistance_m) const;
  // Whether any moving link touches fixed link `fixed_link`.
  bool Touches(int fixed_link) const;
  // The first fixed link (in link order) not in `except` that a moving link
  // touches, or comes closer to than within_m; -1 if none.
  int FirstTouchedExcept(const std::vector<int>& except, double within_m = kTouchDistance_m) const;
  // The same; when it returns -1 and `slack_m` is given, (*slack_m)[i] is
  // how far moving link i (moving_links() order) can still move, by any
  // path, before it could come within within_m of a fixed link not in
  // `except`: a lower bound, 0 when only Bullet could tell.
  int FirstTouchedExcept(const std::vector<int>& except, double within_m,
                         std::vector<double>* slack_m) const;
  // The same for the moving links i with only[i] alone (moving_links()
  // order; the others are neither checked nor given a slack): each link's
  // answer and slack are what the query of every link gives it.
  int FirstTouchedExcept(const std::vector<int>& except, double within_m, std::vector<double>* slack_m,
                         const std::vector<char>& only) const;
  // What a path planner asks after every step, answered as
  // Contacts(kTouchDistance_m) would: whether a moving link in `from_links`
  // touches `target`, and the first fixed link other than `target` (in link
  // order) that any moving link touches (-1: none).
  struct Touching {
    bool target = false;
    int other = -1;
  };
  Touching TouchingLinks(int target, const std::vector<int>& from_links) const;
  // Smallest signed distance from the moving links to `fixed_link`, or
  // max_distance_m when farther than that.
  double Distance(int fixed_link, double max_distance_m) const;
  // The same from only the moving links in `from_links`.
  double Distance(int fixed_link, const std::vector<int>& from_links, double max_distance_m) const;

  const std::vector<int>& moving_links() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace naobox::planner
