// The analytic primitive distances against Bullet's GJK on random poses:
// exact ones within 1e-6 m and 1e-4 in the normal (5e-5 m and 3e-2 against a
// cylinder's curved side, GJK's own tolerance there), lower bounds never
// above Bullet's distance on the physics' own shapes (margins included).
#include "naobox/planner/primitive_distance.h"

#include <random>

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include "naobox/bullet/shapes.h"
#include "naobox/planner/collision.h"
#include "test_setup.h"

namespace naobox::planner {
namespace {

using robots::Shape;
using robots::ShapeType;

Shape MakeShape(ShapeType type, std::mt19937& rng) {
  std::uniform_real_distribution<double> size(0.02, 0.12);
  Shape s;
  s.type = type;
  s.radius_m = 0.5 * size(rng);
  s.length_m = size(rng);
  s.box_size_m = Eigen::Vector3d(size(rng), size(rng), size(rng));
  return s;
}

Eigen::Isometry3d RandomPose(std::mt19937& rng, double spread_m) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  X.translation() = spread_m * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return X;
}

// Bullet's GJK between two convex shapes (positive when apart), with its normal (b to a).
double Gjk(const btConvexShape& a, const Eigen::Isometry3d& X_a, const btConvexShape& b,
           const Eigen::Isometry3d& X_b, Eigen::Vector3d* normal_ba) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&a, &b, &simplex, &epa);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = bullet::ToBt(X_a);
  input.m_transformB = bullet::ToBt(X_b);
  btPointCollector out;
  gjk.getClosestPoints(input, out, nullptr);
  EXPECT_TRUE(out.m_hasResult);
  if (normal_ba) *normal_ba = bullet::FromBt(out.m_normalOnBInWorld);
  return out.m_distance;
}

TEST(PrimitiveDistanceTest, SphereAgainstSphereBoxCylinderMatchesGjk) {
  std::mt19937 rng(1);
  int compared = 0;
  for (ShapeType type : {ShapeType::kSphere, ShapeType::kBox, ShapeType::kCylinder}) {
    for (int k = 0; k < 2000; ++k) {
      const Shape sa = MakeShape(ShapeType::kSphere, rng), sb = MakeShape(type, rng);
      const Eigen::Isometry3d Xa = RandomPose(rng, 0.15), Xb = RandomPose(rng, 0.15);
      const WorldPrimitive a = WorldPrimitive::Place(sa, Xa), b = WorldPrimitive::Place(sb, Xb);
      const ClosestPoints c = SphereDistance(a, b);
      if (c.distance_m < 1e-4) continue;  // GJK's penetration depths are another story
      // Sharp boxes and cylinders: margin 0 (Bullet rounds corners by its margin).
      btSphereShape bullet_a(sa.radius_m);
      std::unique_ptr<btConvexShape> bullet_b;
      if (type == ShapeType::kSphere) bullet_b = std::make_unique<btSphereShape>(sb.radius_m);
      if (type == ShapeType::kBox) bullet_b = std::make_unique<btBoxShape>(bullet::ToBt(Eigen::Vector3d(0.5 * sb.box_size_m)));
      if (type == ShapeType::kCylinder) {
        bullet_b = std::make_unique<btCylinderShapeZ>(btVector3(sb.radius_m, sb.radius_m, 0.5 * sb.length_m));
      }
      if (type != ShapeType::kSphere) bullet_b->setMargin(0.0);
      Eigen::Vector3d normal_ba;
      const double gjk = Gjk(bullet_a, Xa, *bullet_b, Xb, &normal_ba);
      // GJK stops within its tolerance above the distance; on a sharp
      // cylinder's curved side that is up to ~2e-5 m (and its normal ~1e-2 off).
      const bool curved = type == ShapeType::kCylinder;
      EXPECT_LE(c.distance_m, gjk + 1e-9) << "shape type " << static_cast<int>(type) << ", pose " << k;
      EXPECT_NEAR(c.distance_m, gjk, curved ? 5e-5 : 1e-6) << "shape type " << static_cast<int>(type) << ", pose " << k;
      EXPECT_LT((c.normal_W + normal_ba).norm(), curved ? 3e-2 : 1e-4) << "shape type " << static_cast<int>(type);
      // The witness points are the distance apart along the normal.
      EXPECT_NEAR((c.on_b_W - c.on_a_W).dot(c.normal_W), c.distance_m, 1e-12);
      ++compared;
    }
  }
  EXPECT_GT(compared, 3000);
}

TEST(PrimitiveDistanceTest, SegmentSegmentMatchesCapsuleGjk) {
  std::mt19937 rng(2);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Isometry3d Xa = RandomPose(rng, 0.15), Xb = RandomPose(rng, 0.15);
    const double ra = 0.02, rb = 0.03, ha = 0.04, hb = 0.05;
    const Eigen::Vector3d pa = Xa * Eigen::Vector3d(0, 0, -ha), qa = Xa * Eigen::Vector3d(0, 0, ha);
    const Eigen::Vector3d pb = Xb * Eigen::Vector3d(0, 0, -hb), qb = Xb * Eigen::Vector3d(0, 0, hb);
    const ClosestPoints c = SegmentSegment(pa, qa, pb, qb);
    if (c.distance_m - ra - rb < 1e-4) continue;
    btCapsuleShapeZ a(ra, 2 * ha), b(rb, 2 * hb);
    Eigen::Vector3d normal_ba;
    EXPECT_NEAR(c.distance_m - ra - rb, Gjk(a, Xa, b, Xb, &normal_ba), 1e-6) << k;
    EXPECT_LT((c.normal_W + normal_ba).norm(), 1e-4) << k;
  }
}

// A bound asked to stop above enough_m is the full bound wherever that is
// at most enough_m, and above enough_m (never above the full bound) elsewhere.
TEST(PrimitiveDistanceTest, AnEarlyBoundIsTheFullOneUpToEnough) {
  std::mt19937 rng(5);
  const ShapeType types[] = {ShapeType::kSphere, ShapeType::kBox, ShapeType::kCylinder};
  int early = 0;
  for (ShapeType ta : types) {
    for (ShapeType tb : types) {
      for (int k = 0; k < 2000; ++k) {
        const WorldPrimitive a = WorldPrimitive::Place(MakeShape(ta, rng), RandomPose(rng, 0.15));
        const WorldPrimitive b = WorldPrimitive::Place(MakeShape(tb, rng), RandomPose(rng, 0.15));
        const double full = DistanceLowerBound(a, b);
        for (double enough : {-0.01, 0.0, 0.005, 0.03}) {
          const double bound = DistanceLowerBound(a, b, enough);
          if (full <= enough) {
            EXPECT_EQ(bound, full) << k;
          } else {
            EXPECT_GT(bound, enough) << k;
            EXPECT_LE(bound, full) << k;
            early += bound != full;
          }
        }
      }
    }
  }
  EXPECT_GT(early, 1000);  // the early answers are taken
}

// Every pair of primitive types, sharp: the lower bound is never above GJK's
// distance, and it is exact where a sphere takes part.
TEST(PrimitiveDistanceTest, LowerBoundsNeverExceedGjk) {
  std::mt19937 rng(3);
  const ShapeType types[] = {ShapeType::kSphere, ShapeType::kBox, ShapeType::kCylinder};
  for (ShapeType ta : types) {
    for (ShapeType tb : types) {
      double slack_sum = 0.0;
      int n = 0;
      for (int k = 0; k < 1500; ++k) {
        const Shape sa = MakeShape(ta, rng), sb = MakeShape(tb, rng);
        const Eigen::Isometry3d Xa = RandomPose(rng, 0.15), Xb = RandomPose(rng, 0.15);
        const auto make = [](const Shape& s) -> std::unique_ptr<btConvexShape> {
          switch (s.type) {
            case ShapeType::kSphere: return std::make_unique<btSphereShape>(s.radius_m);
            case ShapeType::kBox: return std::make_unique<btBoxShape>(bullet::ToBt(Eigen::Vector3d(0.5 * s.box_size_m)));
            case ShapeType::kCylinder:
              return std::make_unique<btCylinderShapeZ>(btVector3(s.radius_m, s.radius_m, 0.5 * s.length_m));
          }
          return nullptr;
        };
        auto ba = make(sa), bb = make(sb);
        if (ta != ShapeType::kSphere) ba->setMargin(0.0);
        if (tb != ShapeType::kSphere) bb->setMargin(0.0);
        const double gjk = Gjk(*ba, Xa, *bb, Xb, nullptr);
        if (gjk < 1e-4) continue;
        const double bound = DistanceLowerBound(WorldPrimitive::Place(sa, Xa), WorldPrimitive::Place(sb, Xb));
        EXPECT_LE(bound, gjk + 1e-6) << "types " << static_cast<int>(ta) << "-" << static_cast<int>(tb) << ", pose " << k;
        const bool curved = ta == ShapeType::kCylinder || tb == ShapeType::kCylinder;
        if (ta == ShapeType::kSphere || tb == ShapeType::kSphere) {
          EXPECT_NEAR(bound, gjk, curved ? 5e-5 : 1e-6);
        }
        slack_sum += gjk - bound;
        ++n;
      }
      ASSERT_GT(n, 200);
      // A bound that is useful: on average within 10 mm of the distance.
      EXPECT_LT(slack_sum / n, 0.01) << "types " << static_cast<int>(ta) << "-" << static_cast<int>(tb);
    }
  }
}

// On the Nao's own link shapes in the planner's scene (Bullet margins
// included): every distance Bullet reports is at least the analytic bound
// less 1e-6 m, so the screen (kBulletScreenMargin_m = 1e-4 m) is sound.
TEST(PrimitiveDistanceTest, SceneScreenKeepsEveryBulletContact) {
  using testing::Nao;
  const robots::RobotModel& m = Nao();
  std::mt19937 rng(4);
  const robots::Limb& arm = m.limb(robots::LimbId::kRArm);
  robots::Kinematics blue_kin;
  robots::ForwardKinematics(m, testing::BluePose(0.2), testing::Pose("guard"), &blue_kin);
  CollisionScene scene(m, arm.links, m, testing::BluePose(0.2), testing::Pose("guard"));
  int reported = 0;
  for (int k = 0; k < 1500; ++k) {
    Eigen::VectorXd q = testing::Pose("guard");
    for (int d : arm.dofs) {
      const robots::Joint& j = m.dof_joint(d);
      q[d] = std::uniform_real_distribution<double>(j.lower_rad, j.upper_rad)(rng);
    }
    robots::Kinematics kin;
    robots::ForwardKinematics(m, testing::RedPose(), q, &kin);
    scene.SetMoving(kin);
    for (const LinkContact& c : scene.Contacts(0.05)) {
      const WorldPrimitive a = WorldPrimitive::Place(m.link(c.moving_link).collisions.front(),
                                                     kin.X_WL[static_cast<size_t>(c.moving_link)] *
                                                         m.link(c.moving_link).collisions.front().X_LS);
      const WorldPrimitive b = WorldPrimitive::Place(m.link(c.fixed_link).collisions.front(),
                                                     blue_kin.X_WL[static_cast<size_t>(c.fixed_link)] *
                                                         m.link(c.fixed_link).collisions.front().X_LS);
      // Penetration depths (EPA) differ from the bound's; the screen only
      // needs the bound below every distance Bullet reports, or below 0.
      EXPECT_GE(std::max(c.distance_m, 0.0), DistanceLowerBound(a, b) - 1e-6)
          << m.link(c.moving_link).name << " - " << m.link(c.fixed_link).name << ", pose " << k;
      ++reported;
    }
  }
  EXPECT_GT(reported, 500);
}

}  // namespace
}  // namespace naobox::planner
