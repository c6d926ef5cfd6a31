#include "scene_builder.h"

#include <cstdio>

namespace naobox::scenarios {
namespace {

// Hits last a few milliseconds; a marker stays this long so frames show it.
constexpr double kMarkerPersistence_s = 0.3;
// Only blows at least this strong get a marker (touches and pushes are noise).
constexpr double kMarkerMinImpulse_n_s = 0.02;

render::Color Shade(int robot, const std::string& role) {
  // Red and blue shells; joints darker; fists darkest, like gloves.
  const render::Color base = robot == 0 ? render::Color{0.86f, 0.16f, 0.14f, 1.0f}
                                        : render::Color{0.16f, 0.36f, 0.88f, 1.0f};
  const float k = role == "fist" ? 0.45f : role == "joint" ? 0.62f : 1.0f;
  return {base.r * k, base.g * k, base.b * k, 1.0f};
}

render::Primitive ToPrimitive(const robots::Shape& shape, const Eigen::Isometry3d& X_WS,
                              render::Color color) {
  render::Primitive p;
  switch (shape.type) {
    case robots::ShapeType::kBox:
      p.type = render::PrimitiveType::kBox;
      p.box_size_m = shape.box_size_m;
      break;
    case robots::ShapeType::kSphere:
      p.type = render::PrimitiveType::kSphere;
      p.radius_m = shape.radius_m;
      break;
    case robots::ShapeType::kCylinder:
      p.type = render::PrimitiveType::kCylinder;
      p.radius_m = shape.radius_m;
      p.length_m = shape.length_m;
      break;
  }
  p.X_WP = X_WS;
  p.color = color;
  return p;
}

}  // namespace

render::Scene BuildScene(const arena::Arena& arena, const std::string& title) {
  render::Scene scene;
  scene.time_s = arena.time_s();
  scene.ring.center_W = Eigen::Vector2d(0.5 * arena.def().distance_m, 0.0);
  for (int r = 0; r < 2; ++r) {
    const robots::RobotModel& model = arena.model(r);
    const arena::RobotState& s = arena.state(r);
    for (size_t l = 0; l < model.links().size(); ++l) {
      for (const robots::Shape& shape : model.links()[l].visuals) {
        scene.primitives.push_back(ToPrimitive(shape, s.kin.X_WL[l] * shape.X_LS, Shade(r, shape.material)));
      }
    }
  }
  // Each blow's own impact impulse (its final value once the push after it
  // is measured), not a running sum of its contact.
  for (const arena::Hit& hit : arena.ledger().hits) {
    if (scene.time_s - hit.t_start_s > kMarkerPersistence_s || hit.impact_impulse_n_s() < kMarkerMinImpulse_n_s) continue;
    render::Marker marker;
    marker.p_W = hit.p_first_W;
    char label[64];
    std::snprintf(label, sizeof label, "%.3f N s", hit.impact_impulse_n_s());
    marker.label = label;
    scene.markers.push_back(marker);
  }
  if (!title.empty()) scene.overlay_lines.push_back(title);
  return scene;
}

}  // namespace naobox::scenarios
