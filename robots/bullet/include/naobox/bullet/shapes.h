// Internal to naobox: the one place that turns a RobotModel's primitive
// shapes into Bullet collision shapes, shared by the physics (arena/) and the
// planner's collision checks, so that both see exactly the same geometry.
// Includes Bullet: link it PRIVATE and keep it out of public headers.
#pragma once

#include <memory>
#include <vector>

#include <btBulletCollisionCommon.h>
#include <Eigen/Geometry>

#include "naobox/robots/rigid_bodies.h"
#include "naobox/robots/robot_model.h"

namespace naobox::bullet {

// Bullet's default margin (0.04 m) is larger than a Nao hand; boxes and
// cylinders keep their outer size with this smaller one.
inline constexpr double kCollisionMargin = 0.001;  // m

btVector3 ToBt(const Eigen::Vector3d& v);
Eigen::Vector3d FromBt(const btVector3& v);
btTransform ToBt(const Eigen::Isometry3d& X);
Eigen::Isometry3d FromBt(const btTransform& X);

// A compound of primitive shapes that owns its children.
class CompoundShape {
 public:
  CompoundShape();
  ~CompoundShape();
  CompoundShape(const CompoundShape&) = delete;
  CompoundShape& operator=(const CompoundShape&) = delete;

  // Adds `shape` placed at X_FS in the compound's frame F.
  void Add(const robots::Shape& shape, const Eigen::Isometry3d& X_FS);
  bool empty() const { return children_.empty(); }
  btCompoundShape* get() { return compound_.get(); }

 private:
  std::unique_ptr<btCompoundShape> compound_;
  std::vector<std::unique_ptr<btCollisionShape>> children_;
};

// The collision shapes of every link merged into `body`, expressed in the
// frame F whose pose in the body's link frame is X_BF (e.g. the principal
// inertial frame for a btMultiBody link).
std::unique_ptr<CompoundShape> MakeBodyShape(const robots::RobotModel& model,
                                             const robots::RigidBodies& bodies, int body,
                                             const Eigen::Isometry3d& X_BF);

// The collision shapes of one link, in that link's frame.
std::unique_ptr<CompoundShape> MakeLinkShape(const robots::RobotModel& model, int link);

}  // namespace naobox::bullet
