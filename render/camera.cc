#include "naobox/render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace naobox::render {
namespace {

constexpr std::array<std::string_view, 6> kPresetNames = {"side",     "front", "overhead",
                                                          "attacker", "orbit", "strike"};
constexpr double kPi = 3.14159265358979323846;
constexpr double kFovYRad = 40.0 * kPi / 180.0;
// Fraction of the half field of view that the fitted box may fill: leaves a
// margin so that limbs swinging between frames rarely touch the border.
constexpr double kFillFraction = 0.82;
// A fitted box never shrinks below this half-extent (m), so that a lone robot
// or a crouch does not zoom in absurdly close.
constexpr double kMinHalfExtentM = 0.22;
// The strike camera's region never shrinks below this half-extent (m): a fist
// and a head fill the frame without the lens ending up inside the arm.
constexpr double kStrikeMinHalfExtentM = 0.10;
// Its elevation above the horizontal: low, so the fist and the face it goes
// for are seen from the side, not from above the shoulders.
constexpr double kStrikeElevationDeg = 20.0;

struct Box3 {
  Eigen::Vector3d min_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max_W = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  bool Empty() const { return !(min_W.x() <= max_W.x()); }
  void Add(const Eigen::Vector3d& p_W) {
    min_W = min_W.cwiseMin(p_W);
    max_W = max_W.cwiseMax(p_W);
  }
};

// Local half-extents of a primitive's bounding box in its own frame.
Eigen::Vector3d HalfExtents(const Primitive& primitive) {
  switch (primitive.type) {
    case PrimitiveType::kBox:
      return 0.5 * primitive.box_size_m.cwiseAbs();
    case PrimitiveType::kSphere:
      return Eigen::Vector3d::Constant(std::abs(primitive.radius_m));
    case PrimitiveType::kCylinder:
      return Eigen::Vector3d(std::abs(primitive.radius_m), std::abs(primitive.radius_m),
                             0.5 * std::abs(primitive.length_m));
  }
  return Eigen::Vector3d::Zero();
}

// The box grown about its centre to at least `min_half_m` each way.
Box3 GrownAbout(Box3 box, double min_half_m) {
  const Eigen::Vector3d center_W = 0.5 * (box.min_W + box.max_W);
  const Eigen::Vector3d half_W = (0.5 * (box.max_W - box.min_W)).cwiseMax(Eigen::Vector3d::Constant(min_half_m));
  box.min_W = center_W - half_W;
  box.max_W = center_W + half_W;
  return box;
}

Box3 SceneBox(const Scene& scene) {
  Box3 box;
  for (const Primitive& primitive : scene.primitives) {
    // World box of the oriented local box: |R| * half-extents around the centre.
    const Eigen::Vector3d half_W = primitive.X_WP.linear().cwiseAbs() * HalfExtents(primitive);
    const Eigen::Vector3d center_W = primitive.X_WP.translation();
    if (!half_W.allFinite() || !center_W.allFinite()) continue;
    box.Add(center_W - half_W);
    box.Add(center_W + half_W);
  }
  if (box.Empty()) {
    const Ring& ring = scene.ring;
    box.Add(Eigen::Vector3d(ring.center_W.x() - ring.half_size_m,
                            ring.center_W.y() - ring.half_size_m, 0.0));
    box.Add(Eigen::Vector3d(ring.center_W.x() + ring.half_size_m,
                            ring.center_W.y() + ring.half_size_m, ring.post_height_m));
  }
  return GrownAbout(box, kMinHalfExtentM);
}

// The ring as drawn: the mat's square, up to the top of the corner posts.
Box3 RingBox(const Ring& ring) {
  Box3 box;
  double half = RingHalfSize(ring);
  for (const Eigen::Vector2d& corner : RingPostCorners(ring)) {
    half = std::max(half, (corner - ring.center_W).cwiseAbs().maxCoeff() + kRingPostRadiusM);
  }
  box.Add(Eigen::Vector3d(ring.center_W.x() - half, ring.center_W.y() - half, 0.0));
  box.Add(Eigen::Vector3d(ring.center_W.x() + half, ring.center_W.y() + half, RingPostHeight(ring)));
  return box;
}

// The strike camera's region: the focus box, grown about its centre to at
// least kStrikeMinHalfExtentM each way.
Box3 FocusBox(const Focus& focus) {
  Box3 box;
  box.Add(focus.min_W);
  box.Add(focus.max_W);
  return GrownAbout(box, kStrikeMinHalfExtentM);
}

// Direction from the target to the eye for an azimuth (from +x, towards +y)
// and an elevation above the floor.
Eigen::Vector3d Backward(double azimuth_rad, double elevation_rad) {
  return Eigen::Vector3d(std::cos(elevation_rad) * std::cos(azimuth_rad),
                         std::cos(elevation_rad) * std::sin(azimuth_rad), std::sin(elevation_rad));
}

double Deg(double degrees) { return degrees * kPi / 180.0; }

// Smallest distance along `backward` from the target at which all eight box
// corners fall inside the frustum (shrunk by kFillFraction).
double FitDistance(const Box3& box, const Eigen::Vector3d& target_W,
                   const Eigen::Vector3d& backward_W, const Eigen::Vector3d& up_W, double aspect) {
  const Eigen::Vector3d right_W = (-backward_W).cross(up_W).normalized();
  const Eigen::Vector3d true_up_W = right_W.cross(-backward_W);
  const double tan_y = std::tan(0.5 * kFovYRad) * kFillFraction;
  const double tan_x = tan_y * aspect;
  double distance = 0.0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p_W((i & 1) ? box.max_W.x() : box.min_W.x(),
                              (i & 2) ? box.max_W.y() : box.min_W.y(),
                              (i & 4) ? box.max_W.z() : box.min_W.z());
    const Eigen::Vector3d q = p_W - target_W;
    const double toward_eye = q.dot(backward_W);
    distance = std::max(distance, toward_eye + std::abs(q.dot(right_W)) / tan_x);
    distance = std::max(distance, toward_eye + std::abs(q.dot(true_up_W)) / tan_y);
  }
  return distance;
}

CameraView Place(const Box3& box, const Eigen::Vector3d& target_W,
                 const Eigen::Vector3d& backward_W, const Eigen::Vector3d& up_W, double distance) {
  CameraView camera;
  camera.fov_y_rad = kFovYRad;
  camera.p_WT = target_W;
  camera.p_WE = target_W + distance * backward_W;
  camera.up_W = up_W;
  const double radius = 0.5 * (box.max_W - box.min_W).norm();
  // Near plane in front of the closest corner; far plane past the outer floor.
  camera.near_m = std::max(0.02, 0.5 * (distance - radius));
  camera.far_m = distance + radius + 20.0;
  return camera;
}

}  // namespace

std::span<const std::string_view> CameraPresetNames() { return kPresetNames; }

std::string_view CameraPresetName(CameraPreset preset) {
  return kPresetNames[static_cast<std::size_t>(preset)];
}

std::optional<CameraPreset> ParseCameraPreset(std::string_view name) {
  for (std::size_t i = 0; i < kPresetNames.size(); ++i) {
    if (kPresetNames[i] == name) return static_cast<CameraPreset>(i);
  }
  return std::nullopt;
}

CameraView FitCamera(CameraPreset preset, const Scene& scene, double aspect) {
  const Box3 box = SceneBox(scene);
  const Eigen::Vector3d center_W = 0.5 * (box.min_W + box.max_W);
  const Eigen::Vector3d z_W = Eigen::Vector3d::UnitZ();
  switch (preset) {
    case CameraPreset::kSide: {
      const Eigen::Vector3d backward_W = Backward(Deg(-90.0), Deg(24.0));
      return Place(box, center_W, backward_W, z_W,
                   FitDistance(box, center_W, backward_W, z_W, aspect));
    }
    case CameraPreset::kFront: {
      const Eigen::Vector3d backward_W = Backward(Deg(-22.0), Deg(24.0));
      return Place(box, center_W, backward_W, z_W,
                   FitDistance(box, center_W, backward_W, z_W, aspect));
    }
    case CameraPreset::kOverhead: {
      // Straight down: image up is +y, so x runs to the right as in the side
      // view. The whole ring stays in view, mat and posts, with the robots
      // wherever they are (in the ring or thrown out of it).
      Box3 wide = RingBox(scene.ring);
      wide.Add(box.min_W);
      wide.Add(box.max_W);
      const Eigen::Vector3d wide_center_W = 0.5 * (wide.min_W + wide.max_W);
      const Eigen::Vector3d backward_W = z_W;
      const Eigen::Vector3d up_W = Eigen::Vector3d::UnitY();
      return Place(wide, wide_center_W, backward_W, up_W,
                   FitDistance(wide, wide_center_W, backward_W, up_W, aspect));
    }
    case CameraPreset::kAttacker: {
      // Behind red (-x), offset to its right (-y) and above the head; aimed a
      // little past the box centre so that blue sits in the middle of the frame.
      const Eigen::Vector3d backward_W = Backward(Deg(180.0 + 18.0), Deg(20.0));
      const Eigen::Vector3d target_W =
          center_W + Eigen::Vector3d(0.25 * (box.max_W.x() - box.min_W.x()), 0.0, 0.0);
      return Place(box, target_W, backward_W, z_W,
                   FitDistance(box, target_W, backward_W, z_W, aspect));
    }
    case CameraPreset::kOrbit: {
      // Start from the side view and turn anticlockwise seen from above. Fit
      // the bounding sphere so the distance does not breathe as the view turns.
      const double azimuth = Deg(-90.0) + kOrbitRateRadPerS * scene.time_s;
      const Eigen::Vector3d backward_W = Backward(azimuth, Deg(22.0));
      const double radius = 0.5 * (box.max_W - box.min_W).norm();
      const double tan_half = std::tan(0.5 * kFovYRad) * kFillFraction * std::min(1.0, aspect);
      const double distance = radius / std::sin(std::atan(tan_half));
      return Place(box, center_W, backward_W, z_W, distance);
    }
    case CameraPreset::kStrike: {
      // Without a focus: the side view of the whole scene.
      Eigen::Vector3d side_W = -Eigen::Vector3d::UnitY();
      Box3 region = box;
      if (scene.focus.has_value()) {
        const Box3 focus_box = FocusBox(*scene.focus);
        const Eigen::Vector3d horizontal(scene.focus->side_W.x(), scene.focus->side_W.y(), 0.0);
        // (A box of non-finite or absurd size, e.g. an empty Eigen box, is no focus.)
        constexpr double kMaxFocusSizeM = 1e3;
        if (focus_box.min_W.allFinite() && focus_box.max_W.allFinite() &&
            (focus_box.max_W - focus_box.min_W).maxCoeff() < kMaxFocusSizeM) {
          region = focus_box;
        }
        if (horizontal.allFinite() && horizontal.norm() > 1e-9) side_W = horizontal.normalized();
      }
      const double elevation = Deg(kStrikeElevationDeg);
      const Eigen::Vector3d backward_W = std::cos(elevation) * side_W + std::sin(elevation) * z_W;
      const Eigen::Vector3d target_W = 0.5 * (region.min_W + region.max_W);
      return Place(region, target_W, backward_W, z_W,
                   FitDistance(region, target_W, backward_W, z_W, aspect));
    }
  }
  return Place(box, center_W, Backward(Deg(-90.0), Deg(14.0)), z_W, 2.0);
}

Eigen::Matrix4d ViewFromWorld(const CameraView& camera) {
  const Eigen::Vector3d forward = (camera.p_WT - camera.p_WE).normalized();
  const Eigen::Vector3d right = forward.cross(camera.up_W).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = up.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -right.dot(camera.p_WE);
  view(1, 3) = -up.dot(camera.p_WE);
  view(2, 3) = forward.dot(camera.p_WE);
  return view;
}

Eigen::Matrix4d ClipFromView(const CameraView& camera, double aspect) {
  const double f = 1.0 / std::tan(0.5 * camera.fov_y_rad);
  const double n = camera.near_m;
  const double far = camera.far_m;
  Eigen::Matrix4d clip = Eigen::Matrix4d::Zero();
  clip(0, 0) = f / aspect;
  clip(1, 1) = f;
  clip(2, 2) = (far + n) / (n - far);
  clip(2, 3) = 2.0 * far * n / (n - far);
  clip(3, 2) = -1.0;
  return clip;
}

}  // namespace naobox::render
