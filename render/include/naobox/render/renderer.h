// Off-screen OpenGL renderer (OSMesa, llvmpipe) for a Scene snapshot.
#pragma once

#include <memory>

#include "naobox/render/camera.h"
#include "naobox/render/image.h"
#include "naobox/render/scene.h"

namespace naobox::render {

// The image sizes the renderer makes (pixels, each side): the scenario
// format and the command line accept these and no others.
inline constexpr int kMinImageSide = 16;
inline constexpr int kMaxImageSide = 4096;
// Frames per simulated second a frame sequence may have.
inline constexpr int kMinFps = 1;
inline constexpr int kMaxFps = 240;

struct RenderOptions {
  int width = 640;   // pixels, in [kMinImageSide, kMaxImageSide]
  int height = 480;
  // Multisample anti-aliasing samples: 0 or 1 = off, 2 or 4 = on (llvmpipe's
  // maximum is 4; more throws). Off by default: on llvmpipe 4x (or 2x, which
  // costs the same) more than doubles the frame, 640x480 ~3.7 -> ~8.5 ms, and
  // the pipelined rate would fall from ~240 to ~95 frames/s, below the 120
  // frames/s target (docs/rendering.md). Use 4 for stills and slow exports.
  int msaa_samples = 1;
  CameraPreset camera = CameraPreset::kSide;
  bool shadows = true;  // planar shadows of the primitives on the floor
  bool overlay = true;  // time, overlay lines, marker labels and scoreboard
  // Measure draw and read-back separately (adds one GL sync per frame).
  bool profile = false;
};

// Wall-clock split of the last Render when RenderOptions::profile is set.
struct RenderTiming {
  double draw_s = 0.0;       // building instances, issuing GL and rasterising
  double read_back_s = 0.0;  // MSAA resolve and copy into the image
  double overlay_s = 0.0;    // text and labels blended on the CPU
};

// Owns one OSMesa context, created once. Not thread-safe; may be used from any
// one thread at a time (the context is made current on each Render).
class Renderer {
 public:
  // Throws std::runtime_error when the options are invalid or no OpenGL 4.5
  // core context can be created.
  explicit Renderer(const RenderOptions& options = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws the scene with the options' camera preset fitted to it into *image,
  // resized to width x height (its storage is reused when large enough).
  void Render(const Scene& scene, Image* image);
  // Same with an explicit camera.
  void Render(const Scene& scene, const CameraView& camera, Image* image);
  // Convenience: a new image per call.
  Image Render(const Scene& scene);

  const RenderOptions& options() const;
  // "4.5 (Core Profile) Mesa 22.3.6" and the like.
  const char* gl_version() const;
  const RenderTiming& last_timing() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace naobox::render
