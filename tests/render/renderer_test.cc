#include "naobox/render/renderer.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "two_robot_scene.h"

namespace naobox::render {
namespace {

// Small frames keep the suite fast; the geometry is what matters here.
constexpr int kWidth = 320;
constexpr int kHeight = 240;

class RendererTest : public ::testing::Test {
 protected:
  // One context for the suite: creating one costs more than a frame.
  static void SetUpTestSuite() {
    RenderOptions options;
    options.width = kWidth;
    options.height = kHeight;
    renderer_ = std::make_unique<Renderer>(options);
  }
  static void TearDownTestSuite() { renderer_.reset(); }

  static std::unique_ptr<Renderer> renderer_;
};

std::unique_ptr<Renderer> RendererTest::renderer_;

// Red-dominant: the robot's red survives lighting; the mat, ropes and
// joints are grey, the border green, the floor near black.
bool IsStronglyRed(const std::uint8_t* p) {
  return p[0] > 90 && p[0] > 2 * p[1] && p[0] > 2 * p[2];
}
bool IsStronglyBlue(const std::uint8_t* p) {
  return p[2] > 90 && p[2] > 2 * p[0] && p[2] > 1.5 * p[1];
}

struct Centroid {
  double x = 0.0;
  int count = 0;
};

template <typename Predicate>
Centroid ColumnCentroid(const Image& image, Predicate predicate) {
  Centroid centroid;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (predicate(image.At(x, y))) {
        centroid.x += x;
        ++centroid.count;
      }
    }
  }
  if (centroid.count > 0) centroid.x /= centroid.count;
  return centroid;
}

double LuminanceVariance(const Image& image) {
  double sum = 0.0, sum2 = 0.0;
  const double n = static_cast<double>(image.width) * image.height;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.At(x, y);
      const double luminance = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      sum += luminance;
      sum2 += luminance * luminance;
    }
  }
  const double mean = sum / n;
  return sum2 / n - mean * mean;
}

TEST_F(RendererTest, ContextIsOpenGl45Core) {
  EXPECT_NE(std::string(renderer_->gl_version()).find("4.5"), std::string::npos)
      << renderer_->gl_version();
}

TEST_F(RendererTest, SameSceneGivesSameBytes) {
  const Scene scene = testing::MakeTwoRobotScene();
  const Image first = renderer_->Render(scene);
  const Image second = renderer_->Render(scene);
  ASSERT_EQ(first.width, kWidth);
  ASSERT_EQ(first.height, kHeight);
  ASSERT_EQ(first.pixels.size(), static_cast<std::size_t>(kWidth * kHeight * 4));
  EXPECT_TRUE(first.pixels == second.pixels);

  // A second context on the same machine agrees too.
  RenderOptions options = renderer_->options();
  Renderer other(options);
  EXPECT_TRUE(other.Render(scene).pixels == first.pixels);
}

TEST_F(RendererTest, FramesAreOpaqueAndTopRowFirst) {
  Scene scene = testing::MakeTwoRobotScene();
  scene.overlay_lines.clear();
  scene.scoreboard.clear();
  const Image image = renderer_->Render(scene);
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) ASSERT_EQ(image.pixels[i], 255);
  // Side view: the floor (mat, dark floor) is at the bottom, the backdrop above
  // it; the bottom row is the brighter mat in the middle of the image.
  const std::uint8_t* bottom = image.At(kWidth / 2, kHeight - 1);
  const std::uint8_t* top = image.At(kWidth / 2, 0);
  EXPECT_GT(bottom[1], top[1] + 40) << "image upside down?";
}

// Side view, looking from -y towards +y with x to the right: red (x = 0) is
// on the left half, blue (x = 0.32) on the right half.
TEST_F(RendererTest, SideCameraShowsRedLeftAndBlueRight) {
  const Image image = renderer_->Render(testing::MakeTwoRobotScene());
  const Centroid red = ColumnCentroid(image, IsStronglyRed);
  const Centroid blue = ColumnCentroid(image, IsStronglyBlue);
  // Each robot covers a few percent of the frame at this fit.
  constexpr int kMinPixels = kWidth * kHeight / 50;
  ASSERT_GT(red.count, kMinPixels);
  ASSERT_GT(blue.count, kMinPixels);
  EXPECT_LT(red.x, 0.45 * kWidth);
  EXPECT_GT(blue.x, 0.55 * kWidth);
}

// Without primitives no pixel is strongly red or blue: the counts above come
// from the robots, not from the ring.
TEST_F(RendererTest, RingAloneHasNoRobotColours) {
  Scene scene = testing::MakeTwoRobotScene();
  scene.primitives.clear();
  scene.markers.clear();
  const Image image = renderer_->Render(scene);
  EXPECT_EQ(ColumnCentroid(image, IsStronglyRed).count, 0);
  EXPECT_EQ(ColumnCentroid(image, IsStronglyBlue).count, 0);
}

TEST_F(RendererTest, NoPresetGivesABlankFrame) {
  const Scene scene = testing::MakeTwoRobotScene();
  const double aspect = static_cast<double>(kWidth) / kHeight;
  // A flat frame has variance 0; the fixture's frames measure several hundred.
  constexpr double kMinVariance = 100.0;
  Image image;
  for (std::string_view name : CameraPresetNames()) {
    renderer_->Render(scene, FitCamera(*ParseCameraPreset(name), scene, aspect), &image);
    EXPECT_GT(LuminanceVariance(image), kMinVariance) << name;
    // The overhead view holds the whole ring: the robots are small in it.
    const int min_pixels = kWidth * kHeight / (name == "overhead" ? 800 : 200);
    EXPECT_GT(ColumnCentroid(image, IsStronglyRed).count, min_pixels) << name;
    EXPECT_GT(ColumnCentroid(image, IsStronglyBlue).count, min_pixels) << name;
  }
}

TEST_F(RendererTest, OverlayTimeChangesOnlyTheTopLeft) {
  Scene scene = testing::MakeTwoRobotScene(1.0);
  scene.markers.clear();
  const Image at_1 = renderer_->Render(scene);
  scene.time_s = 2.5;
  const Image at_2 = renderer_->Render(scene);
  int changed_inside = 0, changed_outside = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const bool differs =
          at_1.At(x, y)[0] != at_2.At(x, y)[0] || at_1.At(x, y)[1] != at_2.At(x, y)[1];
      const bool in_time_line = x < kWidth / 3 && y < 20;
      (in_time_line ? changed_inside : changed_outside) += differs ? 1 : 0;
    }
  }
  EXPECT_GT(changed_inside, 10);
  EXPECT_EQ(changed_outside, 0);
}

TEST_F(RendererTest, ImageStorageIsReused) {
  const Scene scene = testing::MakeTwoRobotScene();
  Image image;
  renderer_->Render(scene, &image);
  const std::uint8_t* storage = image.pixels.data();
  renderer_->Render(scene, &image);
  EXPECT_EQ(image.pixels.data(), storage);
}

TEST(RendererOptionsTest, BadOptionsThrowWithAReason) {
  RenderOptions tiny;
  tiny.width = 0;
  EXPECT_THROW(Renderer{tiny}, std::runtime_error);
  RenderOptions too_many_samples;
  too_many_samples.width = 32;
  too_many_samples.height = 32;
  too_many_samples.msaa_samples = 64;
  try {
    Renderer renderer(too_many_samples);
    FAIL() << "64 samples accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("msaa_samples"), std::string::npos) << e.what();
  }
}

// The default is MSAA off (for speed); 4x is the quality option. Its frames
// are deterministic too, keep the robots where they were, and differ from the
// aliased frame only along edges.
TEST_F(RendererTest, MsaaFramesAreDeterministicAndSmoothEdges) {
  RenderOptions options = renderer_->options();
  options.msaa_samples = 4;
  Renderer msaa(options);
  const Scene scene = testing::MakeTwoRobotScene();
  const Image smooth = msaa.Render(scene);
  EXPECT_TRUE(msaa.Render(scene).pixels == smooth.pixels);
  EXPECT_LT(ColumnCentroid(smooth, IsStronglyRed).x, 0.45 * kWidth);
  EXPECT_GT(ColumnCentroid(smooth, IsStronglyBlue).x, 0.55 * kWidth);
  const Image aliased = renderer_->Render(scene);
  int differing = 0;
  for (std::size_t i = 0; i < smooth.pixels.size(); i += 4) {
    differing +=
        smooth.pixels[i] != aliased.pixels[i] || smooth.pixels[i + 1] != aliased.pixels[i + 1];
  }
  // Edges are a few percent of the pixels; interiors are shaded identically.
  EXPECT_GT(differing, kWidth * kHeight / 100);
  EXPECT_LT(differing, kWidth * kHeight / 4);
}

TEST(RendererOptionsTest, WithoutShadowsStillDrawsBothRobots) {
  RenderOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.msaa_samples = 0;
  options.shadows = false;
  Renderer renderer(options);
  const Image image = renderer.Render(testing::MakeTwoRobotScene());
  EXPECT_LT(ColumnCentroid(image, IsStronglyRed).x, 0.45 * kWidth);
  EXPECT_GT(ColumnCentroid(image, IsStronglyBlue).x, 0.55 * kWidth);
}

}  // namespace
}  // namespace naobox::render
