#include "naobox/planner/collision.h"

#include <algorithm>
#include <limits>

#include <btBulletCollisionCommon.h>

#include "naobox/bullet/shapes.h"

namespace naobox::planner {
namespace {

// Collects the pairs closer than a distance, keeping the closest per pair.
struct PairCollector : btCollisionWorld::ContactResultCallback {
  PairCollector(int moving_link, double max_distance_m, std::vector<LinkContact>* out)
      : moving_link_(moving_link), max_distance_m_(max_distance_m), out_(out) {
    m_closestDistanceThreshold = std::max(0.0, max_distance_m);
  }
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                           const btCollisionObjectWrapper* b, int, int) override {
    const double d = cp.getDistance();
    if (d > max_distance_m_) return 0;
    // The fixed link is whichever object is not the query object.
    const int index_a = a->getCollisionObject()->getUserIndex();
    const int index_b = b->getCollisionObject()->getUserIndex();
    const int fixed = index_a >= 0 ? index_a : index_b;
    for (LinkContact& c : *out_) {
      if (c.moving_link == moving_link_ && c.fixed_link == fixed) {
        c.distance_m = std::min(c.distance_m, d);
        return 0;
      }
    }
    out_->push_back({moving_link_, fixed, d});
    return 0;
  }
  int moving_link_;
  double max_distance_m_;
  std::vector<LinkContact>* out_;
};

}  // namespace

struct CollisionScene::Impl {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};
  const robots::RobotModel* moving_model = nullptr;
  std::vector<int> moving_links;  // with shapes only
  std::vector<std::unique_ptr<bullet::CompoundShape>> shapes;
  // Query objects only (the world is used for its dispatcher): moving links
  // carry user index -1, fixed links their link index.
  std::vector<std::unique_ptr<btCollisionObject>> moving_objects;
  std::vector<std::unique_ptr<btCollisionObject>> fixed_objects;
  std::vector<btVector3> fixed_min, fixed_max;  // world AABBs of the fixed links

  // contactTest's broadphase query does not widen the AABBs by the distance
  // threshold, so pairs are screened here (AABBs grown by the threshold) and
  // tested one by one with contactPairTest.
  void Query(double max_distance_m, std::vector<LinkContact>* out) {
    const btVector3 grow(std::max(0.0, max_distance_m), std::max(0.0, max_distance_m),
                         std::max(0.0, max_distance_m));
    for (size_t i = 0; i < moving_objects.size(); ++i) {
      btCollisionObject* moving_object = moving_objects[i].get();
      btVector3 min_a, max_a;
      moving_object->getCollisionShape()->getAabb(moving_object->getWorldTransform(), min_a, max_a);
      min_a -= grow;
      max_a += grow;
      PairCollector collector(moving_links[i], max_distance_m, out);
      for (size_t j = 0; j < fixed_objects.size(); ++j) {
        if (!TestAabbAgainstAabb2(min_a, max_a, fixed_min[j], fixed_max[j])) continue;
        world.contactPairTest(moving_object, fixed_objects[j].get(), collector);
      }
    }
  }
};

CollisionScene::CollisionScene(const robots::RobotModel& moving, std::vector<int> moving_links,
                               const robots::RobotModel& fixed, const Eigen::Isometry3d& X_WF,
                               const Eigen::VectorXd& q_fixed)
    : impl_(std::make_unique<Impl>()) {
  impl_->moving_model = &moving;
  for (int link : moving_links) {
    if (moving.link(link).collisions.empty()) continue;
    impl_->shapes.push_back(bullet::MakeLinkShape(moving, link));
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(impl_->shapes.back()->get());
    object->setUserIndex(-1);
    impl_->moving_links.push_back(link);
    impl_->moving_objects.push_back(std::move(object));
  }
  robots::Kinematics kin;
  robots::ForwardKinematics(fixed, X_WF, q_fixed, &kin);
  for (size_t link = 0; link < fixed.links().size(); ++link) {
    if (fixed.link(static_cast<int>(link)).collisions.empty()) continue;
    impl_->shapes.push_back(bullet::MakeLinkShape(fixed, static_cast<int>(link)));
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(impl_->shapes.back()->get());
    object->setWorldTransform(bullet::ToBt(kin.X_WL[link]));
    object->setUserIndex(static_cast<int>(link));
    btVector3 lo, hi;
    object->getCollisionShape()->getAabb(object->getWorldTransform(), lo, hi);
    impl_->fixed_min.push_back(lo);
    impl_->fixed_max.push_back(hi);
    impl_->fixed_objects.push_back(std::move(object));
  }
}

CollisionScene::~CollisionScene() = default;

void CollisionScene::SetMoving(const robots::Kinematics& kin) {
  for (size_t i = 0; i < impl_->moving_objects.size(); ++i) {
    const auto link = static_cast<size_t>(impl_->moving_links[i]);
    impl_->moving_objects[i]->setWorldTransform(bullet::ToBt(kin.X_WL[link]));
  }
}

void CollisionScene::SetMoving(const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q) {
  robots::Kinematics kin;
  robots::ForwardKinematics(*impl_->moving_model, X_WB, q, &kin);
  SetMoving(kin);
}

std::vector<LinkContact> CollisionScene::Contacts(double max_distance_m) const {
  std::vector<LinkContact> out;
  impl_->Query(max_distance_m, &out);
  std::sort(out.begin(), out.end(), [](const LinkContact& a, const LinkContact& b) {
    if (a.distance_m != b.distance_m) return a.distance_m < b.distance_m;
    if (a.fixed_link != b.fixed_link) return a.fixed_link < b.fixed_link;
    return a.moving_link < b.moving_link;
  });
  return out;
}

bool CollisionScene::Touches(int fixed_link) const {
  for (const LinkContact& c : Contacts()) {
    if (c.fixed_link == fixed_link) return true;
  }
  return false;
}

int CollisionScene::FirstTouchedExcept(const std::vector<int>& except, double within_m) const {
  int first = -1;
  for (const LinkContact& c : Contacts(within_m)) {
    if (std::find(except.begin(), except.end(), c.fixed_link) != except.end()) continue;
    if (first < 0 || c.fixed_link < first) first = c.fixed_link;
  }
  return first;
}

double CollisionScene::Distance(int fixed_link, double max_distance_m) const {
  double best = max_distance_m;
  for (const LinkContact& c : Contacts(max_distance_m)) {
    if (c.fixed_link == fixed_link) best = std::min(best, c.distance_m);
  }
  return best;
}

const std::vector<int>& CollisionScene::moving_links() const { return impl_->moving_links; }

}  // namespace naobox::planner
