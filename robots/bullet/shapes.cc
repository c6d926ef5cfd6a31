#include "naobox/bullet/shapes.h"

namespace naobox::bullet {

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d FromBt(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

btTransform ToBt(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  btMatrix3x3 basis(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                    R(2, 2));
  return btTransform(basis, ToBt(Eigen::Vector3d(X.translation())));
}

Eigen::Isometry3d FromBt(const btTransform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& b = X.getBasis();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = b[r][c];
  }
  out.translation() = FromBt(X.getOrigin());
  return out;
}

CompoundShape::CompoundShape() : compound_(std::make_unique<btCompoundShape>()) {
  compound_->setMargin(kCollisionMargin);
}
CompoundShape::~CompoundShape() = default;

void CompoundShape::Add(const robots::Shape& shape, const Eigen::Isometry3d& X_FS) {
  std::unique_ptr<btCollisionShape> child;
  switch (shape.type) {
    case robots::ShapeType::kBox:
      child = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(0.5 * shape.box_size_m)));
      break;
    case robots::ShapeType::kSphere:
      child = std::make_unique<btSphereShape>(shape.radius_m);
      break;
    case robots::ShapeType::kCylinder:
      child = std::make_unique<btCylinderShapeZ>(
          btVector3(shape.radius_m, shape.radius_m, 0.5 * shape.length_m));
      break;
  }
  child->setMargin(kCollisionMargin);
  compound_->addChildShape(ToBt(X_FS), child.get());
  children_.push_back(std::move(child));
}

std::unique_ptr<CompoundShape> MakeBodyShape(const robots::RobotModel& model,
                                             const robots::RigidBodies& bodies, int body,
                                             const Eigen::Isometry3d& X_BF) {
  auto out = std::make_unique<CompoundShape>();
  const Eigen::Isometry3d X_FB = X_BF.inverse();
  for (int l : bodies.bodies[static_cast<size_t>(body)].links) {
    for (const robots::Shape& s : model.link(l).collisions) {
      out->Add(s, X_FB * bodies.X_BL[static_cast<size_t>(l)] * s.X_LS);
    }
  }
  return out;
}

std::unique_ptr<CompoundShape> MakeLinkShape(const robots::RobotModel& model, int link) {
  auto out = std::make_unique<CompoundShape>();
  for (const robots::Shape& s : model.link(link).collisions) out->Add(s, s.X_LS);
  return out;
}

}  // namespace naobox::bullet
