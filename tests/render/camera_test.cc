#include "naobox/render/camera.h"

#include <gtest/gtest.h>

#include <string>

#include "two_robot_scene.h"

namespace naobox::render {
namespace {

TEST(CameraPresetTest, EveryListedNameParsesBackToItself) {
  ASSERT_EQ(CameraPresetNames().size(), 5u);
  for (std::string_view name : CameraPresetNames()) {
    const std::optional<CameraPreset> preset = ParseCameraPreset(name);
    ASSERT_TRUE(preset.has_value()) << name;
    EXPECT_EQ(CameraPresetName(*preset), name);
  }
  EXPECT_EQ(ParseCameraPreset("side"), CameraPreset::kSide);
  EXPECT_EQ(ParseCameraPreset("attacker"), CameraPreset::kAttacker);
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

TEST(FitCameraTest, EmptySceneFramesTheRing) {
  Scene scene;
  const CameraView camera = FitCamera(CameraPreset::kSide, scene, 4.0 / 3.0);
  EXPECT_TRUE(camera.p_WE.allFinite());
  const Eigen::Vector3d corner = Project(camera, 4.0 / 3.0, Eigen::Vector3d(0.8, -0.8, 0.0));
  EXPECT_LT(corner.cwiseAbs().head<2>().maxCoeff(), 1.0);
}

}  // namespace
}  // namespace naobox::render
