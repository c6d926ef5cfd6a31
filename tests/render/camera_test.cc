#include "naobox/render/camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>

#include "two_robot_scene.h"

namespace naobox::render {
namespace {

TEST(CameraPresetTest, EveryListedNameParsesBackToItself) {
  ASSERT_EQ(CameraPresetNames().size(), 6u);
  for (std::string_view name : CameraPresetNames()) {
    const std::optional<CameraPreset> preset = ParseCameraPreset(name);
    ASSERT_TRUE(preset.has_value()) << name;
    EXPECT_EQ(CameraPresetName(*preset), name);
  }
  EXPECT_EQ(ParseCameraPreset("side"), CameraPreset::kSide);
  EXPECT_EQ(ParseCameraPreset("attacker"), CameraPreset::kAttacker);
  EXPECT_EQ(ParseCameraPreset("strike"), CameraPreset::kStrike);
  EXPECT_EQ(CameraPresetNames().back(), "strike");
}

TEST(CameraPresetTest, UnknownNamesFail) {
  EXPECT_FALSE(ParseCameraPreset("").has_value());
  EXPECT_FALSE(ParseCameraPreset("Side").has_value());  // names are case-sensitive
  EXPECT_FALSE(ParseCameraPreset("sideways").has_value());
  EXPECT_FALSE(ParseCameraPreset("top").has_value());
}

// Projects p_W with the camera; returns normalised device coordinates.
Eigen::Vector3d Project(const CameraView& camera, double aspect, const Eigen::Vector3d& p_W) {
  const Eigen::Vector4d clip =
      ClipFromView(camera, aspect) * ViewFromWorld(camera) * p_W.homogeneous();
  EXPECT_GT(clip.w(), 0.0) << "point behind the camera";
  return clip.head<3>() / clip.w();
}

// Every preset keeps every primitive's centre and the extremities of both
// robots (feet, head tops, gloves) inside the image.
TEST(FitCameraTest, BothRobotsStayInViewForEveryPreset) {
  const Scene scene = testing::MakeTwoRobotScene();
  for (double aspect : {4.0 / 3.0, 16.0 / 9.0, 0.75}) {
    for (std::string_view name : CameraPresetNames()) {
      const CameraView camera = FitCamera(*ParseCameraPreset(name), scene, aspect);
      for (const Primitive& primitive : scene.primitives) {
        const Eigen::Vector3d ndc = Project(camera, aspect, primitive.X_WP.translation());
        EXPECT_LT(ndc.cwiseAbs().head<2>().maxCoeff(), 1.0) << name << " aspect " << aspect;
        EXPECT_LT(std::abs(ndc.z()), 1.0) << name << " (outside the depth range)";
      }
    }
  }
}

TEST(FitCameraTest, SideViewPutsRedOnTheLeftAndUpUp) {
  const Scene scene = testing::MakeTwoRobotScene();
  const CameraView camera = FitCamera(CameraPreset::kSide, scene, 4.0 / 3.0);
  const Eigen::Vector3d red = Project(camera, 4.0 / 3.0, Eigen::Vector3d(0.0, 0.0, 0.3));
  const Eigen::Vector3d blue =
      Project(camera, 4.0 / 3.0, Eigen::Vector3d(testing::kTorsoDistanceM, 0.0, 0.3));
  const Eigen::Vector3d head = Project(camera, 4.0 / 3.0, Eigen::Vector3d(0.0, 0.0, 0.55));
  EXPECT_LT(red.x(), blue.x());
  EXPECT_GT(head.y(), red.y());
}

TEST(FitCameraTest, OrbitIsAFunctionOfSceneTime) {
  Scene scene = testing::MakeTwoRobotScene(2.0);
  const CameraView a = FitCamera(CameraPreset::kOrbit, scene, 4.0 / 3.0);
  const CameraView b = FitCamera(CameraPreset::kOrbit, scene, 4.0 / 3.0);
  EXPECT_EQ(a.p_WE, b.p_WE);
  scene.time_s = 8.0;  // a quarter turn later
  const CameraView c = FitCamera(CameraPreset::kOrbit, scene, 4.0 / 3.0);
  const Eigen::Vector2d a_dir = (a.p_WE - a.p_WT).head<2>().normalized();
  const Eigen::Vector2d c_dir = (c.p_WE - c.p_WT).head<2>().normalized();
  const double turned = std::acos(std::clamp(a_dir.dot(c_dir), -1.0, 1.0));
  constexpr double kAngleTolerance = 1e-9;  // pure trigonometry, no iteration
  EXPECT_NEAR(turned, kOrbitRateRadPerS * 6.0, kAngleTolerance);
  // The bounding-sphere fit keeps the distance while the view turns.
  EXPECT_NEAR((a.p_WE - a.p_WT).norm(), (c.p_WE - c.p_WT).norm(), 1e-9);
}

// The overhead view holds the ring, mat and corner posts (their feet and
// their tops, all round), not only the robots.
TEST(FitCameraTest, OverheadShowsTheWholeRing) {
  Scene scene = testing::MakeTwoRobotScene();
  for (double half_size : {0.8, 1.2, 0.3}) {
    scene.ring.half_size_m = half_size;
    for (double aspect : {4.0 / 3.0, 16.0 / 9.0, 0.75, 1.0}) {
      const CameraView camera = FitCamera(CameraPreset::kOverhead, scene, aspect);
      for (const Eigen::Vector2d& post : RingPostCorners(scene.ring)) {
        for (double z : {0.0, RingPostHeight(scene.ring)}) {
          for (const Eigen::Vector2d& side : {Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1),
                                              Eigen::Vector2d(1, -1), Eigen::Vector2d(-1, -1)}) {
            const Eigen::Vector2d p = post + kRingPostRadiusM * side;
            const Eigen::Vector3d ndc = Project(camera, aspect, Eigen::Vector3d(p.x(), p.y(), z));
            EXPECT_LT(ndc.cwiseAbs().head<2>().maxCoeff(), 1.0)
                << "post at " << post.transpose() << " z " << z << " aspect " << aspect << " ring " << half_size;
          }
        }
      }
      const double h = RingHalfSize(scene.ring);
      for (double sx : {-1.0, 1.0}) {
        for (double sy : {-1.0, 1.0}) {
          const Eigen::Vector3d corner(scene.ring.center_W.x() + sx * h, scene.ring.center_W.y() + sy * h, 0.0);
          EXPECT_LT(Project(camera, aspect, corner).cwiseAbs().head<2>().maxCoeff(), 1.0) << "mat corner";
        }
      }
      // Still straight down, x to the right and y up in the image.
      EXPECT_GT(Project(camera, aspect, Eigen::Vector3d(0.5, 0.0, 0.0)).x(),
                Project(camera, aspect, Eigen::Vector3d(0.0, 0.0, 0.0)).x());
      EXPECT_GT(Project(camera, aspect, Eigen::Vector3d(0.0, 0.5, 0.0)).y(),
                Project(camera, aspect, Eigen::Vector3d(0.0, 0.0, 0.0)).y());
    }
  }
}

// The fixture's red right glove going for blue's head, as scenarios/ fills it.
Focus RedRightOnBlueHead() {
  Focus focus;
  const Eigen::Vector3d glove(0.13, -0.065, 0.44);
  const Eigen::Vector3d head(testing::kTorsoDistanceM, 0.0, 0.51);
  const Eigen::Vector3d torso(testing::kTorsoDistanceM, 0.0, 0.37);
  focus.min_W = glove.cwiseMin(head).cwiseMin(torso) - Eigen::Vector3d::Constant(0.06);
  focus.max_W = glove.cwiseMax(head).cwiseMax(torso) + Eigen::Vector3d::Constant(0.06);
  focus.side_W = -Eigen::Vector3d::UnitY();  // red's right, red facing +x
  return focus;
}

// The strike camera: perpendicular to the line between the robots, on the
// striking hand's side, low, and close on the fist and its target: those fill
// the frame, the feet are out of it.
TEST(FitCameraTest, StrikeFramesTheContactFromTheStrikingSide) {
  Scene scene = testing::MakeTwoRobotScene();
  scene.focus = RedRightOnBlueHead();
  for (double aspect : {4.0 / 3.0, 16.0 / 9.0, 0.75}) {
    const CameraView camera = FitCamera(CameraPreset::kStrike, scene, aspect);
    const Eigen::Vector3d forward = (camera.p_WT - camera.p_WE).normalized();
    EXPECT_NEAR(forward.x(), 0.0, 1e-12) << "perpendicular to the fight line";
    EXPECT_GT(forward.y(), 0.9) << "from -y, red's right";
    EXPECT_LT(forward.z(), 0.0) << "a little from above";
    double min_x = 1.0, max_x = -1.0;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d corner((i & 1) ? scene.focus->max_W.x() : scene.focus->min_W.x(),
                                   (i & 2) ? scene.focus->max_W.y() : scene.focus->min_W.y(),
                                   (i & 4) ? scene.focus->max_W.z() : scene.focus->min_W.z());
      const Eigen::Vector3d ndc = Project(camera, aspect, corner);
      EXPECT_LT(ndc.cwiseAbs().head<2>().maxCoeff(), 1.0) << "aspect " << aspect;
      min_x = std::min(min_x, ndc.x());
      max_x = std::max(max_x, ndc.x());
    }
    // Red's glove left of blue's head, as the fist goes in.
    EXPECT_LT(Project(camera, aspect, Eigen::Vector3d(0.13, -0.065, 0.44)).x(),
              Project(camera, aspect, Eigen::Vector3d(testing::kTorsoDistanceM, 0.0, 0.51)).x());
    // Close: a foot is out of the frame, and the region is larger on screen than
    // in the side view of the whole scene.
    EXPECT_GT(Project(camera, aspect, Eigen::Vector3d(0.02, -0.05, 0.015)).cwiseAbs().y(), 1.0);
    const CameraView side = FitCamera(CameraPreset::kSide, scene, aspect);
    EXPECT_LT((camera.p_WE - camera.p_WT).norm(), 0.8 * (side.p_WE - side.p_WT).norm());
    EXPECT_GT(max_x - min_x, 0.5);
  }
  // A left hand (the focus' side +y) puts the camera on the other side.
  scene.focus->side_W = Eigen::Vector3d::UnitY();
  const CameraView other = FitCamera(CameraPreset::kStrike, scene, 4.0 / 3.0);
  EXPECT_GT(other.p_WE.y(), other.p_WT.y());
}

// The strike camera follows its focus smoothly: a millimetre's move of the
// fist moves the eye by about as much, never by a jump; without a focus it
// shows the whole scene like the side view.
TEST(FitCameraTest, StrikeIsASmoothFunctionOfTheFocus) {
  Scene scene = testing::MakeTwoRobotScene();
  scene.focus = RedRightOnBlueHead();
  CameraView previous = FitCamera(CameraPreset::kStrike, scene, 4.0 / 3.0);
  for (int i = 0; i < 100; ++i) {
    scene.focus->min_W.x() += 0.001;  // the fist going in, 1 mm per sample
    scene.focus->min_W.z() += 0.0003;
    const CameraView next = FitCamera(CameraPreset::kStrike, scene, 4.0 / 3.0);
    EXPECT_LT((next.p_WE - previous.p_WE).norm(), 0.005) << i;
    EXPECT_LT((next.p_WT - previous.p_WT).norm(), 0.002) << i;
    previous = next;
  }
  EXPECT_EQ(FitCamera(CameraPreset::kStrike, scene, 4.0 / 3.0).p_WE, previous.p_WE);  // deterministic
  // A degenerate side falls back to -y, a degenerate box to the whole scene.
  scene.focus->side_W = Eigen::Vector3d::UnitZ();
  const CameraView vertical = FitCamera(CameraPreset::kStrike, scene, 4.0 / 3.0);
  EXPECT_TRUE(vertical.p_WE.allFinite());
  EXPECT_LT(vertical.p_WE.y(), vertical.p_WT.y());
  scene.focus->min_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  scene.focus->max_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::lowest());
  EXPECT_TRUE(FitCamera(CameraPreset::kStrike, scene, 4.0 / 3.0).p_WE.allFinite());
  scene.focus->min_W.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(FitCamera(CameraPreset::kStrike, scene, 4.0 / 3.0).p_WE.allFinite());
  scene.focus.reset();
  const CameraView whole = FitCamera(CameraPreset::kStrike, scene, 4.0 / 3.0);
  EXPECT_LT(whole.p_WE.y(), whole.p_WT.y());
  for (const Primitive& primitive : scene.primitives) {
    EXPECT_LT(Project(whole, 4.0 / 3.0, primitive.X_WP.translation()).cwiseAbs().head<2>().maxCoeff(), 1.0);
  }
}

TEST(FitCameraTest, EmptySceneFramesTheRing) {
  Scene scene;
  const CameraView camera = FitCamera(CameraPreset::kSide, scene, 4.0 / 3.0);
  EXPECT_TRUE(camera.p_WE.allFinite());
  const Eigen::Vector3d corner = Project(camera, 4.0 / 3.0, Eigen::Vector3d(0.8, -0.8, 0.0));
  EXPECT_LT(corner.cwiseAbs().head<2>().maxCoeff(), 1.0);
}

}  // namespace
}  // namespace naobox::render
