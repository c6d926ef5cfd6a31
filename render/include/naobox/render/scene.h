// The plain scene snapshot that crosses from the simulation to the renderer.
// The renderer reads only this struct: it never sees Bullet, the planner or
// the robot model (MuJoCo's mjvScene plays the same role).
#pragma once

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace naobox::render {

// Linear RGB in [0, 1], alpha in [0, 1].
struct Color {
  float r = 0.8f, g = 0.8f, b = 0.8f, a = 1.0f;
};

enum class PrimitiveType { kBox, kSphere, kCylinder };

// One solid shape. The pose X_WP places the shape's centre and axes in the
// world frame (x forward, y left, z up, metres).
struct Primitive {
  PrimitiveType type = PrimitiveType::kBox;
  // kBox: full extents along the local x, y, z axes (m).
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();
  // kSphere and kCylinder: radius (m). kCylinder: length along local z (m).
  double radius_m = 0.0;
  double length_m = 0.0;
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  Color color;
};

// A highlighted point, e.g. the contact point of a hit, with a short label
// drawn beside it on screen.
struct Marker {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m, world frame
  double radius_m = 0.015;
  Color color{1.0f, 0.9f, 0.1f, 1.0f};
  std::string label;  // e.g. "0.31 kg m/s"; empty for none
};

// The boxing ring drawn around the world origin's neighbourhood: a mat with a
// border on z = 0, corner posts and ropes. Purely visual: the physics floor is
// an infinite plane.
struct Ring {
  Eigen::Vector2d center_W = Eigen::Vector2d::Zero();  // m, on the floor
  double half_size_m = 0.8;   // half the side of the square mat
  double border_m = 0.05;     // width of the coloured border
  double post_height_m = 0.45;
  int rope_count = 3;
};

// The ring as the renderer draws it: the sizes above with the renderer's
// bounds (a half side of at least 5 cm, a border of at most half of it, posts
// at least 5 cm tall), and where the four corner posts stand.
inline constexpr double kRingPostRadiusM = 0.025;
inline double RingHalfSize(const Ring& ring) { return std::max(ring.half_size_m, 0.05); }
inline double RingBorder(const Ring& ring) {
  return std::clamp(ring.border_m, 0.0, 0.5 * RingHalfSize(ring));
}
inline double RingPostHeight(const Ring& ring) { return std::max(ring.post_height_m, 0.05); }
// The posts' axes on the floor (on the border's corners), anticlockwise from -x -y.
inline std::array<Eigen::Vector2d, 4> RingPostCorners(const Ring& ring) {
  const double c = RingHalfSize(ring) - 0.5 * RingBorder(ring);
  const Eigen::Vector2d& o = ring.center_W;
  return {o + Eigen::Vector2d(-c, -c), o + Eigen::Vector2d(c, -c), o + Eigen::Vector2d(c, c),
          o + Eigen::Vector2d(-c, c)};
}

// What the `strike` camera frames: the striking limb's tip and what it goes
// for, seen from the side of the striking hand, perpendicular to the line
// between the robots. scenarios/ fills it from the arena (the strike in
// flight, else the last blow landed); the renderer only reads it.
struct Focus {
  // The region to keep in view (world, m): an axis-aligned box around the
  // striking fist (or sole) and the opponent's head and torso.
  Eigen::Vector3d min_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_W = Eigen::Vector3d::Zero();
  // Unit and horizontal: from the line between the robots towards the
  // camera, i.e. towards the striking hand's side of the attacker.
  Eigen::Vector3d side_W = -Eigen::Vector3d::UnitY();
};

// What the renderer draws for one frame.
struct Scene {
  double time_s = 0.0;  // simulated time, shown in the overlay
  Ring ring;
  std::vector<Primitive> primitives;
  std::vector<Marker> markers;
  // Text drawn top-left, one entry per line (time is added by the renderer).
  std::vector<std::string> overlay_lines;
  // Hook for the fight mode: drawn top-right when not empty ("R1  red 2 : 1 blue").
  std::string scoreboard;
  // For the `strike` camera; without it that camera frames the whole scene
  // from the side.
  std::optional<Focus> focus;
};

}  // namespace naobox::render
