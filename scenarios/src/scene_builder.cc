#include "scene_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "naobox/robots/kinematics.h"

namespace naobox::scenarios {
namespace {

// How far a fist is ahead of its place in the robot's start pose, in its
// torso's frame (m), says whether it is striking: in guard the fists sway by
// under 5 mm, the bundled strikes reach 2-10 cm further. The strike camera
// turns to a fist from the first of these reaches to the second, smoothly.
constexpr double kStrikeReachStartM = 0.01;
constexpr double kStrikeReachFullM = 0.03;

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

// Grows box by the world bounding box of a link's visual shapes.
void AddLinkVisuals(const robots::RobotModel& model, const robots::Kinematics& kin, int link,
                    Eigen::AlignedBox3d* box) {
  for (const robots::Shape& shape : model.link(link).visuals) {
    const Eigen::Isometry3d X_WS = kin.X_WL[static_cast<size_t>(link)] * shape.X_LS;
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    switch (shape.type) {
      case robots::ShapeType::kBox:
        half = 0.5 * shape.box_size_m.cwiseAbs();
        break;
      case robots::ShapeType::kSphere:
        half = Eigen::Vector3d::Constant(std::abs(shape.radius_m));
        break;
      case robots::ShapeType::kCylinder:
        half = Eigen::Vector3d(std::abs(shape.radius_m), std::abs(shape.radius_m), 0.5 * std::abs(shape.length_m));
        break;
    }
    const Eigen::Vector3d half_W = X_WS.linear().cwiseAbs() * half;
    box->extend(X_WS.translation() - half_W);
    box->extend(X_WS.translation() + half_W);
  }
  if (model.link(link).visuals.empty()) box->extend(kin.X_WL[static_cast<size_t>(link)].translation());
}

// The link that carries `link` rigidly (up its fixed joints): r_fist is on r_hand.
int BodyOf(const robots::RobotModel& model, int link) {
  while (link >= 0 && model.link(link).parent_joint >= 0 &&
         model.joint(model.link(link).parent_joint).type == robots::JointType::kFixed) {
    link = model.link(link).parent_link;
  }
  return link;
}

// A limb tip's body with every link fixed to it (the hand and its fist).
void AddBodyVisuals(const robots::RobotModel& model, const robots::Kinematics& kin, int body,
                    Eigen::AlignedBox3d* box) {
  for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
    if (BodyOf(model, l) == body) AddLinkVisuals(model, kin, l, box);
  }
}

int RootLink(const robots::RobotModel& model) {
  for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
    if (model.link(l).parent_link < 0) return l;
  }
  return 0;
}

bool IsLeft(robots::LimbId limb) { return limb == robots::LimbId::kLArm || limb == robots::LimbId::kLLeg; }

// Who strikes with what, for the strike camera.
struct Striker {
  int robot = 0;
  robots::LimbId limb = robots::LimbId::kRArm;
  double reach_m = 0.0;  // a fist in flight: how far ahead of its start-pose place
};

// The fist in flight: the one furthest ahead of its place in the start pose
// (in its torso's frame, so that a step or a lean does not count), when that
// is more than kStrikeReachStartM. Ties go to red, then the left arm.
std::optional<Striker> FistInFlight(const arena::Arena& arena) {
  std::optional<Striker> best;
  double best_reach = kStrikeReachStartM;
  for (int r = 0; r < 2; ++r) {
    const robots::RobotModel& model = arena.model(r);
    const arena::RobotState& s = arena.state(r);
    const Eigen::VectorXd& q0 = arena.def().boxers[static_cast<size_t>(r)].q0;
    if (q0.size() != model.num_dofs()) continue;
    const robots::Kinematics start = robots::ForwardKinematics(model, q0);
    const int root = RootLink(model);
    const Eigen::Isometry3d B0_inverse = start.X_WL[static_cast<size_t>(root)].inverse();
    const Eigen::Isometry3d B_inverse = s.kin.X_WL[static_cast<size_t>(root)].inverse();
    for (const robots::LimbId limb : {robots::LimbId::kLArm, robots::LimbId::kRArm}) {
      const int tip = model.limb(limb).tip_link;
      if (tip < 0) continue;
      const double now = (B_inverse * s.kin.X_WL[static_cast<size_t>(tip)].translation()).x();
      const double then = (B0_inverse * start.X_WL[static_cast<size_t>(tip)].translation()).x();
      if (now - then > best_reach) {
        best_reach = now - then;
        best = Striker{r, limb, best_reach};
      }
    }
  }
  return best;
}

// The last blow landed (final impact over the markers' threshold) with a
// fist or a sole on the other robot: an elbow in a clinch is no blow.
std::optional<Striker> LastBlow(const arena::Arena& arena) {
  std::optional<Striker> last;
  double last_t = -1.0;
  for (const arena::Hit& hit : arena.ledger().hits) {
    using Kind = arena::BodyRef::Kind;
    if (hit.striker.kind != Kind::kRobot || hit.struck.kind != Kind::kRobot ||
        hit.striker.index == hit.struck.index || hit.striker.index < 0 || hit.striker.index > 1) {
      continue;
    }
    if (!hit.impact_final || hit.impact_impulse_n_s() < kMarkerMinImpulse_n_s) continue;
    robots::LimbId limb;
    if (!robots::ParseLimbName(hit.striker_motion.limb, &limb) || limb == robots::LimbId::kHead) continue;
    const robots::RobotModel& model = arena.model(hit.striker.index);
    const int tip = model.limb(limb).tip_link;
    if (tip < 0 || BodyOf(model, tip) != hit.striker.link) continue;
    if (hit.t_start_s >= last_t) {
      last_t = hit.t_start_s;
      last = Striker{hit.striker.index, limb, 0.0};
    }
  }
  return last;
}

// What the strike camera frames for one striker: its limb's tip (the hand or
// foot with what is fixed to it) and the opponent's head and torso, from the
// limb's side of the line between the torsos. Without a striker: both upper
// bodies and all four fists, from red's right.
render::Focus Framing(const arena::Arena& arena, const std::optional<Striker>& striker) {
  Eigen::AlignedBox3d box;
  const auto add_upper_body = [&](int r) {
    const robots::RobotModel& model = arena.model(r);
    const robots::Kinematics& kin = arena.state(r).kin;
    AddLinkVisuals(model, kin, RootLink(model), &box);
    const int head = model.limb(robots::LimbId::kHead).tip_link;
    if (head >= 0) AddLinkVisuals(model, kin, head, &box);
  };
  const auto add_limb_tip = [&](int r, robots::LimbId id) {
    const robots::RobotModel& model = arena.model(r);
    const int tip = model.limb(id).tip_link;
    if (tip >= 0) AddBodyVisuals(model, arena.state(r).kin, BodyOf(model, tip), &box);
  };
  const int attacker = striker ? striker->robot : 0;
  const robots::LimbId limb = striker ? striker->limb : robots::LimbId::kRArm;
  if (striker) {
    add_upper_body(1 - attacker);
    add_limb_tip(attacker, limb);
  } else {
    for (int r = 0; r < 2; ++r) {
      add_upper_body(r);
      add_limb_tip(r, robots::LimbId::kLArm);
      add_limb_tip(r, robots::LimbId::kRArm);
    }
  }
  const Eigen::Isometry3d& X_WA = arena.state(attacker).X_WB;
  Eigen::Vector3d axis = arena.state(1 - attacker).X_WB.translation() - X_WA.translation();
  axis.z() = 0.0;
  if (!(axis.norm() > 1e-6)) axis = Eigen::Vector3d(X_WA.linear()(0, 0), X_WA.linear()(1, 0), 0.0);
  if (!(axis.norm() > 1e-6)) axis = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d left_W = Eigen::Vector3d::UnitZ().cross(axis.normalized());
  render::Focus focus;
  focus.min_W = box.min();
  focus.max_W = box.max();
  focus.side_W = IsLeft(limb) ? left_W : Eigen::Vector3d(-left_W);
  return focus;
}

// The strike camera's focus: the last blow's framing (both upper bodies
// before any), turning to the fist in flight as it reaches out (a smoothstep
// of its reach between kStrikeReachStartM and kStrikeReachFullM), so that
// the camera glides into each strike instead of cutting.
render::Focus StrikeFocus(const arena::Arena& arena) {
  const render::Focus settled = Framing(arena, LastBlow(arena));
  const std::optional<Striker> in_flight = FistInFlight(arena);
  if (!in_flight) return settled;
  const render::Focus strike = Framing(arena, in_flight);
  const double u = std::clamp((in_flight->reach_m - kStrikeReachStartM) / (kStrikeReachFullM - kStrikeReachStartM), 0.0, 1.0);
  const double w = u * u * (3.0 - 2.0 * u);
  render::Focus focus;
  focus.min_W = (1.0 - w) * settled.min_W + w * strike.min_W;
  focus.max_W = (1.0 - w) * settled.max_W + w * strike.max_W;
  const Eigen::Vector3d side_W = (1.0 - w) * settled.side_W + w * strike.side_W;
  // Opposite sides (a left after a right): swing over halfway, not through zero.
  focus.side_W = side_W.norm() > 0.2 ? Eigen::Vector3d(side_W.normalized()) : (w < 0.5 ? settled.side_W : strike.side_W);
  return focus;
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
  // Each blow's own impact impulse, once final (the push after it
  // measured, a few milliseconds after the contact), not a running sum of
  // its contact: a label never changes while it is shown.
  for (const arena::Hit& hit : arena.ledger().hits) {
    if (scene.time_s - hit.t_start_s > kMarkerPersistence_s || !hit.impact_final ||
        hit.impact_impulse_n_s() < kMarkerMinImpulse_n_s) {
      continue;
    }
    render::Marker marker;
    marker.p_W = hit.p_first_W;
    char label[64];
    std::snprintf(label, sizeof label, "%.3f N s", hit.impact_impulse_n_s());
    marker.label = label;
    scene.markers.push_back(marker);
  }
  scene.focus = StrikeFocus(arena);
  if (!title.empty()) scene.overlay_lines.push_back(title);
  return scene;
}

}  // namespace naobox::scenarios
