#include "balance.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "naobox/planner/whole_body.h"
#include "naobox/robots/kinematics.h"
#include "strikes.h"

namespace naobox::scenarios {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Past this tilt the robot is falling or down: no balance to keep.
constexpr double kUprightTilt_rad = 30.0 * kDegToRad;

// The ankle strategy moves the capture point 1 / kAnkleTime_s of its offset
// from the centre per second: the CoM follows a lean within a tick or two
// (the servos hold the pose stiffly), so this is slow against the servos
// and leaves a standing robot's soles at rest; at most kMaxLean_rad.
constexpr double kAnkleTime_s = 1.0;
constexpr double kMaxLean_rad = 6.0 * kDegToRad;
// ... and holds along an axis while the capture point is within this of an
// edge with the CoM heading out: leaning on then only rolls a sole off its
// edge. Sideways it holds earlier, since a robot pushed sideways lifts its
// other sole at once and tips on one edge (measured best).
constexpr double kAnkleHoldForward_m = 0.015;
constexpr double kAnkleHoldSide_m = 0.03;
// The hips and knees take over once the capture point is within
// kSaturationMargin_m of an edge of the polygon: the pendulum's estimate
// runs behind a robot tipping on a sole's edge (measured: a lateral 3 N s
// puts it 1.1 cm inside the edge, and the robot falls), so the hips start
// early. The strategies ramp in over kStrategyRamp_m past that.
constexpr double kSaturationMargin_m = 0.04;
constexpr double kStrategyRamp_m = 0.01;
// The strategies let go over this long once the capture point is back:
// at the servo limit the straightened knee's return throws the robot to
// the other side, and an abrupt end to the hip bend or the crouch rocks it
// over forward or back; held on longer, the hip bend rocks it over
// backwards (measured).
constexpr double kSideRelease_s = 1.0;
constexpr double kForwardBackRelease_s = 0.15;
// At full ramp, measured best (docs/scenarios.md, "balance"): falling
// forward the torso bends forward at the hips; to a side the hip rolls lean
// it towards the fall and the leg on that side straightens at the knee;
// falling back both knees bend (a bend of the hips back made it worse).
constexpr double kHipPitch_rad = 15.0 * kDegToRad;
constexpr double kHipRoll_rad = 12.0 * kDegToRad;
constexpr double kKneeExtension_rad = 30.0 * kDegToRad;
constexpr double kBackCrouch_rad = 20.0 * kDegToRad;

// The balance on the stance sole during a kick: a lean about the stance
// ankle of kKickGain times the capture point's offset from the plan's CoM
// (less the offset at the kick's first tick: the model's standing error)
// over the CoM's height; at most kKickMaxLean_rad. Measured over jittered
// seeds (docs/results.md, "Kick"): 0.3 lands all 24 with the kicker up;
// 0.2 let 2 of 19 fall, 0.5 2 of 12, 0.7 8 of 12; an integral made it
// worse (0.5/s with 0.5: 6 of 12 fell; 0.2/s with 0.3: 2 of 19).
constexpr double kKickGain = 0.3;
constexpr double kKickMaxLean_rad = 10.0 * kDegToRad;
// The same under a step or walk, both legs leaning, forward and sideways.
// Measured (docs/scenarios.md, "balance"): shoves of 1-2 N s at 12 moments
// of a walk, 144 runs: 25 fell open loop, 22 at 0.3 both ways, 14-15 at
// 0.3 and 0.6, 16 at 0.3 and 0.9 (the walk ending 2-5 cm from its place).
constexpr double kStepGainForward = 0.3;
constexpr double kStepGainSide = 0.6;

// The CoM's velocity: sum m v of every link over the mass.
Eigen::Vector3d ComVelocity(const robots::RobotModel& model, const arena::RobotState& s) {
  std::vector<int> links(model.links().size());
  for (size_t i = 0; i < links.size(); ++i) links[i] = static_cast<int>(i);
  return robots::LinearMomentum(model, s.kin, links, s.v_WB, s.w_WB, s.qdot) / model.total_mass_kg();
}

}  // namespace

BalanceMeasure MeasureBalance(const arena::Arena& arena, int r) {
  const robots::RobotModel& model = arena.model(r);
  const arena::RobotState& s = arena.state(r);
  const Eigen::Matrix3d heading = arena.compiled()->start_heading(r);
  BalanceMeasure m;

  // Which soles bear on the floor (the ledger's contacts of the foot links).
  bool* on_floor = m.on_floor;
  const planner::Side sides[2] = {planner::Side::kLeft, planner::Side::kRight};
  int foot_link[2];
  for (int k = 0; k < 2; ++k) {
    const int sole = model.limb(planner::LegOf(sides[k])).tip_link;
    foot_link[k] = model.link(sole).parent_link;  // the sole frame is fixed to the foot
    m.sole_W[k] = s.kin.X_WL[static_cast<size_t>(sole)].translation();
  }
  for (const arena::ContactPoint& c : arena.ledger().floor_contacts) {
    for (const arena::BodyRef* body : {&c.a, &c.b}) {
      if (body->kind != arena::BodyRef::Kind::kRobot || body->index != r) continue;
      for (int k = 0; k < 2; ++k) on_floor[k] = on_floor[k] || body->link == foot_link[k];
    }
  }
  const double tilt = std::acos(std::clamp(s.X_WB.linear()(2, 2), -1.0, 1.0));
  m.upright = tilt < kUprightTilt_rad && (on_floor[0] || on_floor[1]);

  // The support polygon: both soles' footprints, whether down or not (a
  // sole a push lifts comes back down). The margins are to its convex
  // hull; the strategies go by its extent along the heading, the same for
  // soles side by side as in guard.
  std::vector<planner::Side> soles = {planner::Side::kLeft, planner::Side::kRight};
  std::vector<Eigen::Isometry3d> X_WS;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = Eigen::Vector2d::Constant(-1e9);
  for (int k = 0; k < 2; ++k) {
    const int sole = model.limb(planner::LegOf(sides[k])).tip_link;
    X_WS.push_back(s.kin.X_WL[static_cast<size_t>(sole)]);
    const planner::SoleFootprint f = planner::FootprintOf(model, sides[k]);
    for (double x : {f.back_m, f.front_m}) {
      for (double y : {f.right_m, f.left_m}) {
        const Eigen::Vector3d corner = X_WS.back() * Eigen::Vector3d(x, y, 0.0);
        const Eigen::Vector2d h = (heading.transpose() * corner).head<2>();
        lo = lo.cwiseMin(h);
        hi = hi.cwiseMax(h);
      }
    }
  }
  const Eigen::Vector2d centre_h = 0.5 * (lo + hi);
  m.centre_m = centre_h;
  m.back_m = lo.x() - centre_h.x();
  m.front_m = hi.x() - centre_h.x();
  m.right_m = lo.y() - centre_h.y();
  m.left_m = hi.y() - centre_h.y();

  // The CoM and its velocity.
  const Eigen::Vector3d com_W = robots::CenterOfMass(model, s.kin);
  const Eigen::Vector3d v_W = ComVelocity(model, s);
  m.com_height_m = com_W.z() - 0.5 * (m.sole_W[0].z() + m.sole_W[1].z());
  const Eigen::Vector3d com_h = heading.transpose() * com_W;
  m.com_m = com_h.head<2>() - centre_h;
  m.com_velocity_m_s = (heading.transpose() * v_W).head<2>();
  // Linear inverted pendulum: omega = sqrt(g / z).
  const double g = arena.def().physics.gravity_m_s2;
  const double omega = std::sqrt(std::max(g, 1e-3) / std::max(m.com_height_m, 0.05));
  m.capture_point_m = m.com_m + m.com_velocity_m_s / omega;
  const Eigen::Vector2d capture_W =
      (heading * Eigen::Vector3d(m.capture_point_m.x() + centre_h.x(),
                                 m.capture_point_m.y() + centre_h.y(), 0.0))
          .head<2>();
  m.com_margin_m = planner::SupportMargin(model, soles, X_WS, com_W.head<2>());
  m.capture_margin_m = planner::SupportMargin(model, soles, X_WS, capture_W);
  return m;
}

void BalanceController::DropNominal() {
  nominal.reset();
  // The soles may move now: drift counts from where they stand next.
  sole_start_W[0].reset();
  sole_start_W[1].reset();
}

void BalanceController::LegsCommanded() {
  DropNominal();
  followed.reset();
}

void BalanceController::FollowLegs(FollowedLegs motion) {
  followed = std::move(motion);
  in_motion = false;  // a new plan: its own offset at its first tick
}

void BalanceController::GuidedTick(arena::Arena* arena, int r, const LegGuide& guide) {
  const robots::RobotModel& model = arena->model(r);
  const arena::RobotState& s = arena->state(r);
  const Eigen::Matrix3d heading = arena->compiled()->start_heading(r);
  const double tick_s = arena->def().servo.tick_s;
  const bool kick = guide.stance.has_value();
  if (!in_motion) {
    in_motion = true;
    motion_error0.reset();
    lean_forward_now_rad = lean_left_now_rad = 0.0;
  }
  const double tilt = std::acos(std::clamp(s.X_WB.linear()(2, 2), -1.0, 1.0));
  if (tilt >= kUprightTilt_rad) return;  // falling: the last goals stand
  long long& motion_ticks = kick ? kick_ticks : step_ticks;
  ++motion_ticks;

  // The legs it corrects, and the soles the CoM's height is taken over: a
  // kick's stance leg, or both.
  std::vector<robots::LimbId> legs;
  if (kick) {
    legs = {planner::LegOf(*guide.stance)};
  } else {
    legs = {robots::LimbId::kLLeg, robots::LimbId::kRLeg};
  }
  double sole_z = 0.0;
  for (robots::LimbId leg : legs) {
    sole_z += s.kin.X_WL[static_cast<size_t>(model.limb(leg).tip_link)].translation().z();
  }
  sole_z /= static_cast<double>(legs.size());

  // The measured CoM and its velocity, and the plan's at this tick.
  const Eigen::Vector3d com_W = robots::CenterOfMass(model, s.kin);
  const Eigen::Vector3d v_W = ComVelocity(model, s);
  const std::vector<Eigen::Vector3d>& plan_com = *guide.com_W;
  // Under a step or walk the plan's sample a tick before this one: the
  // servos reach a goal about a tick after it is commanded (the CoM ran
  // 1.9 mm, 17 ms, behind a quasi-static step's plan), and against the
  // plan's own tick the lag read as an offset at every change of speed.
  const size_t i = kick || guide.plan_sample == 0 ? guide.plan_sample : guide.plan_sample - 1;
  const size_t next = std::min(i + 1, plan_com.size() - 1);
  const size_t prev = i > 0 ? i - 1 : 0;
  const Eigen::Vector3d plan_v_W =
      (plan_com[next] - plan_com[prev]) / (std::max<double>(static_cast<double>(next - prev), 1.0) * tick_s);
  const double h = std::max(com_W.z() - sole_z, 0.05);
  const double omega = std::sqrt(std::max(arena->def().physics.gravity_m_s2, 1e-3) / h);
  // The capture point's offset from the plan's, in the start heading.
  const Eigen::Vector3d error_W = (com_W - plan_com[i]) + (v_W - plan_v_W) / omega;
  const Eigen::Vector2d e_raw = (heading.transpose() * error_W).head<2>();
  if (motion_ticks == 1 || !motion_error0) motion_error0 = e_raw;
  const Eigen::Vector2d e = e_raw - *motion_error0;
  double& max_error = kick ? kick_max_capture_error_m : step_max_capture_error_m;
  max_error = std::max(max_error, e.norm());

  // A lean of a about the ankle moves the CoM by about h a: lean against
  // the offset, a fraction kKickGain of the lean that would take it out.
  const double gain_forward = kick ? kKickGain : kStepGainForward;
  const double gain_left = kick ? kKickGain : kStepGainSide;
  double lean_forward = std::clamp(-gain_forward * e.x() / h, -kKickMaxLean_rad, kKickMaxLean_rad);
  double lean_left = std::clamp(-gain_left * e.y() / h, -kKickMaxLean_rad, kKickMaxLean_rad);
  if (guide.plan_sample >= guide.hold_from && guide.plan_sample < guide.hold_to) {
    lean_forward = lean_forward_now_rad;
    lean_left = lean_left_now_rad;
  }
  lean_forward_now_rad = lean_forward;
  lean_left_now_rad = lean_left;
  double& max_lean = kick ? kick_max_lean_rad : step_max_lean_rad;
  max_lean = std::max({max_lean, std::abs(lean_forward), std::abs(lean_left)});

  // Each leg: HipYawPitch, HipRoll, HipPitch, KneePitch, AnklePitch,
  // AnkleRoll (docs/joints.md). The plan's goals at this tick, corrected.
  const robots::JointTrajectory& tr = *guide.trajectory;
  auto planned = [&](int d) {
    const auto column = std::find(tr.dofs.begin(), tr.dofs.end(), d) - tr.dofs.begin();
    return tr.samples[guide.sample][column];
  };
  std::vector<int> dofs;
  Eigen::VectorXd goal(static_cast<Eigen::Index>(4 * legs.size()));
  for (robots::LimbId limb : legs) {
    const std::vector<int>& leg = model.limb(limb).dofs;
    const Eigen::Index k = static_cast<Eigen::Index>(dofs.size());
    dofs.insert(dofs.end(), {leg[1], leg[2], leg[4], leg[5]});
    goal[k + 0] = planned(leg[1]) - lean_left;     // hip roll
    goal[k + 1] = planned(leg[2]) + lean_forward;  // hip pitch
    goal[k + 2] = planned(leg[4]) - lean_forward;  // ankle pitch
    goal[k + 3] = planned(leg[5]) + lean_left;     // ankle roll
  }
  arena->CommandJoints(r, dofs, goal);
}

void BalanceController::Tick(arena::Arena* arena, int r, const std::optional<LegGuide>& kick) {
  if (kick) {
    if (followed) in_motion = false;  // a kick straight after a step: its own first offset
    LegsCommanded();  // the standing balance takes over from where the kick ends
    GuidedTick(arena, r, *kick);
    return;
  }
  const robots::RobotModel& model = arena->model(r);
  const arena::Servo& servo = arena->servo(r);
  const double t = arena->time_s();
  if (followed) {
    // A step or walk followed: its sample at this tick, until its last.
    const robots::JointTrajectory& legs = followed->legs;
    const double k = std::round((t - legs.t_start_s) / legs.tick_s);
    if (k >= 0 && k < static_cast<double>(legs.samples.size()) &&
        static_cast<size_t>(k) < followed->com_W.size()) {
      DropNominal();
      LegGuide g;
      g.trajectory = &legs;
      g.sample = static_cast<size_t>(k);
      g.plan_sample = g.sample;
      g.com_W = &followed->com_W;
      g.hold_from = followed->hold_from;
      g.hold_to = followed->hold_to;
      GuidedTick(arena, r, g);
      return;
    }
    if (k >= 0) followed.reset();  // done: standing from here
  }
  in_motion = false;
  const std::vector<int> dofs = LegDofs(model);
  for (int d : dofs) {
    if (servo.DofOnTrajectory(d, t)) {
      LegsCommanded();
      return;
    }
  }
  const BalanceMeasure m = MeasureBalance(*arena, r);
  if (!m.upright) return;  // falling or down: the last goals stand
  if (!nominal) {
    nominal = servo.goal();
    lean_forward_rad = lean_left_rad = 0.0;
    strategy_front = strategy_back = strategy_left = strategy_right = 0.0;
  }
  ++ticks;
  min_com_margin_m = std::min(min_com_margin_m, m.com_margin_m);
  min_capture_margin_m = std::min(min_capture_margin_m, m.capture_margin_m);
  final_com_margin_m = m.com_margin_m;
  for (int k = 0; k < 2; ++k) {
    if (!sole_start_W[k]) sole_start_W[k] = m.sole_W[k];
    max_sole_drift_m =
        std::max(max_sole_drift_m, (m.sole_W[k] - *sole_start_W[k]).head<2>().norm());
  }

  // Past the ankles' reach: how far (0 to 1 over kStrategyRamp_m) the
  // capture point is into the saturation band of each edge.
  auto past = [](double distance_to_edge) {
    return std::clamp((kSaturationMargin_m - distance_to_edge) / kStrategyRamp_m, 0.0, 1.0);
  };
  const double tick_s = arena->def().servo.tick_s;
  const double release_x = tick_s / kForwardBackRelease_s, release_y = tick_s / kSideRelease_s;
  strategy_front = std::max(past(m.front_m - m.capture_point_m.x()), strategy_front - release_x);
  strategy_back = std::max(past(m.capture_point_m.x() - m.back_m), strategy_back - release_x);
  strategy_left = std::max(past(m.left_m - m.capture_point_m.y()), strategy_left - release_y);
  strategy_right = std::max(past(m.capture_point_m.y() - m.right_m), strategy_right - release_y);
  const double u_front = strategy_front, u_back = strategy_back, u_left = strategy_left,
               u_right = strategy_right;
  if (u_front + u_back + u_left + u_right > 0.0) ++strategy_ticks;
  // Ankle strategy: lean so that the capture point comes over the centre
  // (a lean of a about the ankles moves the CoM by h a), held along an
  // axis while the CoM heads into an edge it is close to; once it stops,
  // the lean brings it back.
  const Eigen::Vector2d& v = m.com_velocity_m_s;
  const Eigen::Vector2d& cp = m.capture_point_m;
  const bool hold_forward = (m.front_m - cp.x() < kAnkleHoldForward_m && v.x() > 0.0) ||
                            (cp.x() - m.back_m < kAnkleHoldForward_m && v.x() < 0.0);
  const bool hold_left = (m.left_m - cp.y() < kAnkleHoldSide_m && v.y() > 0.0) ||
                         (cp.y() - m.right_m < kAnkleHoldSide_m && v.y() < 0.0);
  const double rate = tick_s / kAnkleTime_s / std::max(m.com_height_m, 0.05);
  if (!hold_forward) {
    lean_forward_rad =
        std::clamp(lean_forward_rad - rate * m.capture_point_m.x(), -kMaxLean_rad, kMaxLean_rad);
  }
  if (!hold_left) {
    lean_left_rad =
        std::clamp(lean_left_rad - rate * m.capture_point_m.y(), -kMaxLean_rad, kMaxLean_rad);
  }

  Eigen::VectorXd goal = *nominal;
  const robots::LimbId legs[2] = {robots::LimbId::kLLeg, robots::LimbId::kRLeg};
  for (int k = 0; k < 2; ++k) {
    const std::vector<int>& leg = model.limb(legs[k]).dofs;
    // The leg's dofs in the URDF's order: HipYawPitch, HipRoll, HipPitch,
    // KneePitch, AnklePitch, AnkleRoll (docs/joints.md).
    const int hip_roll = leg[1], hip_pitch = leg[2], knee = leg[3], ankle_pitch = leg[4],
              ankle_roll = leg[5];
    // Leaning forward about the ankle is toes up; the hip turns the torso
    // back upright. Leaning left is the ankle roll's positive sense.
    goal[ankle_pitch] -= lean_forward_rad;
    goal[hip_pitch] += lean_forward_rad;
    goal[ankle_roll] += lean_left_rad;
    goal[hip_roll] -= lean_left_rad;
    // Hip strategy: positive hip pitch bends the torso forward, positive
    // hip roll (both legs swing left under it) leans it left.
    goal[hip_pitch] += kHipPitch_rad * u_front;
    goal[hip_roll] += kHipRoll_rad * (u_left - u_right);
    // The leg on the side it tips to straightens, both bend falling back;
    // hip and ankle share the knee's change so the sole stays parallel to
    // the torso.
    const double extend =
        kKneeExtension_rad * (k == 0 ? u_left : u_right) - kBackCrouch_rad * u_back;
    goal[knee] -= extend;
    goal[hip_pitch] += 0.5 * extend;
    goal[ankle_pitch] += 0.5 * extend;
  }
  Eigen::VectorXd selected(static_cast<Eigen::Index>(dofs.size()));
  for (size_t i = 0; i < dofs.size(); ++i) selected[static_cast<Eigen::Index>(i)] = goal[dofs[i]];
  arena->CommandJoints(r, dofs, selected);
}

}  // namespace naobox::scenarios
