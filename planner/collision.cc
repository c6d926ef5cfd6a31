#include "naobox/planner/collision.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <btBulletCollisionCommon.h>

#include "naobox/bullet/shapes.h"
#include "naobox/planner/primitive_distance.h"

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

// A link's shapes in world, and a sphere holding them all (the broad phase).
struct PlacedLink {
  int link = -1;
  std::vector<robots::Shape> shapes;  // in the link's frame
  std::vector<WorldPrimitive> placed;
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();
  double radius_m = 0.0;

  void Place(const Eigen::Isometry3d& X_WL) {
    if (placed.size() != shapes.size()) {
      placed.resize(shapes.size());
      for (size_t k = 0; k < shapes.size(); ++k) placed[k] = WorldPrimitive::Place(shapes[k], X_WL * shapes[k].X_LS);
    } else {
      // Only the pose changes (WorldPrimitive::Place's sizes and radii stay).
      for (size_t k = 0; k < shapes.size(); ++k) {
        const Eigen::Isometry3d X_WS = X_WL * shapes[k].X_LS;
        placed[k].center_W = X_WS.translation();
        placed[k].R_WS = X_WS.linear();
      }
    }
    center_W = placed.front().center_W;
    radius_m = 0.0;
    for (const WorldPrimitive& p : placed) {
      radius_m = std::max(radius_m, (p.center_W - center_W).norm() + p.bounding_radius_m);
    }
  }
};

// A lower bound on the distance between two links: the bounding spheres'
// gap when that exceeds `cutoff_m`, else the closest pair of primitives'.
double SpheresGap(const PlacedLink& a, const PlacedLink& b) {
  return (a.center_W - b.center_W).norm() - a.radius_m - b.radius_m;
}

// The same, given the bounding spheres' gap; a bound above enough_m (at
// least cutoff_m) may be a smaller one above it (DistanceLowerBound).
double LinkDistanceLowerBound(const PlacedLink& a, const PlacedLink& b, double spheres, double cutoff_m,
                              double enough_m) {
  if (spheres > cutoff_m) return spheres;
  double best = std::numeric_limits<double>::infinity();
  for (const WorldPrimitive& pa : a.placed) {
    for (const WorldPrimitive& pb : b.placed) best = std::min(best, DistanceLowerBound(pa, pb, enough_m));
  }
  return std::max(best, spheres);
}

double LinkDistanceLowerBound(const PlacedLink& a, const PlacedLink& b, double cutoff_m, double enough_m) {
  return LinkDistanceLowerBound(a, b, SpheresGap(a, b), cutoff_m, enough_m);
}

// The slack of FirstTouchedExcept is only worked out exactly for links this
// close (m); farther ones get the bounding spheres' gap, which is plenty.
constexpr double kSlackHorizon_m = 0.03;

// Bullet's default pools (4096 manifolds and algorithms, some megabytes to
// clear) cost more to set up than a plan's queries: a scene holds a few at a
// time, and the pools fall back to the heap when full.
btDefaultCollisionConstructionInfo SmallPools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 32;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 32;
  return info;
}

}  // namespace

struct CollisionScene::Impl {
  btDefaultCollisionConfiguration configuration{SmallPools()};
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};
  const robots::RobotModel* moving_model = nullptr;
  std::vector<int> moving_links;  // with shapes only
  std::vector<std::unique_ptr<bullet::CompoundShape>> shapes;
  // Query objects only (the world is used for its dispatcher): moving links
  // carry user index -1, fixed links their link index.
  std::vector<std::unique_ptr<btCollisionObject>> moving_objects;
  // The moving links' poses, handed to Bullet only when it is asked about
  // them (most queries are answered by the bounds alone).
  std::vector<Eigen::Isometry3d> moving_X_WL;
  std::vector<bool> moving_posed;  // moving_objects[i] is at moving_X_WL[i]
  std::vector<std::unique_ptr<btCollisionObject>> fixed_objects;
  std::vector<btVector3> fixed_min, fixed_max;  // world AABBs of the fixed links
  // The same links as analytic primitives, in the same order.
  std::vector<PlacedLink> moving_placed, fixed_placed;

  // A sphere holding every moving link (the broad phase's first cut).
  Eigen::Vector3d moving_center_W = Eigen::Vector3d::Zero();
  double moving_radius_m = 0.0;

  void PlaceMovingSphere() {
    if (moving_placed.empty()) return;
    moving_center_W = Eigen::Vector3d::Zero();
    for (const PlacedLink& m : moving_placed) moving_center_W += m.center_W;
    moving_center_W /= static_cast<double>(moving_placed.size());
    moving_radius_m = 0.0;
    for (const PlacedLink& m : moving_placed) {
      moving_radius_m = std::max(moving_radius_m, (m.center_W - moving_center_W).norm() + m.radius_m);
    }
  }

  // A lower bound on the distance from every moving link to fixed object j.
  double SetDistanceLowerBound(size_t j) const {
    const PlacedLink& f = fixed_placed[j];
    return (f.center_W - moving_center_W).norm() - f.radius_m - moving_radius_m;
  }

  // Whether Bullet could report any moving object and fixed object j within
  // max_distance_m (false: none can).
  bool SetMayBeWithin(size_t j, double max_distance_m) const {
    return moving_placed.empty() || SetDistanceLowerBound(j) <= max_distance_m + kBulletScreenMargin_m;
  }

  // Whether Bullet could report moving object i and fixed object j within
  // max_distance_m: the analytic screen.
  bool MayBeWithin(size_t i, size_t j, double max_distance_m) const {
    const double cutoff = max_distance_m + kBulletScreenMargin_m;
    return LinkDistanceLowerBound(moving_placed[i], fixed_placed[j], cutoff, cutoff) <= cutoff;
  }

  // Bullet's contacts of one pair within max_distance_m, appended to out.
  // contactTest's broadphase query does not widen the AABBs by the distance
  // threshold, so pairs are screened here (AABBs grown by the threshold) and
  // tested one by one with contactPairTest.
  void PairQuery(size_t i, size_t j, double max_distance_m, std::vector<LinkContact>* out) {
    const btVector3 grow(std::max(0.0, max_distance_m), std::max(0.0, max_distance_m),
                         std::max(0.0, max_distance_m));
    btCollisionObject* moving_object = moving_objects[i].get();
    if (!moving_posed[i]) {
      moving_object->setWorldTransform(bullet::ToBt(moving_X_WL[i]));
      moving_posed[i] = true;
    }
    btVector3 min_a, max_a;
    moving_object->getCollisionShape()->getAabb(moving_object->getWorldTransform(), min_a, max_a);
    min_a -= grow;
    max_a += grow;
    if (!TestAabbAgainstAabb2(min_a, max_a, fixed_min[j], fixed_max[j])) return;
    PairCollector collector(moving_links[i], max_distance_m, out);
    world.contactPairTest(moving_object, fixed_objects[j].get(), collector);
  }

  void Query(double max_distance_m, std::vector<LinkContact>* out) {
    for (size_t i = 0; i < moving_objects.size(); ++i) {
      for (size_t j = 0; j < fixed_objects.size(); ++j) {
        if (SetMayBeWithin(j, max_distance_m) && MayBeWithin(i, j, max_distance_m)) {
          PairQuery(i, j, max_distance_m, out);
        }
      }
    }
  }

  // Whether Bullet puts moving object i and fixed object j within max_distance_m.
  bool PairWithin(size_t i, size_t j, double max_distance_m, std::vector<LinkContact>* scratch) {
    if (!MayBeWithin(i, j, max_distance_m)) return false;
    scratch->clear();
    PairQuery(i, j, max_distance_m, scratch);
    return !scratch->empty();
  }

  int FirstTouchedExcept(const std::vector<int>& except, double within_m, std::vector<double>* slack_m,
                         const std::vector<char>* only);

  // Index of fixed object for `link`, or -1.
  int FixedIndex(int link) const {
    for (size_t j = 0; j < fixed_placed.size(); ++j) {
      if (fixed_placed[j].link == link) return static_cast<int>(j);
    }
    return -1;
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
    PlacedLink placed;
    placed.link = link;
    placed.shapes = moving.link(link).collisions;
    placed.Place(Eigen::Isometry3d::Identity());
    impl_->moving_placed.push_back(std::move(placed));
  }
  impl_->moving_X_WL.assign(impl_->moving_objects.size(), Eigen::Isometry3d::Identity());
  impl_->moving_posed.assign(impl_->moving_objects.size(), true);  // Bullet's objects start at identity
  impl_->PlaceMovingSphere();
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
    PlacedLink placed;
    placed.link = static_cast<int>(link);
    placed.shapes = fixed.link(static_cast<int>(link)).collisions;
    placed.Place(kin.X_WL[link]);
    impl_->fixed_placed.push_back(std::move(placed));
  }
}

CollisionScene::~CollisionScene() = default;

void CollisionScene::SetMoving(const robots::Kinematics& kin) {
  impl_->moving_X_WL.resize(impl_->moving_objects.size());
  impl_->moving_posed.assign(impl_->moving_objects.size(), false);
  for (size_t i = 0; i < impl_->moving_objects.size(); ++i) {
    const auto link = static_cast<size_t>(impl_->moving_links[i]);
    impl_->moving_X_WL[i] = kin.X_WL[link];
    impl_->moving_placed[i].Place(kin.X_WL[link]);
  }
  impl_->PlaceMovingSphere();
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
  const int j = impl_->FixedIndex(fixed_link);
  if (j < 0) return false;
  std::vector<LinkContact> scratch;
  for (size_t i = 0; i < impl_->moving_objects.size(); ++i) {
    if (impl_->PairWithin(i, static_cast<size_t>(j), kTouchDistance_m, &scratch)) return true;
  }
  return false;
}

int CollisionScene::FirstTouchedExcept(const std::vector<int>& except, double within_m) const {
  return FirstTouchedExcept(except, within_m, nullptr);
}

int CollisionScene::FirstTouchedExcept(const std::vector<int>& except, double within_m,
                                       std::vector<double>* slack_m) const {
  return impl_->FirstTouchedExcept(except, within_m, slack_m, nullptr);
}

int CollisionScene::FirstTouchedExcept(const std::vector<int>& except, double within_m, std::vector<double>* slack_m,
                                       const std::vector<char>& only) const {
  return impl_->FirstTouchedExcept(except, within_m, slack_m, &only);
}

int CollisionScene::Impl::FirstTouchedExcept(const std::vector<int>& except, double within_m,
                                             std::vector<double>* slack_m, const std::vector<char>* only) {
  const size_t n = moving_objects.size();
  const size_t m = fixed_objects.size();
  if (slack_m) slack_m->assign(n, std::numeric_limits<double>::infinity());
  const double cutoff = within_m + kBulletScreenMargin_m;
  // The fixed links that count, and their gap to the sphere round every
  // moving link (NaN: excepted).
  std::array<double, 32> gap_on_stack;
  // Robots of more than 32 links with shapes take the heap.
  std::vector<double> gap_on_heap(m > gap_on_stack.size() ? m : 0, 0.0);
  double* set_gap = m > gap_on_stack.size() ? gap_on_heap.data() : gap_on_stack.data();
  for (size_t j = 0; j < m; ++j) set_gap[j] = std::numeric_limits<double>::quiet_NaN();
  for (size_t j = 0; j < m; ++j) {
    if (std::find(except.begin(), except.end(), fixed_placed[j].link) == except.end()) {
      set_gap[j] = SetDistanceLowerBound(j);
    }
  }
  // A fixed link this far from the set can neither be touched nor have its
  // primitives worked out (beyond every horizon): its set gap stands for all pairs.
  const double far = cutoff + kSlackHorizon_m;
  // Per moving link: its nearest fixed link and the bound worked out there
  // (reused below).
  std::array<size_t, 16> nearest_of;
  std::array<double, 16> nearest_bound;
  nearest_of.fill(m);
  // The bounding spheres' gaps found on the way, for the pairs below.
  std::array<double, 16 * 32> spheres;
  const bool keep_spheres = slack_m && n <= 16 && m <= 32;
  if (slack_m) {
    // Each moving link's nearest fixed link by bounding spheres first: the
    // slack, and with it the horizon below, starts small.
    for (size_t i = 0; i < n; ++i) {
      if (only && !(*only)[i]) continue;
      double nearest = std::numeric_limits<double>::infinity();
      size_t at = m;
      for (size_t j = 0; j < m; ++j) {
        if (!(set_gap[j] <= far)) continue;
        const double g = SpheresGap(moving_placed[i], fixed_placed[j]);
        if (keep_spheres) spheres[i * m + j] = g;
        if (g < nearest) {
          nearest = g;
          at = j;
        }
      }
      if (at == m) continue;
      const double bound = LinkDistanceLowerBound(moving_placed[i], fixed_placed[at], nearest, far,
                                                  std::numeric_limits<double>::infinity());
      (*slack_m)[i] = std::max(0.0, bound - cutoff);
      if (i < nearest_of.size() && !(nearest > far)) {
        nearest_of[i] = at;
        nearest_bound[i] = bound;
      }
    }
  }
  std::vector<LinkContact> scratch;
  // Fixed objects are in link order: the first touched one is the answer.
  for (size_t j = 0; j < m; ++j) {
    if (std::isnan(set_gap[j])) continue;
    const PlacedLink& fixed = fixed_placed[j];
    if (set_gap[j] > far) {
      if (slack_m) {
        for (double& s : *slack_m) s = std::min(s, set_gap[j] - cutoff);
      }
      continue;
    }
    for (size_t i = 0; i < n; ++i) {
      if (only && !(*only)[i]) continue;
      // The primitives are only worked out where they could lower the slack.
      const double horizon =
          slack_m ? cutoff + std::min(kSlackHorizon_m, (*slack_m)[i]) : cutoff;
      // A bound past the slack (or the cutoff) changes nothing below.
      const double enough = slack_m ? cutoff + (*slack_m)[i] : cutoff;
      const PlacedLink& link = moving_placed[i];
      const double bound = i < nearest_of.size() && nearest_of[i] == j ? nearest_bound[i]
                           : keep_spheres ? LinkDistanceLowerBound(link, fixed, spheres[i * m + j], horizon, enough)
                                          : LinkDistanceLowerBound(link, fixed, horizon, enough);
      if (bound > cutoff) {
        if (slack_m) (*slack_m)[i] = std::min((*slack_m)[i], bound - cutoff);
        continue;
      }
      scratch.clear();
      PairQuery(i, j, within_m, &scratch);
      if (!scratch.empty()) return fixed.link;
      if (slack_m) (*slack_m)[i] = 0.0;
    }
  }
  return -1;
}

double CollisionScene::Distance(int fixed_link, double max_distance_m) const {
  return Distance(fixed_link, impl_->moving_links, max_distance_m);
}

double CollisionScene::Distance(int fixed_link, const std::vector<int>& from_links,
                                double max_distance_m) const {
  double best = max_distance_m;
  const int j = impl_->FixedIndex(fixed_link);
  if (j < 0) return best;
  std::vector<LinkContact> found;
  for (size_t i = 0; i < impl_->moving_objects.size(); ++i) {
    if (std::find(from_links.begin(), from_links.end(), impl_->moving_links[i]) == from_links.end()) continue;
    if (!impl_->MayBeWithin(i, static_cast<size_t>(j), max_distance_m)) continue;
    found.clear();
    impl_->PairQuery(i, static_cast<size_t>(j), max_distance_m, &found);
    for (const LinkContact& c : found) best = std::min(best, c.distance_m);
  }
  return best;
}

CollisionScene::Touching CollisionScene::TouchingLinks(int target, const std::vector<int>& from_links) const {
  Touching out;
  std::vector<LinkContact> scratch;
  for (size_t j = 0; j < impl_->fixed_placed.size(); ++j) {
    const int link = impl_->fixed_placed[j].link;
    const bool is_target = link == target;
    if (!is_target && out.other >= 0) continue;  // a lower link already touches
    if (!impl_->SetMayBeWithin(j, kTouchDistance_m)) continue;
    for (size_t i = 0; i < impl_->moving_objects.size(); ++i) {
      if (is_target && std::find(from_links.begin(), from_links.end(), impl_->moving_links[i]) == from_links.end()) {
        continue;
      }
      if (!impl_->PairWithin(i, j, kTouchDistance_m, &scratch)) continue;
      if (is_target) {
        out.target = true;
      } else {
        out.other = link;
      }
      break;
    }
  }
  return out;
}

const std::vector<int>& CollisionScene::moving_links() const { return impl_->moving_links; }

}  // namespace naobox::planner
