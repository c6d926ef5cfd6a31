// The renderer's fixture: two stick-figure boxers of 40 primitives each, red
// at the origin facing +x, blue at x = 0.32 facing -x (the scenario default).
// Used by the render tests and by tests/bench/render_bench.cc.
#pragma once

#include <Eigen/Geometry>
#include <numbers>
#include <vector>

#include "naobox/render/scene.h"

namespace naobox::render::testing {

inline constexpr double kTorsoDistanceM = 0.32;

// Appends one robot standing at X_WR (R: robot frame at the floor under the
// torso, x forward, z up), in a boxing guard.
inline void AddStickRobot(const Eigen::Isometry3d& X_WR, const Color& body, const Color& trim,
                          std::vector<Primitive>* out) {
  const Color joint{0.55f, 0.55f, 0.57f, 1.0f};
  const Color dark{0.02f, 0.02f, 0.03f, 1.0f};
  const auto box = [&](Eigen::Vector3d p_R, Eigen::Vector3d size, const Color& color) {
    Primitive primitive;
    primitive.type = PrimitiveType::kBox;
    primitive.box_size_m = size;
    primitive.X_WP = X_WR * Eigen::Translation3d(p_R);
    primitive.color = color;
    out->push_back(primitive);
  };
  const auto sphere = [&](Eigen::Vector3d p_R, double radius, const Color& color) {
    Primitive primitive;
    primitive.type = PrimitiveType::kSphere;
    primitive.radius_m = radius;
    primitive.X_WP = X_WR * Eigen::Translation3d(p_R);
    primitive.color = color;
    out->push_back(primitive);
  };
  // A cylinder from a to b (robot frame).
  const auto limb = [&](Eigen::Vector3d a_R, Eigen::Vector3d b_R, double radius,
                        const Color& color) {
    Primitive primitive;
    primitive.type = PrimitiveType::kCylinder;
    primitive.radius_m = radius;
    primitive.length_m = (b_R - a_R).norm();
    Eigen::Isometry3d X_RP = Eigen::Isometry3d::Identity();
    X_RP.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b_R - a_R).toRotationMatrix();
    X_RP.translation() = 0.5 * (a_R + b_R);
    primitive.X_WP = X_WR * X_RP;
    primitive.color = color;
    out->push_back(primitive);
  };
  using V = Eigen::Vector3d;
  for (double s : {1.0, -1.0}) {  // s = +1 left, -1 right
    // Leg: foot, ankle, shin, knee, thigh, hip, guards.
    box(V(0.02, s * 0.05, 0.015), V(0.16, 0.08, 0.03), trim);
    sphere(V(0.0, s * 0.05, 0.045), 0.025, joint);
    limb(V(0.0, s * 0.05, 0.05), V(0.01, s * 0.05, 0.15), 0.03, body);
    sphere(V(0.01, s * 0.05, 0.155), 0.032, joint);
    limb(V(0.01, s * 0.05, 0.16), V(0.0, s * 0.05, 0.26), 0.035, body);
    sphere(V(0.0, s * 0.05, 0.265), 0.035, joint);
    box(V(0.035, s * 0.05, 0.21), V(0.02, 0.05, 0.07), trim);
    box(V(0.04, s * 0.05, 0.10), V(0.02, 0.045, 0.07), trim);
    // Arm in guard: shoulder, upper arm down and forward, forearm up to the chin.
    const V shoulder(0.0, s * 0.098, 0.425);
    const V elbow(0.06, s * 0.11, 0.345);
    const V glove(0.13, s * 0.065, 0.44);
    sphere(shoulder, 0.032, joint);
    box(shoulder + V(0.0, s * 0.01, 0.03), V(0.07, 0.05, 0.02), trim);
    limb(shoulder, elbow, 0.025, body);
    sphere(elbow, 0.027, joint);
    limb(elbow, glove, 0.022, body);
    sphere(glove, 0.035, trim);
    // Head details: eye and ear.
    sphere(V(0.046, s * 0.022, 0.52), 0.012, dark);
    limb(V(0.0, s * 0.05, 0.51), V(0.0, s * 0.062, 0.51), 0.022, trim);
  }
  box(V(0.0, 0.0, 0.285), V(0.08, 0.14, 0.04), joint);       // pelvis
  box(V(0.0, 0.0, 0.37), V(0.10, 0.15, 0.14), body);         // torso
  box(V(0.055, 0.0, 0.39), V(0.02, 0.10, 0.08), trim);       // chest plate
  box(V(-0.06, 0.0, 0.38), V(0.03, 0.11, 0.10), joint);      // back pack
  limb(V(0.0, 0.0, 0.44), V(0.0, 0.0, 0.465), 0.02, joint);  // neck
  sphere(V(0.0, 0.0, 0.51), 0.055, body);                    // head
  limb(V(0.0, 0.0, 0.55), V(0.0, 0.0, 0.567), 0.035, trim);  // head top
  box(V(0.05, 0.0, 0.488), V(0.01, 0.03, 0.008), dark);      // mouth
}

// The reference scene: both robots, the default ring centred between them,
// an overlay line, a labelled hit marker and a scoreboard.
inline Scene MakeTwoRobotScene(double time_s = 1.234) {
  Scene scene;
  scene.time_s = time_s;
  scene.ring.center_W = Eigen::Vector2d(0.5 * kTorsoDistanceM, 0.0);
  Eigen::Isometry3d X_WRed = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WBlue = Eigen::Isometry3d::Identity();
  X_WBlue.translation() = Eigen::Vector3d(kTorsoDistanceM, 0.0, 0.0);
  X_WBlue.linear() =
      Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  AddStickRobot(X_WRed, Color{0.80f, 0.04f, 0.03f, 1.0f}, Color{0.95f, 0.35f, 0.25f, 1.0f},
                &scene.primitives);
  AddStickRobot(X_WBlue, Color{0.03f, 0.10f, 0.80f, 1.0f}, Color{0.30f, 0.55f, 0.95f, 1.0f},
                &scene.primitives);
  scene.overlay_lines = {"red RArm straight -> head", "impulse 0.031 kg·m/s"};
  Marker hit;
  hit.p_W = Eigen::Vector3d(0.5 * kTorsoDistanceM, -0.05, 0.47);
  hit.label = "0.031 kg m/s";
  scene.markers.push_back(hit);
  scene.scoreboard = "R1  red 2 : 1 blue";
  return scene;
}

}  // namespace naobox::render::testing
