// Renders scenes and writes them as a PNG frame sequence off the caller's
// thread, so that a simulation only builds each Scene and steps on while its
// frames are drawn (one worker) and encoded (PngSequenceWriter's worker).
#pragma once

#include <filesystem>
#include <memory>

#include "naobox/render/png_writer.h"
#include "naobox/render/renderer.h"
#include "naobox/render/scene.h"

namespace naobox::render {

//   FramePipeline frames(render_options, "out/fight/frames");
//   for (...) frames.Submit(BuildScene(...));  // frame_000001.png, ...
//   frames.Finish();                           // throws if any frame failed
//
// The frames are those of Renderer::Render (the options' camera fitted to each
// scene) and PngSequenceWriter: the same scenes give the same files.
class FramePipeline {
 public:
  // Scenes waiting to be drawn before Submit waits: a little slack for a
  // frame that costs more than the simulation between two frames.
  static constexpr int kMaxScenesWaiting = 4;

  // Creates the frame directory and the renderer (on the worker, which owns
  // its OSMesa context). Throws std::runtime_error as PngSequenceWriter and
  // Renderer do.
  FramePipeline(const RenderOptions& render_options, const std::filesystem::path& directory,
                const PngOptions& png_options = {});
  // Waits for the frames in flight. Errors not yet reported are lost: call Finish.
  ~FramePipeline();
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  // Queues the scene as the next frame; waits while kMaxScenesWaiting are
  // queued. Throws std::runtime_error with the first failure of an earlier
  // frame (naming the file when it is the write), or after Finish.
  void Submit(Scene scene);
  // Waits until every frame is written and stops the workers. Throws as
  // Submit does. Idempotent.
  void Finish();

  // Scenes accepted by Submit so far.
  int frames_queued() const;
  // Wall-clock seconds the worker has spent in Renderer::Render (for profiles).
  double render_seconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace naobox::render
