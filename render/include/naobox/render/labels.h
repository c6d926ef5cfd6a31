// Where the overlay puts its panels and each marker's label: pure functions
// of the scene, the camera and the image size, the same the renderer draws.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "naobox/render/camera.h"
#include "naobox/render/scene.h"

namespace naobox::render {

// A rectangle in pixels: top-left corner (x right, y down) and size.
struct LabelRect {
  int x = 0, y = 0, width = 0, height = 0;
  // Shares area with o (touching edges do not count).
  bool Overlaps(const LabelRect& o) const {
    return x < o.x + o.width && o.x < x + width && y < o.y + o.height && o.y < y + height;
  }
  bool Inside(int image_width, int image_height) const {
    return x >= 0 && y >= 0 && x + width <= image_width && y + height <= image_height;
  }
};

// One marker's label as drawn. The renderer also rings the marker (radius
// max(radius_px, 3 px) + 1 px, at scale 1) so that the point shows when the
// marker sits inside a robot's shape.
struct MarkerLabel {
  int marker = -1;               // index into Scene::markers
  LabelRect box;                 // the label's dark panel, the text inside it
  Eigen::Vector2d anchor_px = Eigen::Vector2d::Zero();  // the marker's projected centre
  double radius_px = 0.0;        // the marker's projected radius
  // The box is not beside its marker (moved off to keep clear of another
  // label or panel): a line joins the marker's disc to the box.
  bool leader = false;
};

// The dark panels of the overlay's text, top-left (time and overlay lines)
// and top-right (the scoreboard, when there is one).
std::vector<LabelRect> OverlayPanels(const Scene& scene, int image_width, int image_height);

// The labels of the markers that have one, lie in front of the camera and
// project inside the image, in the order of Scene::markers. Each is placed
// beside its marker (right, else left) when that place is free, else on the
// nearest free place (stacked above and below, then anywhere) with a leader
// line: no two boxes overlap, none overlaps a panel, all lie inside the
// image, and a label covers neither its own marker's disc nor an earlier
// one's where a place without exists. A label that finds no free place at
// all is left out. Earlier markers are placed first, so a new marker never
// moves an older label.
std::vector<MarkerLabel> LayoutMarkerLabels(const Scene& scene, const CameraView& camera,
                                            int image_width, int image_height);

}  // namespace naobox::render
