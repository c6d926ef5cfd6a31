#include "overlay.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iterator>
#include <string>
#include <utility>

#include "naobox/render/camera.h"

#include "font.h"

namespace naobox::render::internal {
namespace {

constexpr int kMarginPx = 6;              // from the image border, at scale 1
constexpr float kPanelDarkening = 0.45f;  // keeps text legible on the bright mat
constexpr Rgb kTextColor{240, 240, 235};
constexpr Rgb kScoreColor{255, 225, 90};
constexpr int kLabelGapPx = 4;        // marker disc (at least 3 px) to its label, at scale 1
constexpr int kLabelSpacingPx = 2;    // between stacked labels, at scale 1
constexpr int kLabelFarSlackPx = 2;   // beyond the gap: farther, the label gets a leader line

// Decodes the next UTF-8 code point at *pos; invalid bytes decode as '?'.
char32_t NextCodePoint(std::string_view text, std::size_t* pos) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(*pos);
  int length = 1;
  char32_t code = lead;
  if (lead >= 0xF0) {
    length = 4;
    code = lead & 0x07u;
  } else if (lead >= 0xE0) {
    length = 3;
    code = lead & 0x0Fu;
  } else if (lead >= 0xC0) {
    length = 2;
    code = lead & 0x1Fu;
  } else if (lead >= 0x80) {
    ++*pos;
    return U'?';
  }
  if (*pos + static_cast<std::size_t>(length) > text.size()) {
    *pos = text.size();
    return U'?';
  }
  for (int i = 1; i < length; ++i) {
    const unsigned char next = byte(*pos + static_cast<std::size_t>(i));
    if ((next & 0xC0u) != 0x80u) {
      *pos += static_cast<std::size_t>(i);
      return U'?';
    }
    code = (code << 6) | (next & 0x3Fu);
  }
  *pos += static_cast<std::size_t>(length);
  return code;
}

// The marker's linear colour as the shader shows it.
std::uint8_t ToSrgb8(float linear) {
  return static_cast<std::uint8_t>(
      std::lround(255.0 * std::pow(std::clamp(static_cast<double>(linear), 0.0, 1.0), 1.0 / 2.2)));
}

void FillBlock(int x, int y, int size, Rgb color, Image* image) {
  const int x0 = std::max(x, 0), x1 = std::min(x + size, image->width);
  const int y0 = std::max(y, 0), y1 = std::min(y + size, image->height);
  for (int row = y0; row < y1; ++row) {
    for (int col = x0; col < x1; ++col) {
      std::uint8_t* p = image->At(col, row);
      p[0] = color.r;
      p[1] = color.g;
      p[2] = color.b;
    }
  }
}

void DrawGlyphs(std::string_view utf8, int x, int y, int scale, Rgb color, Image* image) {
  const int advance = (kGlyphWidth + 1) * scale;
  std::size_t pos = 0;
  for (int pen_x = x; pos < utf8.size(); pen_x += advance) {
    const Glyph& glyph = GlyphFor(NextCodePoint(utf8, &pos));
    if (pen_x >= image->width) break;
    for (int row = 0; row < kGlyphHeight; ++row) {
      for (int col = 0; col < kGlyphWidth; ++col) {
        if ((glyph[static_cast<std::size_t>(row)] >> (kGlyphWidth - 1 - col)) & 1u) {
          FillBlock(pen_x + col * scale, y + row * scale, scale, color, image);
        }
      }
    }
  }
}

}  // namespace

int TextScale(int image_height) { return std::max(1, image_height / 600 + 1); }

int TextWidth(std::string_view utf8, int scale) {
  int count = 0;
  for (std::size_t pos = 0; pos < utf8.size(); ++count) NextCodePoint(utf8, &pos);
  return count == 0 ? 0 : (count * (kGlyphWidth + 1) - 1) * scale;
}

int LineHeight(int scale) { return (kGlyphHeight + 3) * scale; }

void DrawText(std::string_view utf8, int x, int y, int scale, Rgb color, Image* image) {
  DrawGlyphs(utf8, x + scale, y + scale, scale, Rgb{0, 0, 0}, image);
  DrawGlyphs(utf8, x, y, scale, color, image);
}

void DarkenRect(int x0, int y0, int x1, int y1, float factor, Image* image) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, image->width);
  y1 = std::min(y1, image->height);
  const auto scale = static_cast<unsigned>(std::lround(factor * 256.0f));
  for (int row = y0; row < y1; ++row) {
    for (int col = x0; col < x1; ++col) {
      std::uint8_t* p = image->At(col, row);
      for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>((p[c] * scale) >> 8);
    }
  }
}


namespace {

std::string TimeText(const Scene& scene) {
  char text[48];
  std::snprintf(text, sizeof(text), "t = %.3f s", scene.time_s);
  return text;
}

int Pad(int scale) { return 3 * scale; }

// A label's box for its text: the glyph rows with the padding all round.
int LabelHeight(int scale) { return kGlyphHeight * scale + 2 * Pad(scale); }

LabelRect Clamped(LabelRect b, int image_width, int image_height, int margin) {
  const int mx = std::min(margin, std::max(0, (image_width - b.width) / 2));
  const int my = std::min(margin, std::max(0, (image_height - b.height) / 2));
  b.x = std::clamp(b.x, mx, std::max(mx, image_width - b.width - mx));
  b.y = std::clamp(b.y, my, std::max(my, image_height - b.height - my));
  return b;
}

// The point of the box nearest to p.
Eigen::Vector2d NearestPoint(const LabelRect& b, const Eigen::Vector2d& p) {
  return Eigen::Vector2d(std::clamp(p.x(), static_cast<double>(b.x), static_cast<double>(b.x + b.width)),
                         std::clamp(p.y(), static_cast<double>(b.y), static_cast<double>(b.y + b.height)));
}

// A line of `scale`-pixel squares from a to b (pixel centres), clipped to the image.
void DrawLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int scale, Rgb color, Image* image) {
  const Eigen::Vector2d d = b - a;
  const int steps = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff())));
  for (int i = 0; i <= steps; ++i) {
    const Eigen::Vector2d p = a + d * (static_cast<double>(i) / steps);
    FillBlock(static_cast<int>(std::floor(p.x())) - scale / 2, static_cast<int>(std::floor(p.y())) - scale / 2,
              scale, color, image);
  }
}

// A ring of pixels whose centres lie in [inner, outer) from c, clipped to the image.
void DrawRing(const Eigen::Vector2d& c, double inner, double outer, Rgb color, Image* image) {
  const int x0 = std::max(0, static_cast<int>(std::floor(c.x() - outer)));
  const int x1 = std::min(image->width - 1, static_cast<int>(std::ceil(c.x() + outer)));
  const int y0 = std::max(0, static_cast<int>(std::floor(c.y() - outer)));
  const int y1 = std::min(image->height - 1, static_cast<int>(std::ceil(c.y() + outer)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double d = (Eigen::Vector2d(x + 0.5, y + 0.5) - c).norm();
      if (d >= inner && d < outer) FillBlock(x, y, 1, color, image);
    }
  }
}

// The ring drawn round a labelled marker, so that the point stays visible
// when the marker is inside a robot (a blow lands on a surface): its radius.
double MarkerRingRadius(const MarkerLabel& label, int scale) {
  return std::max(label.radius_px, 3.0 * scale) + scale;
}

}  // namespace

std::vector<std::optional<LabelRect>> PlaceLabels(const std::vector<LabelRequest>& requests,
                                                  const std::vector<LabelRect>& reserved,
                                                  const std::vector<LabelRect>& discs, int image_width,
                                                  int image_height, int scale) {
  const int margin = 2 * scale;
  std::vector<LabelRect> taken = reserved;
  std::vector<std::optional<LabelRect>> out;
  out.reserve(requests.size());
  for (const LabelRequest& request : requests) {
    const int w = request.width, h = request.height;
    if (w <= 0 || h <= 0 || w > image_width || h > image_height) {
      out.emplace_back(std::nullopt);
      continue;
    }
    const auto free = [&](const LabelRect& b) {
      return b.Inside(image_width, image_height) &&
             std::none_of(taken.begin(), taken.end(), [&](const LabelRect& t) { return b.Overlaps(t); });
    };
    const auto discs_end =
        request.discs_to_avoid < 0
            ? discs.end()
            : discs.begin() + std::min<std::ptrdiff_t>(request.discs_to_avoid, std::ssize(discs));
    const auto clear_of_discs = [&](const LabelRect& b) {
      return std::none_of(discs.begin(), discs_end, [&](const LabelRect& d) { return b.Overlaps(d); });
    };
    // Beside the marker, right then left, vertically centred on it; then
    // stacked below and above on either side, one label (and a spacing) per step.
    const double reach = std::max(std::abs(request.radius_px), 3.0 * scale) + kLabelGapPx * scale;
    const int right_x = static_cast<int>(std::ceil(request.anchor_px.x() + reach));
    const int left_x = static_cast<int>(std::floor(request.anchor_px.x() - reach)) - w;
    const int y0 = static_cast<int>(std::lround(request.anchor_px.y() - 0.5 * h));
    const int step = h + kLabelSpacingPx * scale;
    std::vector<LabelRect> candidates{{right_x, y0, w, h}, {left_x, y0, w, h}};
    for (int k = 1; k <= image_height / step + 1; ++k) {
      for (const int x : {right_x, left_x}) {
        candidates.push_back({x, y0 + k * step, w, h});
        candidates.push_back({x, y0 - k * step, w, h});
      }
    }
    for (LabelRect& c : candidates) c = Clamped(c, image_width, image_height, margin);
    // Then every place of a regular grid over the image, nearest to the
    // preferred one first (ties in grid order), made only when needed.
    std::vector<LabelRect> grid;
    const auto make_grid = [&] {
      const int dx = 4 * scale, dy = 2 * scale;
      std::vector<std::pair<long long, LabelRect>> by_distance;
      for (int y = 0; y + h <= image_height; y += dy) {
        for (int x = 0; x + w <= image_width; x += dx) {
          const long long ex = x - candidates.front().x, ey = y - candidates.front().y;
          by_distance.push_back({ex * ex + ey * ey, LabelRect{x, y, w, h}});
        }
      }
      std::stable_sort(by_distance.begin(), by_distance.end(),
                       [](const auto& p, const auto& q) { return p.first < q.first; });
      for (const auto& entry : by_distance) grid.push_back(entry.second);
    };
    // Clear of the markers' discs if at all possible: the stacks, then the
    // grid; only then over a disc.
    std::optional<LabelRect> chosen;
    const auto first = [&](const std::vector<LabelRect>& places, bool need_clear) {
      for (const LabelRect& c : places) {
        if (free(c) && (!need_clear || clear_of_discs(c))) {
          chosen = c;
          return true;
        }
      }
      return false;
    };
    if (!first(candidates, true)) {
      make_grid();
      if (!first(grid, true) && !first(candidates, false)) first(grid, false);
    }
    if (chosen) taken.push_back(*chosen);
    out.push_back(chosen);
  }
  return out;
}

OverlayLayout LayoutOverlay(const Scene& scene, const Eigen::Matrix4d& clip_from_world, int image_width,
                            int image_height) {
  OverlayLayout layout;
  const int scale = TextScale(image_height);
  const int margin = kMarginPx * scale;
  const int line_height = LineHeight(scale);
  const int pad = Pad(scale);

  // Top-left block: the time, then the caller's lines.
  int block_width = TextWidth(TimeText(scene), scale);
  for (const std::string& line : scene.overlay_lines) block_width = std::max(block_width, TextWidth(line, scale));
  const int lines = 1 + static_cast<int>(scene.overlay_lines.size());
  layout.panels.push_back(
      {margin - pad, margin - pad, block_width + 2 * pad, lines * line_height - 2 * scale + 2 * pad});
  if (!scene.scoreboard.empty()) {
    const int width = TextWidth(scene.scoreboard, scale);
    const int x = image_width - margin - width;
    layout.panels.push_back({x - pad, margin - pad, width + 2 * pad, line_height - 2 * scale + 2 * pad});
  }

  // Every marker's disc on screen (labelled or not), and the labels wanted:
  // each keeps clear of its own and the earlier discs.
  std::vector<LabelRequest> requests;
  std::vector<LabelRect> discs;
  for (std::size_t i = 0; i < scene.markers.size(); ++i) {
    const Marker& marker = scene.markers[i];
    const Eigen::Vector4d p_C = clip_from_world * marker.p_W.homogeneous();
    if (!(p_C.w() > 1e-9)) continue;  // behind the camera
    const Eigen::Vector2d anchor((0.5 * p_C.x() / p_C.w() + 0.5) * image_width,
                                 (0.5 - 0.5 * p_C.y() / p_C.w()) * image_height);
    if (!anchor.allFinite() || anchor.x() < 0.0 || anchor.y() < 0.0 || anchor.x() >= image_width ||
        anchor.y() >= image_height) {
      continue;  // off the image: nothing to point at
    }
    // Projected radius: clip y scale is f / w, image half-height per unit.
    // (At most the image's size: a marker at the lens covers it all anyway.)
    const double radius_px =
        std::min(std::abs(marker.radius_m * clip_from_world(1, 1) / p_C.w() * 0.5 * image_height),
                 static_cast<double>(std::max(image_width, image_height)));
    if (!std::isfinite(radius_px)) continue;
    // The disc with the ring drawn round it when labelled (MarkerRingRadius).
    const double r = std::max(radius_px, 3.0 * scale) + 3 * scale;
    const int x0 = static_cast<int>(std::floor(anchor.x() - r)), y0 = static_cast<int>(std::floor(anchor.y() - r));
    discs.push_back({x0, y0, static_cast<int>(std::ceil(anchor.x() + r)) - x0,
                     static_cast<int>(std::ceil(anchor.y() + r)) - y0});
    if (marker.label.empty()) continue;
    requests.push_back({anchor, radius_px, TextWidth(marker.label, scale) + 2 * pad, LabelHeight(scale),
                        static_cast<int>(discs.size())});
    MarkerLabel label;
    label.marker = static_cast<int>(i);
    label.anchor_px = anchor;
    label.radius_px = radius_px;
    layout.labels.push_back(label);
  }
  const std::vector<std::optional<LabelRect>> placed =
      PlaceLabels(requests, layout.panels, discs, image_width, image_height, scale);
  std::vector<MarkerLabel> labels;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (!placed[i]) continue;
    MarkerLabel label = layout.labels[i];
    label.box = *placed[i];
    const double distance = (NearestPoint(label.box, label.anchor_px) - label.anchor_px).norm();
    label.leader = distance > std::max(label.radius_px, 3.0 * scale) + (kLabelGapPx + kLabelFarSlackPx) * scale;
    labels.push_back(label);
  }
  layout.labels = std::move(labels);
  return layout;
}

void DrawOverlay(const Scene& scene, const Eigen::Matrix4d& clip_from_world, Image* image) {
  const int scale = TextScale(image->height);
  const int margin = kMarginPx * scale;
  const int line_height = LineHeight(scale);
  const int pad = Pad(scale);
  const OverlayLayout layout = LayoutOverlay(scene, clip_from_world, image->width, image->height);
  const auto darken = [&](const LabelRect& b) {
    DarkenRect(b.x, b.y, b.x + b.width, b.y + b.height, kPanelDarkening, image);
  };

  // Top-left block: the time, then the caller's lines, on one dark panel.
  darken(layout.panels[0]);
  DrawText(TimeText(scene), margin, margin, scale, kTextColor, image);
  for (std::size_t i = 0; i < scene.overlay_lines.size(); ++i) {
    DrawText(scene.overlay_lines[i], margin, margin + static_cast<int>(i + 1) * line_height, scale, kTextColor,
             image);
  }
  if (!scene.scoreboard.empty()) {
    darken(layout.panels[1]);
    DrawText(scene.scoreboard, layout.panels[1].x + pad, margin, scale, kScoreColor, image);
  }

  // A ring round each labelled marker and the leader lines first (with dark
  // shadows), so that the label panels drawn over them keep their text clear.
  const auto color_of = [&](const MarkerLabel& label) {
    const Color& c = scene.markers[static_cast<std::size_t>(label.marker)].color;
    return Rgb{ToSrgb8(c.r), ToSrgb8(c.g), ToSrgb8(c.b)};
  };
  for (const MarkerLabel& label : layout.labels) {
    const double ring = MarkerRingRadius(label, scale);
    DrawRing(label.anchor_px, ring - scale, ring + 2 * scale, Rgb{0, 0, 0}, image);
    DrawRing(label.anchor_px, ring, ring + scale, color_of(label), image);
  }
  for (const MarkerLabel& label : layout.labels) {
    if (!label.leader) continue;
    const Eigen::Vector2d end = NearestPoint(label.box, label.anchor_px);
    const Eigen::Vector2d d = end - label.anchor_px;
    const Eigen::Vector2d start =
        label.anchor_px + d.normalized() * std::min(d.norm(), MarkerRingRadius(label, scale) + scale);
    const Eigen::Vector2d shadow = Eigen::Vector2d::Constant(scale);
    DrawLine(start + shadow, end + shadow, scale, Rgb{0, 0, 0}, image);
    DrawLine(start, end, scale, color_of(label), image);
  }
  for (const MarkerLabel& label : layout.labels) {
    darken(label.box);
    DrawText(scene.markers[static_cast<std::size_t>(label.marker)].label, label.box.x + pad, label.box.y + pad,
             scale, color_of(label), image);
  }
}

}  // namespace naobox::render::internal

namespace naobox::render {

std::vector<LabelRect> OverlayPanels(const Scene& scene, int image_width, int image_height) {
  Scene text_only;
  text_only.time_s = scene.time_s;
  text_only.overlay_lines = scene.overlay_lines;
  text_only.scoreboard = scene.scoreboard;
  return internal::LayoutOverlay(text_only, Eigen::Matrix4d::Identity(), image_width, image_height).panels;
}

std::vector<MarkerLabel> LayoutMarkerLabels(const Scene& scene, const CameraView& camera, int image_width,
                                            int image_height) {
  const double aspect = static_cast<double>(image_width) / image_height;
  const Eigen::Matrix4d clip_from_world = ClipFromView(camera, aspect) * ViewFromWorld(camera);
  return internal::LayoutOverlay(scene, clip_from_world, image_width, image_height).labels;
}

}  // namespace naobox::render
