#include "naobox/planner/potential_field.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace naobox::planner {
namespace {

constexpr double kExact = 1e-12;  // plain arithmetic on O(1) numbers

TEST(PotentialFieldTest, SliceAxesAreTheReportsXAndZ) {
  const SlicePlane plane = SlicePlane::Through(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(2, 0, 0));
  EXPECT_LT((plane.normal_W - Eigen::Vector3d::UnitX()).norm(), kExact);
  EXPECT_LT((plane.e1_W - Eigen::Vector3d::UnitY()).norm(), kExact);
  EXPECT_LT((plane.e2_W - Eigen::Vector3d::UnitZ()).norm(), kExact);
  EXPECT_LT((plane.Project(Eigen::Vector3d(5, 2.5, 2)) - Eigen::Vector2d(0.5, -1)).norm(), kExact);
  // A tilted attack keeps e1 horizontal and the frame right-handed.
  const SlicePlane tilted = SlicePlane::Through(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 0.2, -0.3));
  EXPECT_NEAR(tilted.e1_W.z(), 0.0, kExact);
  EXPECT_LT((tilted.normal_W.cross(tilted.e1_W) - tilted.e2_W).norm(), kExact);
  EXPECT_GT(tilted.e2_W.z(), 0.0);
  // A vertical attack falls back to e1 = +y.
  const SlicePlane up = SlicePlane::Through(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  EXPECT_LT((up.e1_W - Eigen::Vector3d::UnitY()).norm(), kExact);
}

TEST(PotentialFieldTest, ZeroWindowGivesTheCrossingPoint) {
  const SlicePlane plane = SlicePlane::Through(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  // From (-1, 0.1, 0.2) to (1, 0.3, 0.2): crosses x = 0 at (0, 0.2, 0.2).
  const std::vector<Segment> crossing{{Eigen::Vector3d(-1, 0.1, 0.2), Eigen::Vector3d(1, 0.3, 0.2)}};
  const auto points = ObstaclePoints(plane, crossing);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_LT((points[0] - Eigen::Vector2d(0.2, 0.2)).norm(), kExact);
  // Missing the plane: no obstacle.
  const std::vector<Segment> ahead{{Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0.2, 0.1, 0)}};
  EXPECT_TRUE(ObstaclePoints(plane, ahead).empty());
}

TEST(PotentialFieldTest, WindowSeesAForearmAheadAndTakesItsNearestPoint) {
  const SlicePlane plane = SlicePlane::Through(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  // A "vertical forearm" 0.08 ahead, from z = -0.1 to z = 0.1 at y = 0.05.
  const std::vector<Segment> forearm{{Eigen::Vector3d(0.08, 0.05, -0.1), Eigen::Vector3d(0.08, 0.05, 0.1)}};
  EXPECT_TRUE(ObstaclePoints(plane, forearm, 0.0, 0.05).empty());  // beyond the window
  const auto points = ObstaclePoints(plane, forearm, 0.0, 0.10);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_LT((points[0] - Eigen::Vector2d(0.05, 0.0)).norm(), kExact);  // its point nearest the fist
  // Only the part inside the window counts: a slanted segment clipped to
  // depths [0, 0.1] ends at t = 0.5.
  const std::vector<Segment> slanted{{Eigen::Vector3d(0.0, 0.1, 0.0), Eigen::Vector3d(0.2, 0.3, 0.0)}};
  const auto clipped = ObstaclePoints(plane, slanted, 0.0, 0.1);
  ASSERT_EQ(clipped.size(), 1u);
  EXPECT_LT((clipped[0] - Eigen::Vector2d(0.1, 0.0)).norm(), kExact);
  // Behind the fist: only with window_behind_m.
  const std::vector<Segment> behind{{Eigen::Vector3d(-0.02, 0.1, 0), Eigen::Vector3d(-0.02, 0.1, 1)}};
  EXPECT_TRUE(ObstaclePoints(plane, behind, 0.0, 0.1).empty());
  EXPECT_EQ(ObstaclePoints(plane, behind, 0.03, 0.1).size(), 1u);
}

TEST(PotentialFieldTest, ForcesFollowEquationsElevenToThirteen) {
  PotentialFieldDef def;
  const Eigen::Vector2d fist(0, 0);
  // Attraction only: a unit vector far away, scaled down within saturation.
  FieldForce f = PotentialFieldForce(def, fist, Eigen::Vector2d(0.3, 0.4), {}, 0.0005);
  EXPECT_LT((f.goal - Eigen::Vector2d(0.6, 0.8)).norm(), kExact);
  EXPECT_LT((f.direction - Eigen::Vector2d(0.6, 0.8)).norm(), kExact);
  f = PotentialFieldForce(def, fist, Eigen::Vector2d(0.0001, 0), {}, 0.0005);
  EXPECT_LT((f.direction - Eigen::Vector2d(0.2, 0)).norm(), kExact);
  // Soft zone (0.08 <= d < 0.10): R = soft_gain / d^2 away from the obstacle.
  f = PotentialFieldForce(def, fist, fist, {Eigen::Vector2d(0.09, 0)}, 0.0005);
  EXPECT_EQ(f.soft, 1);
  EXPECT_EQ(f.strong, 0);
  EXPECT_LT((f.obstacle - Eigen::Vector2d(-def.soft_gain_m2 / (0.09 * 0.09), 0)).norm(), kExact);
  // Strong zone: constant magnitude, direction (-cos, -sin) of the obstacle.
  f = PotentialFieldForce(def, fist, fist, {Eigen::Vector2d(0, 0.05)}, 0.0005);
  EXPECT_EQ(f.strong, 1);
  EXPECT_LT((f.obstacle - Eigen::Vector2d(0, -def.strong_gain)).norm(), kExact);
  EXPECT_LT((f.direction - Eigen::Vector2d(0, -1)).norm(), kExact);  // normalised (eqs. 12-13)
  // Outside both radii: nothing.
  f = PotentialFieldForce(def, fist, fist, {Eigen::Vector2d(0.1, 0)}, 0.0005);
  EXPECT_EQ(f.soft + f.strong, 0);
  // Two symmetric strong obstacles cancel sideways; the attraction remains.
  f = PotentialFieldForce(def, fist, Eigen::Vector2d(0, 1), {Eigen::Vector2d(0.05, 0), Eigen::Vector2d(-0.05, 0)}, 0.0005);
  EXPECT_LT((f.direction - Eigen::Vector2d(0, 1)).norm(), kExact);
}

}  // namespace
}  // namespace naobox::planner
