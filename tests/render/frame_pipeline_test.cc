#include "naobox/render/frame_pipeline.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "naobox/render/png_writer.h"
#include "naobox/render/renderer.h"
#include "two_robot_scene.h"

namespace naobox::render {
namespace {

namespace fs = std::filesystem;

fs::path FreshDirectory(const std::string& name) {
  const fs::path path = fs::temp_directory_path() /
                        ("naobox_frame_pipeline_" + name + "_" +
                         std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(path);
  return path;
}

std::vector<std::uint8_t> FileBytes(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

RenderOptions SmallFrames() {
  RenderOptions options;
  options.width = 160;
  options.height = 120;
  return options;
}

// More scenes than the queue holds, so that Submit has to wait for the worker.
std::vector<Scene> Scenes() {
  std::vector<Scene> scenes;
  Scene scene = testing::MakeTwoRobotScene();
  for (int i = 0; i < FramePipeline::kMaxScenesWaiting + 3; ++i) {
    scene.time_s = 0.1 * i;  // the overlay's clock changes each frame
    scenes.push_back(scene);
  }
  return scenes;
}

// The pipeline's files are those of Renderer + EncodePng on the caller's
// thread, byte for byte, in order.
TEST(FramePipelineTest, WritesTheFramesTheRendererDraws) {
  const fs::path dir = FreshDirectory("same");
  const std::vector<Scene> scenes = Scenes();
  {
    FramePipeline frames(SmallFrames(), dir);
    for (const Scene& scene : scenes) frames.Submit(scene);
    frames.Finish();
    EXPECT_EQ(frames.frames_queued(), static_cast<int>(scenes.size()));
    EXPECT_GT(frames.render_seconds(), 0.0);
    EXPECT_THROW(frames.Submit(scenes[0]), std::runtime_error);  // after Finish
    frames.Finish();                                              // idempotent
  }
  Renderer renderer(SmallFrames());
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const fs::path path = dir / PngSequenceWriter::FrameFileName(static_cast<int>(i) + 1);
    ASSERT_TRUE(fs::exists(path)) << path;
    EXPECT_EQ(FileBytes(path), EncodePng(renderer.Render(scenes[i]))) << path;
  }
  EXPECT_FALSE(fs::exists(dir / PngSequenceWriter::FrameFileName(static_cast<int>(scenes.size()) + 1)));
  fs::remove_all(dir);
}

// Options the renderer refuses fail in the constructor, on the caller's thread.
TEST(FramePipelineTest, BadRenderOptionsThrowAtOnce) {
  const fs::path dir = FreshDirectory("bad");
  RenderOptions options = SmallFrames();
  options.msaa_samples = 64;  // beyond llvmpipe's 4
  EXPECT_THROW(FramePipeline(options, dir), std::runtime_error);
  options = SmallFrames();
  options.width = kMaxImageSide + 1;
  EXPECT_THROW(FramePipeline(options, dir), std::runtime_error);
  fs::remove_all(dir);
}

// A write that fails on the worker surfaces at a later Submit or at Finish,
// naming the file, and again if asked again.
TEST(FramePipelineTest, AFailedWriteSurfacesNamingTheFile) {
  if (!fs::is_directory("/proc")) GTEST_SKIP() << "no /proc";
  FramePipeline frames(SmallFrames(), "/proc");
  const Scene scene = testing::MakeTwoRobotScene();
  try {
    for (int i = 0; i < 3 * FramePipeline::kMaxScenesWaiting; ++i) frames.Submit(scene);
    frames.Finish();
    FAIL() << "writing into /proc succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/frame_000001.png"), std::string::npos) << e.what();
  }
  EXPECT_THROW(frames.Finish(), std::runtime_error);
}

}  // namespace
}  // namespace naobox::render
