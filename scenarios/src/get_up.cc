#include "get_up.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "naobox/robots/kinematics.h"
#include "naobox/robots/poses.h"
#include "moves.h"
#include "strikes.h"

namespace naobox::scenarios {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A keyframe as written: joint goals in degrees. A name without its side
// ("HipPitch") sets both sides, the right mirrored (rolls and yaws change
// sign); a full name ("LHipPitch") one joint. Joints not named keep the
// last keyframe's goal.
struct Key {
  double min_s;
  double hold_s;
  bool on_feet;
  std::vector<std::pair<std::string_view, double>> deg;
};

bool Mirrored(std::string_view joint) {
  return joint.find("Roll") != std::string_view::npos || joint.find("Yaw") != std::string_view::npos;
}

void Set(const robots::RobotModel& model, std::string_view joint, double deg, Eigen::VectorXd* q) {
  const auto set_one = [&](const std::string& name, double value) {
    const int d = model.FindDof(name);
    if (d >= 0) (*q)[d] = value * kDeg;
  };
  if (joint.starts_with("Head") || joint.starts_with('L') || joint.starts_with('R')) {
    set_one(std::string(joint), deg);
    return;
  }
  // Appended rather than "L" + name: GCC 12 warns falsely (-Wrestrict) on that.
  std::string left = "L", right = "R";
  left += joint;
  right += joint;
  set_one(left, deg);
  set_one(right, Mirrored(joint) ? -deg : deg);
}

// The guard pose (robots/poses.cc), every joint: where both get-ups end.
const Key kGuard{1.0, 0.3, true, {}};

// From the back: rolled over onto the front, then the get-up from the front
// (TickGetUp). Cyberbotics' wrestling GetUpBack motion for the Nao
// (github.com/cyberbotics/wrestling, controllers/motions) sits up on the
// hands; here the shoulders (1.33 N m) cannot push the torso up and the hip
// flexors lift the lighter legs instead. So it rolls: both feet planted and
// a bridge (the hips lift the pelvis), the right arm pressing the floor
// behind; then the left leg kicked up straight and the right pushing off,
// the right arm swung overhead and the hip yaw-pitch turned in, onto the
// left side; held there, the legs and arms reach forward and it tips over
// onto its front, where it lies in guard as after a fall forwards. The
// keyframes were found by a search in this physics (the cross-entropy
// method on the torso's final facing, from scenarios/knockdown_back.yaml's
// landing), one stage at a time: onto the side, past it, face down.
const std::vector<Key> kBackKeys = {
    {0.61, 0.25, false, {{"LHipPitch", -51.5}, {"RHipPitch", -54.2}, {"LKneePitch", 121},
                        {"RKneePitch", 115.3}, {"LAnklePitch", 27.8}, {"RAnklePitch", 39.1},
                        {"HipYawPitch", 0.3}, {"LShoulderPitch", -90}, {"RShoulderPitch", 112.7},
                        {"LShoulderRoll", -1.4}, {"RShoulderRoll", -76}, {"LElbowRoll", -9.2},
                        {"RElbowRoll", 2}, {"LElbowYaw", 7}, {"RElbowYaw", 6.4}, {"HeadYaw", -6.6},
                        {"HipRoll", 0}, {"AnkleRoll", 0}, {"WristYaw", 0}, {"HeadPitch", 0}}},
    {0.61, 0.39, false, {{"LHipPitch", -19.7}, {"RHipPitch", -23.7}, {"LKneePitch", 113.6},
                        {"RKneePitch", 111.5}, {"LAnklePitch", 48.6}, {"RAnklePitch", 47.6},
                        {"LHipRoll", 14}, {"RHipRoll", -4.2}, {"HipYawPitch", -1.4},
                        {"LShoulderPitch", -95.5}, {"RShoulderPitch", 119}, {"LShoulderRoll", -18},
                        {"RShoulderRoll", -76}, {"LElbowRoll", -3.7}, {"RElbowRoll", 7.7},
                        {"LElbowYaw", 21.5}, {"RElbowYaw", 9.5}, {"HeadYaw", 11.6}}},
    {0.35, 0.41, false, {{"LHipPitch", -88}, {"RHipPitch", 27}, {"LKneePitch", 3.8}, {"RKneePitch", 90.2},
                        {"LAnklePitch", -54.3}, {"RAnklePitch", 7.1}, {"LHipRoll", -6.4},
                        {"RHipRoll", -12.6}, {"HipYawPitch", -24.8}, {"LShoulderPitch", 17.3},
                        {"RShoulderPitch", -71.9}, {"LShoulderRoll", -5.3}, {"RShoulderRoll", -23.8},
                        {"LElbowRoll", -53.1}, {"RElbowRoll", 51.1}, {"LElbowYaw", 63}, {"RElbowYaw", -62.1},
                        {"HeadYaw", -15.1}}},
    {0.14, 0.4, false, {{"LHipPitch", -88}, {"RHipPitch", 17.9}, {"LKneePitch", -3.2}, {"RKneePitch", 121},
                        {"LAnklePitch", -24.9}, {"RAnklePitch", 46.3}, {"LHipRoll", -12.8}, {"RHipRoll", 0},
                        {"HipYawPitch", -39.4}, {"LShoulderPitch", 11.9}, {"RShoulderPitch", -65.3},
                        {"LShoulderRoll", -14.9}, {"RShoulderRoll", -20.5}, {"LElbowRoll", -36.6},
                        {"RElbowRoll", 63.3}, {"LElbowYaw", 66.4}, {"RElbowYaw", -64}, {"HeadYaw", 3.3}}},
    {1.08, 0.46, false, {{"LHipPitch", -75}, {"RHipPitch", 27}, {"LKneePitch", -4.9}, {"RKneePitch", 90.4},
                        {"LAnklePitch", -64.7}, {"RAnklePitch", 39.6}, {"LHipRoll", -4.1},
                        {"RHipRoll", 14.3}, {"HipYawPitch", 6.1}, {"LShoulderPitch", -35.7},
                        {"RShoulderPitch", -65}, {"LShoulderRoll", -18}, {"RShoulderRoll", -59.5},
                        {"LElbowRoll", -47.7}, {"RElbowRoll", 88}, {"LElbowYaw", 56.3},
                        {"RElbowYaw", -103.4}, {"HeadYaw", -39.8}}},
    {0.57, 0.35, false, {{"LHipPitch", -61.8}, {"RHipPitch", -3.6}, {"LKneePitch", -5}, {"RKneePitch", 43.3},
                        {"LAnklePitch", -31.1}, {"RAnklePitch", 40.5}, {"LHipRoll", -21}, {"RHipRoll", 3.2},
                        {"HipYawPitch", -0.2}, {"LShoulderPitch", -52.2}, {"RShoulderPitch", -45.6},
                        {"LShoulderRoll", -7.6}, {"RShoulderRoll", -42.1}, {"LElbowRoll", -69.5},
                        {"RElbowRoll", 88}, {"LElbowYaw", 47.4}, {"RElbowYaw", -84.4}, {"HeadYaw", -41.4}}},
    {0.43, 0.49, false, {{"LHipPitch", -21.2}, {"RHipPitch", -46.5}, {"LKneePitch", 45.8},
                        {"RKneePitch", 38.4}, {"LAnklePitch", -57.8}, {"RAnklePitch", 52},
                        {"LHipRoll", -13.8}, {"RHipRoll", -23.1}, {"HipYawPitch", 10.2},
                        {"LShoulderPitch", -60.3}, {"RShoulderPitch", -46.7}, {"LShoulderRoll", -18},
                        {"RShoulderRoll", -40.4}, {"LElbowRoll", -56.5}, {"RElbowRoll", 83.5},
                        {"LElbowYaw", 37.8}, {"RElbowYaw", -103.6}, {"HeadYaw", 10.1}}},
    {0.36, 0.19, false, {{"LHipPitch", -63.7}, {"RHipPitch", -28.3}, {"LKneePitch", -5},
                        {"RKneePitch", 50.2}, {"LAnklePitch", -32.4}, {"RAnklePitch", 8.5},
                        {"LHipRoll", -21}, {"RHipRoll", -9.5}, {"HipYawPitch", 17.2},
                        {"LShoulderPitch", -60.7}, {"RShoulderPitch", -70.2}, {"LShoulderRoll", -18},
                        {"RShoulderRoll", -36.2}, {"LElbowRoll", -74.7}, {"RElbowRoll", 49.7},
                        {"LElbowYaw", 37}, {"RElbowYaw", -103.2}, {"HeadYaw", -35.4}}},
    {0.8, 0.3, false, {{"HipPitch", -20}, {"KneePitch", 40}, {"AnklePitch", -20}, {"HipRoll", 0},
                        {"HipYawPitch", 0}, {"AnkleRoll", 0}, {"ShoulderPitch", -20.6}, {"ShoulderRoll", 0},
                        {"LElbowYaw", -54.4}, {"RElbowYaw", 54.4}, {"LElbowRoll", -85.9},
                        {"RElbowRoll", 85.9}, {"WristYaw", 0}, {"HeadYaw", 0}, {"HeadPitch", 0}}},
};

// From the front. After Webots' StandUpFromFront motion for the Nao
// (github.com/cyberbotics/webots, projects/robots/softbank/nao/motions,
// Apache-2.0), its first 25 of 38 keyframes, 0.1 s apart there (here as
// long as the speed limits need): knees folded and arms out to the sides,
// the arms swept overhead and brought in, then pushed down as the hips fold,
// and the legs spread wide on the hip yaw-pitch onto hands and feet. Its
// rise throws the arms back, too fast for the 10 deg / 20 ms servo; here the
// crouch sits back on the feet instead (ankles extended: the shins push the
// hips back over the soles), the legs close, and it stands up through a
// half crouch, balanced on the soles (on_feet).
const std::vector<Key> kFrontKeys = {
    {0.1, 0.0, false, {{"RShoulderPitch", 89.7}, {"RShoulderRoll", -19.1}, {"RElbowYaw", 0}, {"RElbowRoll", 0}, {"LShoulderPitch", 86.4}, {"LShoulderRoll", 24.8}, {"LElbowYaw", -4.8}, {"LElbowRoll", -0.9}, {"RHipRoll", 0}, {"RHipPitch", 0}, {"RKneePitch", 0}, {"RAnklePitch", 0}, {"RAnkleRoll", 0}, {"LHipYawPitch", 0}, {"LHipRoll", 0}, {"LHipPitch", 0}, {"LKneePitch", 0}, {"LAnklePitch", 1.4}, {"LAnkleRoll", 0}, {"LWristYaw", 0}, {"RWristYaw", 0}, {"HeadPitch", 0}, {"HeadYaw", 0}}},
    {0.1, 0.0, false, {{"RShoulderRoll", -30.6}, {"LShoulderRoll", 36.2}, {"RKneePitch", 28.6}, {"RAnklePitch", -28.6}, {"LKneePitch", 28.6}, {"LAnklePitch", -27.2}, {"LAnkleRoll", -0.8}}},
    {0.1, 0.0, false, {{"RShoulderRoll", -47.7}, {"LShoulderRoll", 53.4}, {"RKneePitch", 57.3}, {"RAnklePitch", -57.3}, {"LKneePitch", 57.3}, {"LAnklePitch", -61.6}, {"LAnkleRoll", 0}}},
    {0.1, 0.0, false, {{"RShoulderRoll", -59.2}, {"LShoulderRoll", 64.9}, {"RKneePitch", 85.9}, {"RAnklePitch", -68}, {"LKneePitch", 85.9}, {"LAnklePitch", -68.1}}},
    {0.1, 0.0, false, {{"RShoulderRoll", -76}, {"RKneePitch", 114.6}, {"LKneePitch", 114.6}}},
    {0.1, 0.0, false, {{"RKneePitch", 121}, {"LKneePitch", 121}}},
    {0.1, 0.0, false, {{"RShoulderPitch", 49.6}, {"LShoulderPitch", 57.8}}},
    {0.1, 0.0, false, {{"RShoulderPitch", 9.5}, {"LShoulderPitch", 17.6}}},
    {0.1, 0.0, false, {{"RShoulderPitch", -30.6}, {"LShoulderPitch", -22.5}}},
    {0.1, 0.0, false, {{"RShoulderPitch", -105.1}, {"LShoulderPitch", -108.4}}},
    {0.1, 0.0, false, {{"RShoulderRoll", -64.9}, {"LShoulderRoll", 70.6}}},
    {0.1, 0.0, false, {{"RShoulderRoll", -36.3}, {"LShoulderRoll", 42}}},
    {0.1, 0.0, false, {{"RShoulderRoll", -7.6}, {"LShoulderRoll", 13.3}}},
    {0.1, 0.0, false, {{"RShoulderPitch", -87.9}, {"LShoulderPitch", -91.2}, {"RHipPitch", -17.2}, {"LHipPitch", -17.2}}},
    {0.1, 0.0, false, {{"RShoulderPitch", -70.7}, {"LShoulderPitch", -74}, {"RHipPitch", -34.4}, {"LHipPitch", -34.4}}},
    {0.1, 0.0, false, {{"RShoulderPitch", -53.5}, {"LShoulderPitch", -56.8}, {"RHipPitch", -51.6}, {"LHipPitch", -51.6}}},
    {0.1, 0.0, false, {{"RShoulderPitch", -36.4}, {"LShoulderPitch", -39.7}, {"RHipPitch", -68.8}, {"LHipPitch", -68.8}}},
    {0.1, 0.0, false, {{"RShoulderPitch", -19.2}, {"LShoulderPitch", -22.5}, {"RHipPitch", -91.7}, {"LHipPitch", -91.7}}},
    {0.1, 0.0, false, {{"RShoulderPitch", -2}, {"LShoulderPitch", -5.3}}},
    {0.1, 0.0, false, {{"RKneePitch", 118.5}, {"RAnkleRoll", 5.7}, {"LHipYawPitch", -17.2}, {"LKneePitch", 118.5}, {"LAnkleRoll", -5.7}}},
    {0.1, 0.0, false, {{"RHipRoll", 11.5}, {"RKneePitch", 105.3}, {"RAnkleRoll", 17.2}, {"LHipYawPitch", -34.4}, {"LHipRoll", -11.5}, {"LKneePitch", 107.1}, {"LAnkleRoll", -17.2}}},
    {0.1, 0.0, false, {{"RHipRoll", 22.9}, {"RAnkleRoll", 8.6}, {"LHipRoll", -21.7}, {"LAnkleRoll", -8.6}}},
    {0.1, 0.0, false, {{"RKneePitch", 76.7}, {"RAnklePitch", -51.4}, {"RAnkleRoll", 14.3}, {"LKneePitch", 78.4}, {"LAnklePitch", -51.4}, {"LAnkleRoll", -14.3}}},
    {0.1, 0.0, false, {{"RAnklePitch", -28.4}, {"RAnkleRoll", 20.1}, {"LHipYawPitch", -51.6}, {"LAnklePitch", -34.2}, {"LAnkleRoll", -20.1}}},
    {0.1, 0.0, false, {{"RAnklePitch", -11.2}, {"LHipYawPitch", -63}, {"LAnklePitch", -11.2}}},
    {1.5, 0.5, true, {{"HipYawPitch", -63}, {"HipRoll", -10}, {"HipPitch", -88}, {"KneePitch", 120}, {"AnklePitch", -10},
                      {"AnkleRoll", 0}, {"ShoulderPitch", 0}, {"ShoulderRoll", 10}, {"ElbowRoll", -3}, {"ElbowYaw", 0}}},
    {1.5, 0.5, true, {{"HipYawPitch", 0}, {"HipRoll", 0}, {"HipPitch", -60}, {"AnklePitch", -30}}},
    {1.0, 0.3, true, {{"HipPitch", -40}, {"KneePitch", 80}, {"AnklePitch", -30}, {"ShoulderPitch", 20}}},
};

// Held kLimitMargin_rad inside each joint's limits: a goal on a limit
// presses the joint against Bullet's limit constraint, which the servo
// then fights.
constexpr double kLimitMargin_rad = 0.3 * kDeg;
Eigen::VectorXd InsideLimits(const robots::RobotModel& model, Eigen::VectorXd q) {
  for (int d = 0; d < model.num_dofs(); ++d) {
    const robots::Joint& j = model.dof_joint(d);
    q[d] = std::clamp(q[d], j.lower_rad + kLimitMargin_rad, j.upper_rad - kLimitMargin_rad);
  }
  return q;
}

std::vector<GetUpKeyframe> Build(const robots::RobotModel& model, const std::vector<Key>& keys) {
  std::vector<GetUpKeyframe> out;
  Eigen::VectorXd q;
  robots::NamedPose(model, "guard", &q);
  for (const Key& k : keys) {
    for (const auto& [joint, deg] : k.deg) Set(model, joint, deg, &q);
    robots::ApplyMimic(model, &q);
    out.push_back({k.min_s, k.hold_s, InsideLimits(model, q), k.on_feet});
  }
  Eigen::VectorXd guard;
  robots::NamedPose(model, "guard", &guard);
  out.push_back({kGuard.min_s, kGuard.hold_s, guard, kGuard.on_feet});
  return out;
}

double TorsoTilt(const Eigen::Isometry3d& X_WB) { return std::acos(std::clamp(X_WB.linear()(2, 2), -1.0, 1.0)); }

// Robot r's floor contacts this step: on its feet (each sole and the links
// merged with it through fixed joints, one rigid body in the physics, as
// the referee's), and elsewhere.
struct FloorTouch {
  int feet = 0, others = 0;
};
FloorTouch FloorContacts(const arena::Arena& arena, int r) {
  const robots::RobotModel& model = arena.model(r);
  std::vector<int> feet;
  for (robots::LimbId leg : {robots::LimbId::kLLeg, robots::LimbId::kRLeg}) {
    for (int l = model.limb(leg).tip_link; l >= 0;) {
      feet.push_back(l);
      const robots::Link& link = model.link(l);
      if (link.parent_joint < 0 || model.joint(link.parent_joint).type != robots::JointType::kFixed) break;
      l = link.parent_link;
    }
  }
  FloorTouch touch;
  for (const arena::ContactPoint& c : arena.ledger().floor_contacts) {
    const arena::BodyRef& side = c.a.kind == arena::BodyRef::Kind::kFloor ? c.b : c.a;
    if (side.kind != arena::BodyRef::Kind::kRobot || side.index != r) continue;
    ++(std::find(feet.begin(), feet.end(), side.link) == feet.end() ? touch.others : touch.feet);
  }
  return touch;
}

}  // namespace

const char* GetUpSideName(GetUpSide side) { return side == GetUpSide::kFront ? "front" : "back"; }

GetUpSide LyingOn(const Eigen::Isometry3d& X_WB) {
  return X_WB.linear()(2, 0) < 0.0 ? GetUpSide::kFront : GetUpSide::kBack;
}

std::vector<GetUpKeyframe> GetUpKeyframes(const robots::RobotModel& model, GetUpSide side) {
  return Build(model, side == GetUpSide::kFront ? kFrontKeys : kBackKeys);
}

robots::JointTrajectory GetUpTrajectory(const robots::RobotModel& model, const std::vector<GetUpKeyframe>& keys,
                                        const Eigen::VectorXd& q_from, double tick_s,
                                        const Eigen::VectorXd& limit_rad_s, std::vector<bool>* on_feet) {
  std::vector<Eigen::VectorXd> samples;
  if (on_feet) on_feet->clear();
  Eigen::VectorXd from = robots::ClampToLimits(model, q_from);
  for (const GetUpKeyframe& key : keys) {
    // As many ticks as the slowest joint needs at kGetUpSpeedShare of its
    // limit, and at least the keyframe's own time.
    long long n = std::max(1LL, static_cast<long long>(std::ceil(key.min_s / tick_s - 1e-9)));
    for (int d = 0; d < model.num_dofs(); ++d) {
      const double step = kGetUpSpeedShare * limit_rad_s[d] * tick_s;
      n = std::max(n, static_cast<long long>(std::ceil(std::abs(key.q[d] - from[d]) / step - 1e-9)));
    }
    for (long long i = 1; i <= n; ++i) {
      samples.push_back(from + (key.q - from) * (static_cast<double>(i) / static_cast<double>(n)));
    }
    const long long hold = std::llround(key.hold_s / tick_s);
    for (long long i = 0; i < hold; ++i) samples.push_back(key.q);
    if (on_feet) on_feet->insert(on_feet->end(), static_cast<size_t>(n + hold), key.on_feet);
    from = key.q;
  }
  return robots::FullTrajectory(std::move(samples), tick_s);
}

bool Standing(const arena::Arena& arena, int r) {
  const arena::RobotState& s = arena.state(r);
  if (TorsoTilt(s.X_WB) > kStandTilt_rad) return false;
  if (s.X_WB.translation().z() < kStandHeightShare * arena.stats(r).start_torso_height_m) return false;
  for (planner::Side side : {planner::Side::kLeft, planner::Side::kRight}) {
    const Eigen::Isometry3d& sole = SolePose(arena, r, side);
    if (sole.translation().z() > kSoleHeight_m || TorsoTilt(sole) > kSoleTilt_rad) return false;
  }
  return FloorContacts(arena, r).others == 0;
}

bool DownAndStill(const arena::Arena& arena, int r) {
  const arena::RobotState& s = arena.state(r);
  return TorsoTilt(s.X_WB) > kDownTilt_rad && s.v_WB.norm() < kStill_m_s && s.w_WB.norm() < kStill_rad_s;
}

GetUpRecord StartGetUp(arena::Arena* arena, int r, std::optional<GetUpSide> side, const std::string& trigger,
                       int action_index) {
  GetUpRecord record;
  record.robot = r;
  record.trigger = trigger;
  record.action_index = action_index;
  record.at_s = arena->time_s();
  const arena::RobotState& s = arena->state(r);
  record.side = side ? *side : LyingOn(s.X_WB);
  record.side_from = side ? "given" : "measured";
  if (TorsoTilt(s.X_WB) <= kDownTilt_rad) {
    record.status = "not_down";
    record.note = "the torso is within 45 deg of vertical: nothing to get up from";
    record.judged_at_s = record.at_s;
    record.final_tilt_deg = TorsoTilt(s.X_WB) / kDeg;
    record.final_torso_height_m = s.X_WB.translation().z();
    return record;
  }
  const robots::RobotModel& model = arena->model(r);
  const double tick = arena->def().servo.tick_s;
  const Eigen::VectorXd& limit = arena->servo(r).limit_rad_s();
  record.motion = GetUpTrajectory(model, GetUpKeyframes(model, record.side), s.q, tick, limit, &record.on_feet);
  record.motion.t_start_s = NextTick(arena->time_s(), tick);
  record.motion_s = record.motion.duration_s();
  record.motion_end_s = record.motion.end_s();
  record.judged_at_s = record.motion_end_s + kGetUpSettle_s;
  // The goals move on from where the servo's are (what its setpoints move from).
  record.last_goal = arena->servo(r).goal();
  // Nothing else drives the joints meanwhile: the get-up's goals from its first tick.
  arena->CommandPose(r, record.last_goal);
  return record;
}

void TickGetUp(arena::Arena* arena, GetUpRecord* g) {
  if (g->status != "running") return;
  const double t = arena->time_s();
  if (g->side == GetUpSide::kBack && g->rolled_at_s < 0.0 && t + 1e-9 >= g->motion.end_s() &&
      LyingOn(arena->state(g->robot).X_WB) == GetUpSide::kFront && DownAndStill(*arena, g->robot)) {
    // Rolled onto the front and lying still: the get-up from the front, from here.
    const int r = g->robot;
    const robots::RobotModel& model = arena->model(r);
    const double tick = arena->def().servo.tick_s;
    g->rolled_at_s = t;
    char note[96];
    std::snprintf(note, sizeof note, "rolled onto the front: the get-up from the front from %.2f s", t);
    g->note = note;
    g->motion = GetUpTrajectory(model, GetUpKeyframes(model, GetUpSide::kFront), arena->state(r).q, tick,
                                arena->servo(r).limit_rad_s(), &g->on_feet);
    g->motion.t_start_s = NextTick(t, tick);
    g->motion_end_s = g->motion.end_s();
    g->motion_s = g->motion_end_s - g->at_s;
    g->judged_at_s = g->motion_end_s + kGetUpSettle_s;
  }
  const robots::JointTrajectory& m = g->motion;
  if (t + 1e-9 < m.t_start_s || m.samples.empty()) return;
  const size_t k = std::min(static_cast<size_t>(std::llround((t - m.t_start_s) / m.tick_s)), m.samples.size() - 1);
  Eigen::VectorXd goal = m.samples[k];
  const int r = g->robot;
  const robots::RobotModel& model = arena->model(r);
  if (g->on_feet[k]) {
    // The balance, while only the soles touch the floor (a hand still
    // down: the correction is held). The centre of mass's lead on the
    // midpoint of the sole frames (under the ankles) along the robot's
    // heading, less kComLead_m: the ankles
    // extend by kAnkleGain (PI) to push it back, bend to bring it forward.
    // Gains measured (docs/scenarios.md, "get_up"): 4 rad/m and 2 rad/(m s).
    // A centre of mass held over the ankles (lead 0) leaves the hip
    // yaw-pitch spread under the weight and the torso 20-25 deg forward, and
    // stands; 1 cm behind them the spread gives way at once near the top
    // and throws the robot over backwards.
    constexpr double kComLead_m = 0.0, kAnkleGain = 4.0, kAnkleIntegralGain = 2.0, kMaxAnkle_rad = 20.0 * kDeg;
    const arena::RobotState& s = arena->state(r);
    const FloorTouch touch = FloorContacts(*arena, r);
    if (touch.feet > 0 && touch.others == 0) {
      const Eigen::Vector3d com = robots::CenterOfMass(model, s.kin);
      const Eigen::Vector3d mid = SoleMidpoint(*arena, r);
      Eigen::Vector3d forward = arena->compiled()->start_heading(r).col(0);
      // The heading now: the torso's forward axis on the floor (it may have turned).
      Eigen::Vector3d x = s.X_WB.linear().col(0);
      x.z() = 0.0;
      if (x.norm() > 1e-3) forward = x.normalized();
      const double lead = (com - mid).dot(forward) - kComLead_m;
      g->com_integral_m_s = std::clamp(g->com_integral_m_s + lead * m.tick_s, -0.05, 0.05);
      g->ankle_correction_rad =
          std::clamp(kAnkleGain * lead + kAnkleIntegralGain * g->com_integral_m_s, -kMaxAnkle_rad, kMaxAnkle_rad);
      ++g->balance_ticks;
    }
    for (const char* ankle : {"LAnklePitch", "RAnklePitch"}) {
      const int d = model.FindDof(ankle);
      if (d >= 0) goal[d] += g->ankle_correction_rad;
    }
  }
  goal = robots::ClampToLimits(model, goal);
  // Each goal within its joint's limit of the last: what the servo then
  // follows exactly (its setpoints move no faster).
  const Eigen::VectorXd& limit = arena->servo(r).limit_rad_s();
  for (int d = 0; d < goal.size(); ++d) {
    const double step = limit[d] * m.tick_s;
    const double change = std::clamp(goal[d] - g->last_goal[d], -step, step);
    g->max_commanded_step_ratio = std::max(g->max_commanded_step_ratio, std::abs(change) / step);
    goal[d] = g->last_goal[d] + change;
  }
  robots::ApplyMimic(model, &goal);
  arena->CommandPose(r, goal);
  g->last_goal = goal;
}

void UpdateGetUp(const arena::Arena& arena, GetUpRecord* g) {
  if (g->status != "running") return;
  const int r = g->robot;
  const arena::RobotState& s = arena.state(r);
  const double t = arena.time_s();
  const Eigen::VectorXd& limit = arena.servo(r).limit_rad_s();
  for (int d = 0; d < s.qdot.size(); ++d) {
    const double ratio = std::abs(s.qdot[d]) / limit[d];
    if (ratio > g->max_joint_speed_ratio) {
      g->max_joint_speed_ratio = ratio;
      g->max_joint_speed_ratio_joint = arena.model(r).dof_name(d);
    }
  }
  const Eigen::VectorXd setpoint = arena.servo(r).Setpoint(t);
  if (g->last_setpoint.size() == setpoint.size() && t > g->last_setpoint_s) {
    for (int d = 0; d < setpoint.size(); ++d) {
      const double ratio = std::abs(setpoint[d] - g->last_setpoint[d]) / (t - g->last_setpoint_s) / limit[d];
      if (ratio > g->max_setpoint_speed_ratio) {
        g->max_setpoint_speed_ratio = ratio;
        g->max_setpoint_speed_ratio_joint = arena.model(r).dof_name(d);
      }
    }
  }
  g->last_setpoint = setpoint;
  g->last_setpoint_s = t;
  if (Standing(arena, r)) {
    if (!g->up_at_s) g->up_at_s = t;
  } else {
    g->up_at_s.reset();
  }
  if (t + 1e-9 < g->judged_at_s) return;
  g->final_tilt_deg = TorsoTilt(s.X_WB) / kDeg;
  g->final_torso_height_m = s.X_WB.translation().z();
  g->sole_W[0] = SolePose(arena, r, planner::Side::kLeft).translation();
  g->sole_W[1] = SolePose(arena, r, planner::Side::kRight).translation();
  // Up: standing without a break for the last kGetUpHold_s at least.
  g->status = g->up_at_s && t - *g->up_at_s >= kGetUpHold_s - 1e-9 ? "up" : "failed";
  if (g->status == "failed") g->up_at_s.reset();
}

}  // namespace naobox::scenarios
