// PNG encoding (libpng) and a frame-sequence writer that encodes on a worker
// thread while the caller draws the next frame.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "naobox/render/image.h"

namespace naobox::render {

// How the pixels are compressed. Both write standard PNGs that any decoder
// reads back to the same pixels.
enum class PngCompressor {
  // fpng (render/third_party/fpng): a deflate coder specialised for 24/32-bit
  // pixels with the UP filter and fixed Huffman tables. A 640x480 frame
  // encodes in ~0.5 ms against ~2.5 ms for libpng at zlib level 1, and comes
  // out ~14% larger (53 against 47 kB).
  kFpng,
  // libpng with zlib_level and filter_sub below.
  kLibpng,
};

struct PngOptions {
  PngCompressor compressor = PngCompressor::kFpng;
  // kLibpng only: zlib level 0..9. Level 1 with the SUB filter measured ~3x
  // faster than libpng's defaults for a rendered frame, at a similar size.
  int zlib_level = 1;
  // kLibpng only. true: PNG_FILTER_SUB on every row; false: libpng's adaptive filter choice.
  bool filter_sub = true;
  // false: write RGB and drop the (opaque) alpha channel, a quarter less to compress.
  bool keep_alpha = false;
};

// The PNG file's bytes. Same image and options give the same bytes (no time
// stamp is written). Throws std::runtime_error on an empty image or a libpng error.
std::vector<std::uint8_t> EncodePng(const Image& image, const PngOptions& options = {});

// Encodes and writes one file. Throws std::runtime_error naming the path on failure;
// no partial file is left behind.
void WritePng(const std::filesystem::path& path, const Image& image,
              const PngOptions& options = {});

// Writes frame_000001.png, frame_000002.png, ... into a directory. One frame
// encodes on a worker thread while the caller draws the next:
//
//   Renderer renderer(render_options);
//   PngSequenceWriter writer("out/fight/frames");
//   Image image;
//   for (const Scene& scene : scenes) {
//     renderer.Render(scene, &image);
//     image = writer.Write(std::move(image));  // hands back a buffer to draw into
//   }
//   writer.Finish();  // waits for the last frame; throws if any frame failed
class PngSequenceWriter {
 public:
  // Creates the directory (and its parents) if needed; throws std::runtime_error
  // naming it when that fails.
  explicit PngSequenceWriter(const std::filesystem::path& directory,
                             const PngOptions& options = {});
  // Waits for the frame in flight. Errors not yet reported by Write or Finish
  // are lost: call Finish.
  ~PngSequenceWriter();
  PngSequenceWriter(const PngSequenceWriter&) = delete;
  PngSequenceWriter& operator=(const PngSequenceWriter&) = delete;

  // Queues the image as the next frame, after waiting for the previous frame to
  // finish encoding. Returns that previous frame's buffer (contents unspecified)
  // so that the caller can draw into it without allocating. Throws
  // std::runtime_error naming the file if an earlier frame could not be written,
  // or if Finish was called.
  Image Write(Image image);
  // Waits for the last frame and stops the worker. Throws std::runtime_error
  // naming the file of the first frame that failed. Idempotent.
  void Finish();

  const std::filesystem::path& directory() const;
  // Frames accepted by Write so far.
  int frames_queued() const;

  // "frame_000042.png" for index 42 (frames count from 1).
  static std::string FrameFileName(int index);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace naobox::render
