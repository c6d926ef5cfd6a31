#include "naobox/render/look.h"

#include <algorithm>
#include <cstddef>

#include <Eigen/Geometry>

namespace naobox::render {
namespace {

constexpr double kOuterFloorHalfSizeM = 4.0;
constexpr double kMatThicknessM = 0.03;
constexpr double kRopeRadiusM = 0.007;

// Linear RGB.
constexpr Color kFloorColor{0.05f, 0.05f, 0.06f, 1.0f};
constexpr Color kMatColor{0.62f, 0.62f, 0.58f, 1.0f};
constexpr Color kBorderColor{0.03f, 0.22f, 0.16f, 1.0f};
constexpr Color kPostColor{0.55f, 0.56f, 0.58f, 1.0f};
constexpr Color kRopeColor{0.85f, 0.85f, 0.82f, 1.0f};

Primitive Box(double x, double y, double z, const Eigen::Vector3d& size, const Color& color) {
  Primitive p;
  p.type = PrimitiveType::kBox;
  p.box_size_m = size;
  p.X_WP.translation() = Eigen::Vector3d(x, y, z);
  p.color = color;
  return p;
}

// A cylinder whose local z runs from a to b.
Primitive Segment(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W, double radius, const Color& color) {
  Primitive p;
  p.type = PrimitiveType::kCylinder;
  p.radius_m = radius;
  p.length_m = (b_W - a_W).norm();
  p.X_WP.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b_W - a_W).toRotationMatrix();
  p.X_WP.translation() = 0.5 * (a_W + b_W);
  p.color = color;
  return p;
}

}  // namespace

const Lighting& FrameLighting() {
  // Light from above, behind the side camera's left shoulder.
  static const Lighting lighting{Eigen::Vector3d(-0.35, -0.55, 1.0).normalized(), 0.26, 0.08, 0.78,
                                 {0.16f, 0.17f, 0.20f}};
  return lighting;
}

std::vector<Primitive> RingPrimitives(const Ring& ring) {
  std::vector<Primitive> shapes;
  const double cx = ring.center_W.x(), cy = ring.center_W.y();
  const double h = RingHalfSize(ring);
  const double b = RingBorder(ring);
  const double mat_z = -0.5 * kMatThicknessM;  // mat top at z = 0
  // Outer floor slightly below the mat's bottom edge.
  shapes.push_back(Box(cx, cy, -kMatThicknessM - 0.005,
                       Eigen::Vector3d(2 * kOuterFloorHalfSizeM, 2 * kOuterFloorHalfSizeM, 0.01), kFloorColor));
  shapes.push_back(Box(cx, cy, mat_z, Eigen::Vector3d(2 * (h - b), 2 * (h - b), kMatThicknessM), kMatColor));
  if (b > 0.0) {
    // Four strips that tile the border without overlapping (no z-fighting).
    for (int sign : {-1, 1}) {
      shapes.push_back(Box(cx, cy + sign * (h - 0.5 * b), mat_z, Eigen::Vector3d(2 * h, b, kMatThicknessM),
                           kBorderColor));
      shapes.push_back(Box(cx + sign * (h - 0.5 * b), cy, mat_z, Eigen::Vector3d(b, 2 * (h - b), kMatThicknessM),
                           kBorderColor));
    }
  }
  const double post_height = RingPostHeight(ring);
  const std::array<Eigen::Vector2d, 4> corners = RingPostCorners(ring);  // on the border's corners
  for (const Eigen::Vector2d& corner : corners) {
    shapes.push_back(Segment(Eigen::Vector3d(corner.x(), corner.y(), 0.0),
                             Eigen::Vector3d(corner.x(), corner.y(), post_height), kRingPostRadiusM, kPostColor));
  }
  const int ropes = std::clamp(ring.rope_count, 0, 16);
  for (int r = 0; r < ropes; ++r) {
    // Evenly spaced, the top rope just under the post tops.
    const double z = post_height * 0.92 * (r + 1) / ropes;
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const Eigen::Vector2d& a = corners[k];
      const Eigen::Vector2d& e = corners[(k + 1) % corners.size()];
      shapes.push_back(Segment(Eigen::Vector3d(a.x(), a.y(), z), Eigen::Vector3d(e.x(), e.y(), z), kRopeRadiusM,
                               kRopeColor));
    }
  }
  return shapes;
}

}  // namespace naobox::render
