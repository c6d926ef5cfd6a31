// Camera presets and the fit that keeps every primitive of a scene in view.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <string_view>

#include "naobox/render/scene.h"

namespace naobox::render {

// Named viewpoints. World frame: x from red towards blue, y left, z up.
enum class CameraPreset {
  kSide,      // from -y looking +y, slightly raised: x to the right, red on the left
  kFront,     // from beyond blue (+x) looking back at red's front, raised, yawed off the axis
  kOverhead,  // straight down on the whole ring (mat and posts), x to the right, y up in the image
  kAttacker,  // behind and above red's right shoulder, looking at blue
  kOrbit,     // circles the fighters at a fixed rate of simulated time (deterministic)
  kStrike,    // close on Scene::focus (a strike's fist and its target), from the striking hand's side
};

// A pinhole camera in the world frame.
struct CameraView {
  Eigen::Vector3d p_WE = Eigen::Vector3d(0.0, -2.0, 1.0);  // eye position, m
  Eigen::Vector3d p_WT = Eigen::Vector3d::Zero();          // point looked at, m
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();         // approximate image up
  double fov_y_rad = 0.7854;                               // vertical field of view
  double near_m = 0.05;
  double far_m = 30.0;
};

// Orbit rate: one turn every 24 s of simulated time, slow enough to read a fight.
inline constexpr double kOrbitRateRadPerS = 2.0 * 3.14159265358979323846 / 24.0;

// "side", "front", "overhead", "attacker", "orbit", "strike", in that order.
std::span<const std::string_view> CameraPresetNames();
std::string_view CameraPresetName(CameraPreset preset);
// The preset for a name from CameraPresetNames(); nullopt for anything else
// (callers print CameraPresetNames() in their message).
std::optional<CameraPreset> ParseCameraPreset(std::string_view name);

// Places the preset's camera so that the bounding box of scene.primitives
// (the ring's mat when there are none) fills the frame with a margin; the
// overhead camera fits that box and the ring, the strike camera the box of
// scene.focus (the primitives' without one). aspect = width / height.
// Depends only on the scene, so it is deterministic.
CameraView FitCamera(CameraPreset preset, const Scene& scene, double aspect);

// View matrix (camera frame C: x right, y up, looking down -z) from world.
Eigen::Matrix4d ViewFromWorld(const CameraView& camera);
// OpenGL clip-space projection (depth to [-1, 1]) for the camera.
Eigen::Matrix4d ClipFromView(const CameraView& camera, double aspect);

}  // namespace naobox::render
