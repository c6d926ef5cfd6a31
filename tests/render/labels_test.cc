// The public label layout (labels.h): hit labels of markers at nearly the
// same place, seen by every camera at several image sizes, never overlap one
// another or the overlay panels and stay inside the image.
#include "naobox/render/labels.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "two_robot_scene.h"

namespace naobox::render {
namespace {

// The fixture with `count` more hit markers within a few millimetres of its
// own, each labelled with an impulse as scenarios/ writes them.
Scene CrowdedScene(int count) {
  Scene scene = testing::MakeTwoRobotScene();
  const Eigen::Vector3d p_W = scene.markers.front().p_W;
  for (int i = 0; i < count; ++i) {
    Marker marker;
    marker.p_W = p_W + Eigen::Vector3d(0.001 * (i % 3), -0.002 * (i % 2), 0.0015 * i);
    char label[32];
    std::snprintf(label, sizeof label, "%.3f N s", 0.05 + 0.013 * i);
    marker.label = label;
    scene.markers.push_back(marker);
  }
  return scene;
}

void ExpectLaidOut(const Scene& scene, const std::vector<MarkerLabel>& labels, int width, int height,
                   const std::string& what) {
  const std::vector<LabelRect> panels = OverlayPanels(scene, width, height);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const LabelRect& b = labels[i].box;
    EXPECT_TRUE(b.Inside(width, height)) << what << " label " << i;
    EXPECT_GT(b.width, 0);
    EXPECT_GT(b.height, 0);
    for (const LabelRect& panel : panels) EXPECT_FALSE(b.Overlaps(panel)) << what << " label " << i;
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_FALSE(b.Overlaps(labels[j].box)) << what << " labels " << i << " and " << j;
    }
    if (i > 0) {
      EXPECT_GT(labels[i].marker, labels[i - 1].marker) << "in the scene order";
    }
  }
}

TEST(LayoutMarkerLabels, NearbyHitsGetSeparateLabelsForEveryCameraAndSize) {
  const Scene scene = CrowdedScene(6);
  for (const auto& [width, height] : {std::pair{640, 480}, std::pair{320, 240}, std::pair{1280, 720},
                                      std::pair{480, 640}}) {
    const double aspect = static_cast<double>(width) / height;
    for (std::string_view name : CameraPresetNames()) {
      const CameraView camera = FitCamera(*ParseCameraPreset(name), scene, aspect);
      const std::vector<MarkerLabel> labels = LayoutMarkerLabels(scene, camera, width, height);
      const std::string what = std::string(name) + " " + std::to_string(width) + "x" + std::to_string(height);
      // All seven markers are in view and there is room for all their labels.
      EXPECT_EQ(labels.size(), scene.markers.size()) << what;
      ExpectLaidOut(scene, labels, width, height, what);
      // The first keeps its place beside its marker; the crowd needs leader lines.
      ASSERT_FALSE(labels.empty());
      EXPECT_FALSE(labels.front().leader) << what;
      int leaders = 0;
      for (const MarkerLabel& label : labels) leaders += label.leader ? 1 : 0;
      EXPECT_GE(leaders, 1) << what;
      // Each label stays near its marker: within a few label heights.
      for (const MarkerLabel& label : labels) {
        const Eigen::Vector2d center(label.box.x + 0.5 * label.box.width, label.box.y + 0.5 * label.box.height);
        EXPECT_LT((center - label.anchor_px).norm(), label.box.width + 6.0 * label.box.height) << what;
      }
    }
  }
}

TEST(LayoutMarkerLabels, ACrowdTooLargeForTheImageLeavesLabelsOutButNeverOverlaps) {
  const Scene scene = CrowdedScene(300);
  const CameraView camera = FitCamera(CameraPreset::kSide, scene, 4.0 / 3.0);
  const std::vector<MarkerLabel> labels = LayoutMarkerLabels(scene, camera, 160, 120);
  EXPECT_LT(labels.size(), scene.markers.size());
  EXPECT_GE(labels.size(), 6u);
  ExpectLaidOut(scene, labels, 160, 120, "crowd");
}

TEST(LayoutMarkerLabels, IsDeterministicAndANewMarkerNeverMovesAnOlderLabel) {
  const Scene few = CrowdedScene(3);
  const Scene more = CrowdedScene(8);
  const CameraView camera = FitCamera(CameraPreset::kSide, few, 4.0 / 3.0);
  const std::vector<MarkerLabel> a = LayoutMarkerLabels(few, camera, 640, 480);
  const std::vector<MarkerLabel> b = LayoutMarkerLabels(few, camera, 640, 480);
  const std::vector<MarkerLabel> c = LayoutMarkerLabels(more, camera, 640, 480);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_LE(a.size(), c.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].box.x, b[i].box.x);
    EXPECT_EQ(a[i].box.y, b[i].box.y);
    EXPECT_EQ(a[i].box.x, c[i].box.x) << i;
    EXPECT_EQ(a[i].box.y, c[i].box.y) << i;
    EXPECT_EQ(a[i].leader, c[i].leader);
  }
}

TEST(LayoutMarkerLabels, MarkersOutOfViewOrUnlabelledGetNone) {
  Scene scene = testing::MakeTwoRobotScene();
  const CameraView camera = FitCamera(CameraPreset::kSide, scene, 4.0 / 3.0);
  Marker behind;
  behind.p_W = camera.p_WE + (camera.p_WE - camera.p_WT);  // behind the eye
  behind.label = "behind";
  Marker aside;
  aside.p_W = camera.p_WT + Eigen::Vector3d(50.0, 0.0, 0.0);  // far outside the frame
  aside.label = "aside";
  Marker silent;
  silent.p_W = scene.markers.front().p_W;
  scene.markers.push_back(behind);
  scene.markers.push_back(aside);
  scene.markers.push_back(silent);
  const std::vector<MarkerLabel> labels = LayoutMarkerLabels(scene, camera, 640, 480);
  ASSERT_EQ(labels.size(), 1u);
  EXPECT_EQ(labels[0].marker, 0);
}

}  // namespace
}  // namespace naobox::render
