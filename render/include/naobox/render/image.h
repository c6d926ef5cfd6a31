// An RGBA8 picture in memory, top row first: what the renderer produces and
// the PNG writer consumes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace naobox::render {

struct Image {
  static constexpr int kChannels = 4;  // R, G, B, A; alpha is 255 for rendered frames

  int width = 0;   // pixels
  int height = 0;  // pixels
  // Row-major, top row first, width * kChannels bytes per row, no padding.
  std::vector<std::uint8_t> pixels;

  // Sets the size and makes `pixels` hold exactly that many bytes, keeping the
  // storage when it is already large enough (so a reused image never reallocates).
  void Resize(int new_width, int new_height) {
    width = new_width;
    height = new_height;
    pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * kChannels);
  }

  // Pointer to the pixel in column x, row y (y = 0 is the top row). Precondition: in range.
  std::uint8_t* At(int x, int y) { return pixels.data() + Offset(x, y); }
  const std::uint8_t* At(int x, int y) const { return pixels.data() + Offset(x, y); }

 private:
  std::size_t Offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(x)) *
           kChannels;
  }
};

}  // namespace naobox::render
