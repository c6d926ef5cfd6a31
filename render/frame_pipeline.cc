#include "naobox/render/frame_pipeline.h"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace naobox::render {

struct FramePipeline::Impl {
  std::optional<PngSequenceWriter> writer;

  mutable std::mutex mutex;
  std::condition_variable changed;
  // Guarded by mutex.
  std::deque<Scene> scenes;  // waiting to be drawn
  bool drawing = false;      // the worker holds a scene taken from `scenes`
  bool ready = false;        // the worker has tried to create the renderer
  bool stopping = false;
  bool finished = false;
  std::string error;  // the first failure
  int frames_queued = 0;
  double render_s = 0.0;

  std::thread worker;

  void Fail(const std::string& what) {
    if (error.empty()) error = what;
  }

  // The worker: creates the renderer (its GL context is then current on this
  // thread only), draws each scene and hands the image to the PNG writer.
  void Run(const RenderOptions& options) {
    std::optional<Renderer> renderer;
    std::unique_lock lock(mutex);
    try {
      lock.unlock();
      renderer.emplace(options);
      lock.lock();
    } catch (const std::exception& e) {
      lock.lock();
      Fail(e.what());
    }
    ready = true;
    changed.notify_all();
    Image image;
    while (renderer) {
      changed.wait(lock, [this] { return !scenes.empty() || stopping; });
      if (scenes.empty()) break;
      Scene scene = std::move(scenes.front());
      scenes.pop_front();
      drawing = true;
      const bool failed = !error.empty();
      lock.unlock();
      std::string failure;
      double seconds = 0.0;
      // After a failure the remaining scenes are dropped: the run has failed.
      if (!failed) {
        try {
          const auto t0 = std::chrono::steady_clock::now();
          renderer->Render(scene, &image);
          seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          image = writer->Write(std::move(image));
        } catch (const std::exception& e) {
          failure = e.what();
        }
      }
      lock.lock();
      render_s += seconds;
      if (!failure.empty()) Fail(failure);
      drawing = false;
      changed.notify_all();
    }
    lock.unlock();
    // The last frame's encode, then the context, both on this thread.
    std::string failure;
    try {
      writer->Finish();
    } catch (const std::exception& e) {
      failure = e.what();
    }
    renderer.reset();
    lock.lock();
    if (!failure.empty()) Fail(failure);
  }

  void Stop() {
    {
      std::unique_lock lock(mutex);
      changed.wait(lock, [this] { return scenes.empty() && !drawing; });
      stopping = true;
      finished = true;
      changed.notify_all();
    }
    if (worker.joinable()) worker.join();
  }
};

FramePipeline::FramePipeline(const RenderOptions& render_options,
                             const std::filesystem::path& directory, const PngOptions& png_options)
    : impl_(std::make_unique<Impl>()) {
  impl_->writer.emplace(directory, png_options);
  impl_->worker = std::thread([impl = impl_.get(), render_options] { impl->Run(render_options); });
  std::unique_lock lock(impl_->mutex);
  impl_->changed.wait(lock, [this] { return impl_->ready; });
  if (!impl_->error.empty()) {
    const std::string error = impl_->error;
    lock.unlock();
    impl_->worker.join();  // it has stopped: no renderer
    throw std::runtime_error(error);
  }
}

FramePipeline::~FramePipeline() { impl_->Stop(); }

void FramePipeline::Submit(Scene scene) {
  std::unique_lock lock(impl_->mutex);
  impl_->changed.wait(lock, [this] {
    return static_cast<int>(impl_->scenes.size()) < kMaxScenesWaiting || !impl_->error.empty();
  });
  if (!impl_->error.empty()) throw std::runtime_error(impl_->error);
  if (impl_->finished) throw std::runtime_error("FramePipeline: Submit after Finish");
  impl_->scenes.push_back(std::move(scene));
  ++impl_->frames_queued;
  impl_->changed.notify_all();
}

void FramePipeline::Finish() {
  impl_->Stop();
  std::lock_guard lock(impl_->mutex);
  if (!impl_->error.empty()) throw std::runtime_error(impl_->error);
}

int FramePipeline::frames_queued() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->frames_queued;
}

double FramePipeline::render_seconds() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->render_s;
}

}  // namespace naobox::render
