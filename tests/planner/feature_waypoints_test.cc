#include "naobox/planner/feature_waypoints.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "test_setup.h"

namespace naobox::planner {
namespace {

using testing::Nao;
using testing::Pose;

std::vector<Eigen::VectorXd> Path2d(const std::vector<Eigen::Vector2d>& corners, int per_leg) {
  std::vector<Eigen::VectorXd> path;
  for (size_t c = 0; c + 1 < corners.size(); ++c) {
    for (int k = 0; k < per_leg; ++k) {
      path.push_back(corners[c] + (corners[c + 1] - corners[c]) * (static_cast<double>(k) / per_leg));
    }
  }
  path.push_back(corners.back());
  return path;
}

// Free unless the straight move passes through the square [0.4, 0.6]^2.
bool AvoidsSquare(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  for (int k = 0; k <= 1000; ++k) {
    const Eigen::VectorXd p = a + (b - a) * (k / 1000.0);
    if (p[0] > 0.4 && p[0] < 0.6 && p[1] > 0.4 && p[1] < 0.6) return false;
  }
  return true;
}

TEST(FeatureWaypointsTest, AFreePathKeepsOnlyItsEnds) {
  const auto path = Path2d({{0, 0}, {1, 1}}, 100);
  const auto features = ExtractFeatureWaypoints(path, [](const auto&, const auto&) { return true; });
  EXPECT_EQ(features, (std::vector<int>{0, 100}));
  EXPECT_EQ(ExtractFeatureWaypoints({path[0]}, AvoidsSquare), std::vector<int>{0});
  EXPECT_TRUE(ExtractFeatureWaypoints({}, AvoidsSquare).empty());
}

TEST(FeatureWaypointsTest, ADetourAroundAnObstacleKeepsItsCorner) {
  // Around the square by (1, 0): the goal (1, 1) sees back down to (1, 0.x)
  // and then along the bottom leg as far as the square lets it.
  const auto path = Path2d({{0, 0}, {1, 0}, {1, 1}}, 100);
  const auto features = ExtractFeatureWaypoints(path, AvoidsSquare);
  ASSERT_GE(features.size(), 3u);
  EXPECT_EQ(features.front(), 0);
  EXPECT_EQ(features.back(), 200);
  // Every consecutive pair is joined by a free move, and it is minimal here:
  // three waypoints (start, one on the way, goal).
  for (size_t i = 0; i + 1 < features.size(); ++i) {
    EXPECT_TRUE(AvoidsSquare(path[static_cast<size_t>(features[i])], path[static_cast<size_t>(features[i + 1])]));
  }
  EXPECT_EQ(features.size(), 3u);
  // The middle one is the last waypoint the goal still sees when looking back
  // (Figure 3 b-c): the one before it is blocked from the goal.
  const size_t middle = static_cast<size_t>(features[1]);
  EXPECT_FALSE(AvoidsSquare(path.back(), path[middle - 1]));
}

TEST(FeatureWaypointsTest, BlockedNeighboursArePushedThemselves) {
  // Nothing but neighbours connect: every waypoint is a feature.
  const auto path = Path2d({{0, 0}, {1, 0}}, 5);
  const auto features = ExtractFeatureWaypoints(path, [](const auto&, const auto&) { return false; });
  EXPECT_EQ(features, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

TEST(FeatureWaypointsTest, JointMovesAreCheckedAtTheResolution) {
  const Eigen::VectorXd q = Pose("guard");
  CollisionScene scene(Nao(), Nao().limb(robots::LimbId::kRArm).links, Nao(), testing::BluePose(), q);
  const JointMoveChecker check(Nao(), testing::RedPose(), &scene, {}, 0.005);
  Eigen::VectorXd to = q;
  to[Nao().FindDof("RShoulderPitch")] += 0.1;  // 20 intervals, 21 configurations
  EXPECT_TRUE(check(q, to));
  EXPECT_EQ(check.queries(), 21);
  // Swinging the arm straight forward meets blue's guard.
  Eigen::VectorXd punch = q;
  punch[Nao().FindDof("RShoulderPitch")] = 0.0;
  punch[Nao().FindDof("RElbowRoll")] = 0.05;
  punch[Nao().FindDof("RElbowYaw")] = 0.0;
  EXPECT_FALSE(check(q, punch));
  // ... unless blue's links are allowed.
  std::vector<int> all;
  for (size_t l = 0; l < Nao().links().size(); ++l) all.push_back(static_cast<int>(l));
  const JointMoveChecker anything(Nao(), testing::RedPose(), &scene, all, 0.005);
  EXPECT_TRUE(anything(q, punch));
}

// The checker skips samples by its bound and by the regions cleared on
// earlier moves: its answers are those of querying every sample, on the
// moves the extraction makes (from one reference to each earlier waypoint
// of a potential-field path round blue's guard, side by side).
TEST(FeatureWaypointsTest, SkippedSamplesAnswerAsEveryQueriedSample) {
  PunchRequest request;
  request.planner = PathPlanner::kPotentialField;
  const PunchPlan plan = PlanPunch(Nao(), testing::RedPose(), Pose("guard"), testing::Blue(), request);
  ASSERT_EQ(plan.status, PlanStatus::kReachedTarget);
  const std::vector<Eigen::VectorXd>& path = plan.raw_waypoints;
  CollisionScene scene(Nao(), plan.limb_links, Nao(), testing::BluePose(), Pose("guard"));
  const std::vector<int> allowed{plan.target_link};
  const double resolution = request.feature_check_resolution_rad, clearance = request.feature_clearance_m;
  const JointMoveChecker check(Nao(), testing::RedPose(), &scene, allowed, resolution, clearance);
  const auto every_sample = [&](const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
    const int intervals =
        std::max(1, static_cast<int>(std::ceil((to - from).cwiseAbs().maxCoeff() / resolution - 1e-9)));
    for (int k = 0; k <= intervals; ++k) {
      const double s = static_cast<double>(k) / intervals;
      Eigen::VectorXd at(from.size());
      for (Eigen::Index i = 0; i < at.size(); ++i) at[i] = from[i] + s * (to[i] - from[i]);
      scene.SetMoving(testing::RedPose(), at);
      if (scene.FirstTouchedExcept(allowed, clearance) >= 0) return false;
    }
    return true;
  };
  int free = 0, blocked = 0;
  for (const size_t reference : {path.size() - 1, path.size() / 2}) {
    for (size_t i = reference; i-- > 0;) {
      const bool expected = every_sample(path[reference], path[i]);
      EXPECT_EQ(check(path[reference], path[i]), expected) << reference << " to " << i;
      (expected ? free : blocked) += 1;
    }
  }
  // Both answers come up.
  EXPECT_GT(free, 50);
  EXPECT_GT(blocked, 10);
}

}  // namespace
}  // namespace naobox::planner
