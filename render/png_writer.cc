#include "naobox/render/png_writer.h"

#include <png.h>

#include <cerrno>
#include <condition_variable>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <utility>

#include "third_party/fpng/fpng.h"

namespace naobox::render {
namespace {

// Appends libpng's output to a byte vector; never throws into libpng's C frames.
struct Sink {
  std::vector<std::uint8_t>* bytes;
  bool failed = false;
};

void WriteToSink(png_structp png, png_bytep data, png_size_t length) {
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  try {
    sink->bytes->insert(sink->bytes->end(), data, data + length);
  } catch (...) {
    sink->failed = true;
  }
  if (sink->failed) png_error(png, "out of memory");
}

void FlushSink(png_structp) {}

struct ErrorText {
  char message[256] = "";
};

[[noreturn]] void OnPngError(png_structp png, png_const_charp message) {
  auto* text = static_cast<ErrorText*>(png_get_error_ptr(png));
  std::snprintf(text->message, sizeof(text->message), "%s", message);
  png_longjmp(png, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}

// The libpng calls, kept free of C++ objects with destructors so that
// libpng's longjmp on error skips nothing. Returns false with *error filled.
bool EncodeWithLibpng(const Image& image, const PngOptions& options, png_bytep* rows, Sink* sink,
                      ErrorText* error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, OnPngError, OnPngWarning);
  if (png == nullptr) {
    std::snprintf(error->message, sizeof(error->message), "png_create_write_struct failed");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(error->message, sizeof(error->message), "png_create_info_struct failed");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, sink, WriteToSink, FlushSink);
  png_set_compression_level(png, options.zlib_level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, options.filter_sub ? PNG_FILTER_SUB : PNG_ALL_FILTERS);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8,
               options.keep_alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  // RGB output from RGBA rows: libpng drops the filler byte after each pixel.
  if (!options.keep_alpha) png_set_filler(png, 0, PNG_FILLER_AFTER);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

std::string ErrnoText(int error) { return std::generic_category().message(error); }

// Writes bytes to path; on failure removes the partial file and returns the reason.
std::string WriteFile(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return ErrnoText(errno);
  const std::size_t written = std::fwrite(bytes.data(), 1, bytes.size(), file);
  const int write_errno = errno;
  // fclose flushes: a full disk often shows only here.
  const int close_result = std::fclose(file);
  const int close_errno = errno;
  std::string reason;
  if (written != bytes.size()) {
    reason = ErrnoText(write_errno);
  } else if (close_result != 0) {
    reason = ErrnoText(close_errno);
  }
  if (!reason.empty()) {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
  }
  return reason;
}


// Buffers reused from one frame to the next by the sequence writer.
struct EncodeScratch {
  std::vector<std::uint8_t> rgb;  // the image without its alpha, for fpng
  std::vector<png_bytep> rows;    // libpng's row pointers
};

// Encodes into *bytes (replacing its contents, keeping its storage).
void EncodePngInto(const Image& image, const PngOptions& options, EncodeScratch* scratch,
                   std::vector<std::uint8_t>* bytes) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) *
                                 static_cast<std::size_t>(image.height) * Image::kChannels) {
    throw std::runtime_error("EncodePng: image is empty or its pixel buffer does not match " +
                             std::to_string(image.width) + "x" + std::to_string(image.height));
  }
  bytes->clear();
  if (options.compressor == PngCompressor::kFpng) {
    // fpng_init detects SSE4.1 and PCLMUL once (CRC-32 and Adler-32 run 2x faster with them).
    static std::once_flag fpng_ready;
    std::call_once(fpng_ready, fpng::fpng_init);
    const void* pixels = image.pixels.data();
    std::uint32_t channels = Image::kChannels;
    if (!options.keep_alpha) {
      const std::size_t count = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
      // Four bytes copied per pixel, the fourth overwritten by the next
      // pixel (one spare byte at the end): measured 0.09 against 0.13 ms
      // per 640x480 frame for three single-byte copies.
      scratch->rgb.resize(3 * count + 1);
      const std::uint8_t* in = image.pixels.data();
      std::uint8_t* out = scratch->rgb.data();
      for (std::size_t i = 0; i < count; ++i, in += 4, out += 3) std::memcpy(out, in, 4);
      pixels = scratch->rgb.data();
      channels = 3;
    }
    if (!fpng::fpng_encode_image_to_memory(pixels, static_cast<std::uint32_t>(image.width),
                                           static_cast<std::uint32_t>(image.height), channels, *bytes)) {
      throw std::runtime_error("EncodePng: fpng failed");
    }
    return;
  }
  if (options.zlib_level < 0 || options.zlib_level > 9) {
    throw std::runtime_error("EncodePng: zlib_level " + std::to_string(options.zlib_level) +
                             " out of range 0..9");
  }
  scratch->rows.resize(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    // libpng's API takes non-const rows but only reads them when writing.
    scratch->rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.At(0, y));
  }
  bytes->reserve(image.pixels.size() / 4);
  Sink sink{bytes};
  ErrorText error;
  if (!EncodeWithLibpng(image, options, scratch->rows.data(), &sink, &error)) {
    throw std::runtime_error(std::string("EncodePng: libpng: ") + error.message);
  }
}

// Encodes and writes one file; throws naming the path.
void WritePngWith(const std::filesystem::path& path, const Image& image, const PngOptions& options,
                  EncodeScratch* scratch, std::vector<std::uint8_t>* bytes) {
  try {
    EncodePngInto(image, options, scratch, bytes);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write PNG '" + path.string() + "': " + e.what());
  }
  if (const std::string reason = WriteFile(path, *bytes); !reason.empty()) {
    throw std::runtime_error("cannot write PNG '" + path.string() + "': " + reason);
  }
}

}  // namespace

std::vector<std::uint8_t> EncodePng(const Image& image, const PngOptions& options) {
  EncodeScratch scratch;
  std::vector<std::uint8_t> bytes;
  EncodePngInto(image, options, &scratch, &bytes);
  return bytes;
}

void WritePng(const std::filesystem::path& path, const Image& image, const PngOptions& options) {
  EncodeScratch scratch;
  std::vector<std::uint8_t> bytes;
  WritePngWith(path, image, options, &scratch, &bytes);
}

struct PngSequenceWriter::Impl {
  std::filesystem::path directory;
  PngOptions options;

  std::mutex mutex;
  std::condition_variable changed;
  // Guarded by mutex. While has_job, `job` belongs to the worker.
  bool has_job = false;
  bool stopping = false;
  bool finished = false;
  Image job;
  int job_index = 0;
  std::string error;  // first failure, with the file's path
  int frames_queued = 0;
  // The worker's, reused between frames.
  EncodeScratch scratch;
  std::vector<std::uint8_t> bytes;

  std::thread worker;

  void Run() {
    std::unique_lock lock(mutex);
    for (;;) {
      changed.wait(lock, [this] { return has_job || stopping; });
      if (!has_job) return;
      const int index = job_index;
      lock.unlock();
      const std::filesystem::path path = directory / FrameFileName(index);
      std::string failure;
      try {
        WritePngWith(path, job, options, &scratch, &bytes);
      } catch (const std::exception& e) {
        failure = e.what();
      }
      lock.lock();
      if (!failure.empty() && error.empty()) error = failure;
      has_job = false;
      changed.notify_all();
    }
  }

  // Waits until the worker is idle. Requires lock held on mutex.
  void WaitIdle(std::unique_lock<std::mutex>& lock) {
    changed.wait(lock, [this] { return !has_job; });
  }
};

PngSequenceWriter::PngSequenceWriter(const std::filesystem::path& directory,
                                     const PngOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->directory = directory;
  impl_->options = options;
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory)) {
    throw std::runtime_error("cannot create frame directory '" + directory.string() +
                             "': " + (error ? error.message() : std::string("not a directory")));
  }
  impl_->worker = std::thread([impl = impl_.get()] { impl->Run(); });
}

PngSequenceWriter::~PngSequenceWriter() {
  try {
    Finish();
  } catch (...) {
    // Reported only through Finish; a destructor must not throw.
  }
}

Image PngSequenceWriter::Write(Image image) {
  std::unique_lock lock(impl_->mutex);
  impl_->WaitIdle(lock);
  if (!impl_->error.empty()) throw std::runtime_error(impl_->error);
  if (impl_->finished) {
    throw std::runtime_error("PngSequenceWriter: Write after Finish for '" +
                             impl_->directory.string() + "'");
  }
  std::swap(impl_->job, image);  // `image` now holds the finished frame's buffer
  impl_->job_index = ++impl_->frames_queued;
  impl_->has_job = true;
  impl_->changed.notify_all();
  return image;
}

void PngSequenceWriter::Finish() {
  {
    std::unique_lock lock(impl_->mutex);
    impl_->WaitIdle(lock);
    impl_->stopping = true;
    impl_->finished = true;
    impl_->changed.notify_all();
  }
  if (impl_->worker.joinable()) impl_->worker.join();
  std::lock_guard lock(impl_->mutex);
  if (!impl_->error.empty()) throw std::runtime_error(impl_->error);
}

const std::filesystem::path& PngSequenceWriter::directory() const { return impl_->directory; }

int PngSequenceWriter::frames_queued() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->frames_queued;
}

std::string PngSequenceWriter::FrameFileName(int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%06d.png", index);
  return name;
}

}  // namespace naobox::render
