// How the frames look, stated once: the ring's shapes and the lighting. The
// renderer draws with these, and any other view of a Scene (the browser
// replay, replay/) takes them from here so that it looks the same.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "naobox/render/scene.h"

namespace naobox::render {

// Per-vertex lighting in linear RGB: colour x (ambient + ambient_sky n_z +
// diffuse max(n . to_light, 0)), clamped, then written as sRGB (gamma 2.2).
// Markers: colour x (0.8 + 0.35 max(n . to_light, 0)).
struct Lighting {
  Eigen::Vector3d to_light_W;           // unit, towards the directional light
  double ambient = 0.26;
  double ambient_sky = 0.08;            // faces towards the sky keep a little more
  double diffuse = 0.78;
  std::array<float, 3> clear_srgb{};    // the background
};
const Lighting& FrameLighting();

// The ring of `ring` as solid shapes: the outer floor, the mat and its
// border on z = 0 (mat top), the corner posts and the ropes.
std::vector<Primitive> RingPrimitives(const Ring& ring);

}  // namespace naobox::render
