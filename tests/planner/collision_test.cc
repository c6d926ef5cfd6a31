#include "naobox/planner/collision.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "test_setup.h"

namespace naobox::planner {
namespace {

using testing::Nao;
using testing::Pose;

// GJK on spheres and boxes converges to ~1e-9 m; the margin is part of the
// shape (shapes.h), so distances are those of the URDF's primitives.
constexpr double kDistanceTolerance_m = 1e-6;

Eigen::Isometry3d At(double x, double y = 0.0, double z = 0.0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << x, y, z;
  return X;
}

TEST(CollisionTest, SphereDistancesAreAnalytic) {
  // Two heads (spheres r = 0.06 at the same height) side by side along x.
  const int head = Nao().FindLink("head");
  const Eigen::VectorXd q = Pose("guard");
  CollisionScene scene(Nao(), {head}, Nao(), At(0.0), q);
  for (double dx : {0.30, 0.2, 0.15, 0.121}) {
    scene.SetMoving(At(dx), q);
    EXPECT_NEAR(scene.Distance(head, 0.5), dx - 0.12, kDistanceTolerance_m) << dx;
    EXPECT_FALSE(scene.Touches(head));
  }
  scene.SetMoving(At(0.11), q);
  EXPECT_NEAR(scene.Distance(head, 0.5), -0.01, kDistanceTolerance_m);
  EXPECT_TRUE(scene.Touches(head));
}

TEST(CollisionTest, BoxDistancesAreAnalytic) {
  // Torso boxes (0.1 deep) facing each other: gap = offset - 0.1.
  const Eigen::VectorXd q = Pose("zero");
  CollisionScene scene(Nao(), {0}, Nao(), At(0.0), q);
  scene.SetMoving(At(0.13), q);
  EXPECT_NEAR(scene.Distance(0, 0.5), 0.03, kDistanceTolerance_m);
  scene.SetMoving(At(0.0, 0.0, 0.25), q);  // stacked: boxes 0.19 tall, 0.06 apart
  EXPECT_NEAR(scene.Distance(0, 0.5), 0.06, kDistanceTolerance_m);
  scene.SetMoving(At(0.0, 0.0, 0.15), q);
  EXPECT_TRUE(scene.Touches(0));
}

TEST(CollisionTest, ContactsNameTheLinksAndRespectExclusions) {
  // Red's right fist pushed into blue's guard at the Table I distance.
  const Eigen::VectorXd q = Pose("guard");
  const auto& arm = Nao().limb(robots::LimbId::kRArm);
  CollisionScene scene(Nao(), arm.links, Nao(), testing::BluePose(), q);
  // Only links with shapes take part (r_fist is a frame).
  for (int l : scene.moving_links()) EXPECT_FALSE(Nao().link(l).collisions.empty());
  scene.SetMoving(testing::RedPose(), q);
  EXPECT_TRUE(scene.Contacts().empty());
  EXPECT_EQ(scene.FirstTouchedExcept({}), -1);
  // Far apart pairs are reported when asked for, closest first.
  const auto near = scene.Contacts(0.05);
  ASSERT_FALSE(near.empty());
  for (size_t i = 1; i < near.size(); ++i) EXPECT_LE(near[i - 1].distance_m, near[i].distance_m);
  // Slide red forward 6 cm: its right hand meets blue's left hand.
  scene.SetMoving(testing::RedPose() * At(0.06), q);
  const int l_hand = Nao().FindLink("l_hand");
  EXPECT_TRUE(scene.Touches(l_hand));
  std::vector<int> touched;
  for (const LinkContact& c : scene.Contacts()) {
    EXPECT_LE(c.distance_m, kTouchDistance_m);
    EXPECT_TRUE(std::find(scene.moving_links().begin(), scene.moving_links().end(), c.moving_link) !=
                scene.moving_links().end());
    touched.push_back(c.fixed_link);
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  ASSERT_GE(touched.size(), 2u);  // the hand and more of blue's arm
  EXPECT_EQ(scene.FirstTouchedExcept({}), touched[0]);
  EXPECT_EQ(scene.FirstTouchedExcept({touched[0]}), touched[1]);
  EXPECT_EQ(scene.FirstTouchedExcept(touched), -1);
}

TEST(CollisionTest, TouchingLinksAnswersAsTheContactList) {
  // Random right-arm poses against a guard at the Table I distance and
  // closer: the path planners' question, answered from Contacts(0) and by
  // TouchingLinks, must agree.
  const robots::RobotModel& nao = Nao();
  const Eigen::VectorXd guard = Pose("guard");
  const robots::Limb& arm = nao.limb(robots::LimbId::kRArm);
  const int head = nao.limb(robots::LimbId::kHead).tip_link;
  const std::vector<int> striking = AttackingLinks(nao, robots::LimbId::kRArm);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int touching = 0;
  for (double distance : {0.22, 0.25, testing::kTableDistance_m}) {
    CollisionScene scene(nao, arm.links, nao, testing::BluePose(distance), guard);
    for (int n = 0; n < 300; ++n) {
      Eigen::VectorXd q = guard;
      for (int d : arm.dofs) {
        const robots::Joint& j = nao.dof_joint(d);
        q[d] = j.lower_rad + unit(rng) * (j.upper_rad - j.lower_rad);
      }
      scene.SetMoving(testing::RedPose(), q);
      bool target = false;
      int other = -1;
      for (const LinkContact& c : scene.Contacts(kTouchDistance_m)) {
        if (c.fixed_link == head) {
          target = target || std::find(striking.begin(), striking.end(), c.moving_link) != striking.end();
        } else if (other < 0 || c.fixed_link < other) {
          other = c.fixed_link;
        }
      }
      const CollisionScene::Touching t = scene.TouchingLinks(head, striking);
      EXPECT_EQ(t.target, target) << distance << " " << n;
      EXPECT_EQ(t.other, other) << distance << " " << n;
      touching += target || other >= 0;
    }
  }
  EXPECT_GT(touching, 50);  // the poses do reach the defender
}

TEST(CollisionTest, QueryOfSomeLinksAnswersAsTheirsInTheWholeQuery) {
  // JointMoveChecker queries only the links its regions no longer hold:
  // each link's answer and slack must be those of the query of every link.
  const robots::RobotModel& nao = Nao();
  const Eigen::VectorXd guard = Pose("guard");
  const robots::Limb& arm = nao.limb(robots::LimbId::kRArm);
  const std::vector<int> except{nao.limb(robots::LimbId::kHead).tip_link};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int touching = 0, clear = 0;
  for (double distance : {0.22, testing::kTableDistance_m}) {
    CollisionScene scene(nao, arm.links, nao, testing::BluePose(distance), guard);
    const size_t n = scene.moving_links().size();
    for (int k = 0; k < 200; ++k) {
      Eigen::VectorXd q = guard;
      for (int d : arm.dofs) {
        const robots::Joint& j = nao.dof_joint(d);
        q[d] = j.lower_rad + unit(rng) * (j.upper_rad - j.lower_rad);
      }
      scene.SetMoving(testing::RedPose(), q);
      for (double within : {0.0, 0.005}) {
        std::vector<double> slack, part_slack;
        const bool touched = scene.FirstTouchedExcept(except, within, &slack) >= 0;
        bool any = false;
        for (size_t i = 0; i < n; ++i) {
          std::vector<char> only(n, 0);
          only[i] = 1;
          const bool link_touched = scene.FirstTouchedExcept(except, within, &part_slack, only) >= 0;
          any = any || link_touched;
          if (!touched) {
            EXPECT_FALSE(link_touched);
            EXPECT_EQ(part_slack[i], slack[i]) << distance << " " << k << " " << i;
          }
        }
        EXPECT_EQ(any, touched) << distance << " " << k;
        (touched ? touching : clear) += 1;
      }
    }
  }
  EXPECT_GT(touching, 20);
  EXPECT_GT(clear, 20);
}

}  // namespace
}  // namespace naobox::planner
