// The overlay's bitmap font (private to render/).
#pragma once

#include <array>
#include <cstdint>

namespace naobox::render::internal {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 8;
inline constexpr int kGlyphsPerBand = 16;

// One byte per row, top row first; bit 4 is the leftmost column.
using Glyph = std::array<std::uint8_t, kGlyphHeight>;

// The glyph for a Unicode code point; '?' for those the font lacks.
const Glyph& GlyphFor(char32_t code_point);

}  // namespace naobox::render::internal
