#include "naobox/render/png_writer.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "naobox/render/renderer.h"
#include "two_robot_scene.h"

namespace naobox::render {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("naobox_render_test_" + name + "_" +
               std::to_string(::testing::UnitTest::GetInstance()->random_seed()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A small synthetic picture: a gradient, so every row differs.
Image Gradient(int width, int height, std::uint8_t blue) {
  Image image;
  image.Resize(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.At(x, y);
      p[0] = static_cast<std::uint8_t>(x * 255 / width);
      p[1] = static_cast<std::uint8_t>(y * 255 / height);
      p[2] = blue;
      p[3] = 255;
    }
  }
  return image;
}

// Reads a PNG with libpng's simplified API, independently of the writer.
Image ReadPng(const fs::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    throw std::runtime_error("libpng cannot open " + path.string() + ": " + png.message);
  }
  png.format = PNG_FORMAT_RGBA;
  Image image;
  image.Resize(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr)) {
    throw std::runtime_error("libpng cannot read " + path.string() + ": " + png.message);
  }
  return image;
}

std::vector<char> FileBytes(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

TEST(PngWriterTest, RenderedFrameReadsBackAtTheRightSize) {
  TempDir dir("readback");
  RenderOptions options;
  options.width = 200;
  options.height = 120;
  Renderer renderer(options);
  const Image frame = renderer.Render(testing::MakeTwoRobotScene());
  const fs::path path = dir.path() / "frame.png";
  WritePng(path, frame);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, 200);
  EXPECT_EQ(back.height, 120);
  EXPECT_TRUE(back.pixels == frame.pixels) << "PNG is lossless; pixels must survive";
}

TEST(PngWriterTest, EncodingIsDeterministicAndOptionsRoundTrip) {
  const Image image = Gradient(64, 48, 77);
  EXPECT_EQ(EncodePng(image), EncodePng(image));
  TempDir dir("options");
  for (const PngOptions& options :
       {PngOptions{}, PngOptions{PngCompressor::kFpng, 1, true, true},
        PngOptions{PngCompressor::kLibpng, 6, false, false},
        PngOptions{PngCompressor::kLibpng, 1, true, true}}) {
    EXPECT_EQ(EncodePng(image, options), EncodePng(image, options));
    const fs::path path = dir.path() / "image.png";
    WritePng(path, image, options);
    EXPECT_TRUE(ReadPng(path).pixels == image.pixels)
        << (options.compressor == PngCompressor::kFpng ? "fpng" : "libpng") << " level "
        << options.zlib_level << " alpha " << options.keep_alpha;
  }
}

TEST(PngWriterTest, BadImagesAndOptionsThrow) {
  EXPECT_THROW(EncodePng(Image{}), std::runtime_error);
  PngOptions bad;
  bad.compressor = PngCompressor::kLibpng;
  bad.zlib_level = 12;
  EXPECT_THROW(EncodePng(Gradient(8, 8, 0), bad), std::runtime_error);
}

TEST(PngSequenceWriterTest, WritesNumberedFramesInOrder) {
  TempDir dir("sequence");
  const fs::path frames = dir.path() / "nested" / "frames";  // parents are created
  std::vector<std::vector<std::uint8_t>> expected;
  {
    PngSequenceWriter writer(frames);
    Image image;
    for (int i = 0; i < 3; ++i) {
      const Image frame = Gradient(40, 30, static_cast<std::uint8_t>(50 * i));
      expected.push_back(EncodePng(frame));
      image = frame;
      image = writer.Write(std::move(image));
    }
    writer.Finish();
    EXPECT_EQ(writer.frames_queued(), 3);
    EXPECT_THROW(writer.Write(Gradient(4, 4, 0)), std::runtime_error);  // after Finish
  }
  EXPECT_EQ(PngSequenceWriter::FrameFileName(1), "frame_000001.png");
  for (int i = 0; i < 3; ++i) {
    const fs::path path = frames / PngSequenceWriter::FrameFileName(i + 1);
    ASSERT_TRUE(fs::exists(path)) << path;
    const std::vector<char> bytes = FileBytes(path);
    EXPECT_TRUE(
        std::equal(bytes.begin(), bytes.end(), expected[static_cast<std::size_t>(i)].begin(),
                   expected[static_cast<std::size_t>(i)].end(),
                   [](char a, std::uint8_t b) { return static_cast<std::uint8_t>(a) == b; }))
        << path;
  }
  EXPECT_FALSE(fs::exists(frames / PngSequenceWriter::FrameFileName(4)));
}

// A directory that cannot be created (its parent is a regular file) fails at
// once, naming the directory.
TEST(PngSequenceWriterTest, UncreatableDirectoryNamesThePath) {
  TempDir dir("uncreatable");
  const fs::path file = dir.path() / "not_a_directory";
  std::ofstream(file) << "x";
  const fs::path frames = file / "frames";
  try {
    PngSequenceWriter writer(frames);
    FAIL() << "writer accepted " << frames;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(frames.string()), std::string::npos) << e.what();
  }
}

// A directory that exists but refuses new files (/proc, even for root) fails
// on the worker; the error surfaces on the caller's thread with the file path.
TEST(PngSequenceWriterTest, UnwritableDirectoryReportsTheFileAtFinish) {
  const fs::path proc = "/proc";
  if (!fs::is_directory(proc)) GTEST_SKIP() << "no /proc";
  PngSequenceWriter writer(proc);
  writer.Write(Gradient(16, 16, 0));
  try {
    // The first Write cannot know yet; Finish (or the next Write) must.
    writer.Write(Gradient(16, 16, 0));
    writer.Finish();
    FAIL() << "writing into /proc succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/frame_000001.png"), std::string::npos) << e.what();
  }
  // Reported again, not swallowed, if the caller asks once more.
  EXPECT_THROW(writer.Finish(), std::runtime_error);
}

}  // namespace
}  // namespace naobox::render
