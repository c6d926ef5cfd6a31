// Text and labels blended into a rendered image on the CPU (private to render/).
// A few hundred glyphs cost well under 0.1 ms this way, less than a GL text pass.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string_view>
#include <vector>

#include "naobox/render/image.h"
#include "naobox/render/labels.h"
#include "naobox/render/scene.h"

namespace naobox::render::internal {

struct Rgb {
  std::uint8_t r = 255, g = 255, b = 255;
};

// Glyph size multiplier for an image height: 1 up to 599 rows, 2 from 600 (720p), ...
int TextScale(int image_height);
// Width in pixels of a UTF-8 string at a scale.
int TextWidth(std::string_view utf8, int scale);
int LineHeight(int scale);

// Draws one line with its top-left corner at (x, y), with a 1-pixel dark shadow;
// clipped to the image.
void DrawText(std::string_view utf8, int x, int y, int scale, Rgb color, Image* image);
// Multiplies the pixels of [x0, x1) x [y0, y1) by factor, clipped to the image.
void DarkenRect(int x0, int y0, int x1, int y1, float factor, Image* image);

// What PlaceLabels needs of one label: where its marker is on screen and
// the label's size.
struct LabelRequest {
  Eigen::Vector2d anchor_px = Eigen::Vector2d::Zero();  // marker centre, x right, y down
  double radius_px = 0.0;                               // marker disc radius
  int width = 0, height = 0;                            // the label's box
  // How many of PlaceLabels' discs (the first ones) this label keeps clear
  // of: its own marker's and earlier ones, so that a later marker never
  // moves it. -1: all of them.
  int discs_to_avoid = -1;
};

// Places the labels in order (labels.h, LayoutMarkerLabels, says where):
// none overlaps an earlier one or `reserved` (the overlay panels), all lie in
// the image; where possible none covers a disc of `discs` (the markers,
// LabelRequest::discs_to_avoid). A
// label with no free place gets nullopt.
std::vector<std::optional<LabelRect>> PlaceLabels(const std::vector<LabelRequest>& requests,
                                                  const std::vector<LabelRect>& reserved,
                                                  const std::vector<LabelRect>& discs, int image_width,
                                                  int image_height, int scale);

// The panels and labels of a frame, as LayoutMarkerLabels and OverlayPanels
// give them.
struct OverlayLayout {
  std::vector<LabelRect> panels;  // [0]: top-left block; [1]: scoreboard, if any
  std::vector<MarkerLabel> labels;
};
OverlayLayout LayoutOverlay(const Scene& scene, const Eigen::Matrix4d& clip_from_world, int image_width,
                            int image_height);

// Time, overlay lines, scoreboard and marker labels with their leader lines.
// clip_from_world projects marker positions to place their labels.
void DrawOverlay(const Scene& scene, const Eigen::Matrix4d& clip_from_world, Image* image);

}  // namespace naobox::render::internal
