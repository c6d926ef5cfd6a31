// The planner on the Table I requests (docs/planner.md): one IK step, a
// collision query, and each of the four punches planned end to end; the
// whole-body leg IK and the step and kick plans of scenarios/step_strike.yaml
// and scenarios/kick.yaml; the ZMP walk of scenarios/footwork.yaml.
#include <benchmark/benchmark.h>

#include "../../planner/ik_step.h"
#include "../planner/test_setup.h"
#include "naobox/planner/collision.h"
#include "naobox/planner/gait.h"
#include "naobox/planner/ik.h"
#include "naobox/planner/punch.h"
#include "naobox/planner/time_optimal.h"
#include "naobox/planner/whole_body.h"

namespace {

using naobox::planner::PathPlanner;
using naobox::planner::Timing;
namespace planner = naobox::planner;
namespace robots = naobox::robots;
using planner::testing::Nao;
using planner::testing::Pose;

// What one planner iteration pays for the IK: FK of the arm's links (the
// rest of the body stands still), the Jacobian, the pseudo-inverse step;
// the same chain and step as Orocos KDL's solvers are timed on
// (docs/planner.md, "Performance").
void IkStep(benchmark::State& state, const planner::IkOptions& options) {
  const Eigen::VectorXd q = Pose("guard");
  const robots::Limb& arm = Nao().limb(robots::LimbId::kRArm);
  robots::Kinematics kin;
  robots::ForwardKinematics(Nao(), planner::testing::RedPose(), q, &kin);
  for (auto _ : state) {
    robots::ForwardKinematicsOfLinks(Nao(), q, arm.links, &kin);
    const planner::IkStepResult r =
        planner::IkStep(Nao(), kin, robots::LimbId::kRArm, q, Eigen::Vector3d(5e-4, 0, 0), options);
    benchmark::DoNotOptimize(r.q.data());
  }
}
void BM_IkStep(benchmark::State& s) { IkStep(s, {}); }
void BM_IkStepDampedLeastSquares(benchmark::State& s) {
  planner::IkOptions options;
  options.method = planner::IkMethod::kDampedLeastSquares;
  IkStep(s, options);
}
// The same with the whole body's FK (what the IK step cost before the
// planner posed the arm alone).
void BM_IkStepWholeBodyFk(benchmark::State& state) {
  const Eigen::VectorXd q = Pose("guard");
  robots::Kinematics kin;
  for (auto _ : state) {
    robots::ForwardKinematics(Nao(), planner::testing::RedPose(), q, &kin);
    const planner::IkStepResult r =
        planner::IkStep(Nao(), kin, robots::LimbId::kRArm, q, Eigen::Vector3d(5e-4, 0, 0));
    benchmark::DoNotOptimize(r.q.data());
  }
}
// The step as the planner's loop takes it (punch.cc): in place on q, no
// copy of the configuration returned.
void BM_IkStepInPlace(benchmark::State& state) {
  const Eigen::VectorXd q0 = Pose("guard");
  Eigen::VectorXd q = q0;
  const robots::Limb& arm = Nao().limb(robots::LimbId::kRArm);
  robots::Kinematics kin;
  robots::ForwardKinematics(Nao(), planner::testing::RedPose(), q, &kin);
  const planner::IkOptions options;
  for (auto _ : state) {
    q = q0;
    robots::ForwardKinematicsOfLinks(Nao(), q, arm.links, &kin);
    planner::internal::IkStepInPlace(Nao(), kin, robots::LimbId::kRArm, Eigen::Vector3d(5e-4, 0, 0), options, &q);
    benchmark::DoNotOptimize(q.data());
  }
}
BENCHMARK(BM_IkStep);
BENCHMARK(BM_IkStepInPlace);
BENCHMARK(BM_IkStepDampedLeastSquares);
BENCHMARK(BM_IkStepWholeBodyFk);

// The arm against the guarding defender: the contact query every planner
// iteration and every feature-waypoint check makes, and the distance query
// (every link pair within 1 m) that gives a plan its residual.
void CollisionQuery(benchmark::State& state, double within_m) {
  const Eigen::VectorXd q = Pose("guard");
  planner::CollisionScene scene(Nao(), Nao().limb(robots::LimbId::kRArm).links, Nao(),
                                planner::testing::BluePose(), q);
  robots::Kinematics kin;
  robots::ForwardKinematics(Nao(), planner::testing::RedPose(), q, &kin);
  for (auto _ : state) {
    scene.SetMoving(kin);
    benchmark::DoNotOptimize(scene.Contacts(within_m).size());
  }
}
void BM_ContactQuery(benchmark::State& s) { CollisionQuery(s, planner::kTouchDistance_m); }
void BM_DistanceQuery(benchmark::State& s) { CollisionQuery(s, 1.0); }
BENCHMARK(BM_ContactQuery);
BENCHMARK(BM_DistanceQuery);

void Plan(benchmark::State& state, PathPlanner path, Timing timing, double adaptive_step_max_m = 0.0) {
  planner::PunchRequest request;
  request.planner = path;
  request.timing = timing;
  request.adaptive_step_max_m = adaptive_step_max_m;
  const planner::OpponentGeometry blue = planner::testing::Blue();
  const Eigen::VectorXd q = Pose("guard");
  size_t raw = 0;
  for (auto _ : state) {
    const planner::PunchPlan plan = planner::PlanPunch(Nao(), planner::testing::RedPose(), q, blue, request);
    raw = plan.raw_waypoints.size();
    benchmark::DoNotOptimize(plan.trajectory.samples.data());
  }
  state.counters["raw_waypoints"] = static_cast<double>(raw);
}
void BM_PlanStraight(benchmark::State& s) { Plan(s, PathPlanner::kStraight, Timing::kNone); }
void BM_PlanStraightBezier(benchmark::State& s) { Plan(s, PathPlanner::kStraight, Timing::kBezier); }
void BM_PlanPotentialField(benchmark::State& s) { Plan(s, PathPlanner::kPotentialField, Timing::kNone); }
void BM_PlanBezierPotentialField(benchmark::State& s) { Plan(s, PathPlanner::kPotentialField, Timing::kBezier); }
BENCHMARK(BM_PlanStraight)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanStraightBezier)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanPotentialField)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanBezierPotentialField)->Unit(benchmark::kMillisecond);
// The report's adaptive IK step (up to 4 mm) on the Bezier rows.
void BM_PlanStraightBezierAdaptive(benchmark::State& s) { Plan(s, PathPlanner::kStraight, Timing::kBezier, 0.004); }
void BM_PlanBezierPotentialFieldAdaptive(benchmark::State& s) {
  Plan(s, PathPlanner::kPotentialField, Timing::kBezier, 0.004);
}
BENCHMARK(BM_PlanStraightBezierAdaptive)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanBezierPotentialFieldAdaptive)->Unit(benchmark::kMillisecond);
// The same path timed time-optimally (its cost less Bezier's is the TOPP-RA).
void BM_PlanToppPotentialField(benchmark::State& s) { Plan(s, PathPlanner::kPotentialField, Timing::kTimeOptimal); }
BENCHMARK(BM_PlanToppPotentialField)->Unit(benchmark::kMillisecond);

// TOPP-RA alone on a 2-segment arm path (100 gridpoints each): the limb's
// inverse dynamics three times per gridpoint, two small linear programmes.
void BM_TimeOptimalTiming(benchmark::State& state) {
  const Eigen::VectorXd q = Pose("guard");
  const robots::Limb& arm = Nao().limb(robots::LimbId::kRArm);
  Eigen::VectorXd a(static_cast<Eigen::Index>(arm.dofs.size()));
  for (size_t k = 0; k < arm.dofs.size(); ++k) a[static_cast<Eigen::Index>(k)] = q[arm.dofs[k]];
  Eigen::VectorXd mid = a, b = a;
  mid[0] -= 0.3;
  b[0] -= 0.5;
  b[3] += 0.6;
  planner::TimeOptimalDef def;
  const Eigen::VectorXd speed = robots::JointSpeedLimits(Nao(), 8.0, true);
  def.speed_limit_rad_s = Eigen::VectorXd::Constant(a.size(), 8.0);
  def.torque_limit_n_m = planner::AvailableTorque(Nao(), robots::LimbId::kRArm, {}, speed);
  for (auto _ : state) {
    const planner::TimeOptimalTiming t =
        planner::TimeOptimalSamples(Nao(), planner::testing::RedPose(), q, robots::LimbId::kRArm, {a, mid, b}, def);
    benchmark::DoNotOptimize(t.samples.data());
  }
}
BENCHMARK(BM_TimeOptimalTiming)->Unit(benchmark::kMicrosecond);

void BM_WholeBodyIkShift(benchmark::State& state) {
  // One leg-IK solve: the CoM 2 cm towards the left sole, both soles planted.
  const Eigen::VectorXd q = Pose("guard");
  const robots::Kinematics kin = robots::ForwardKinematics(Nao(), q);
  planner::WholeBodyGoal goal;
  goal.stance = planner::Side::kLeft;
  goal.X_WStance = kin.X_WL[static_cast<size_t>(Nao().FindLink("l_sole"))];
  goal.X_WSwing = kin.X_WL[static_cast<size_t>(Nao().FindLink("r_sole"))];
  goal.com_xy_W = robots::CenterOfMass(Nao(), kin).head<2>() + Eigen::Vector2d(0.0, 0.02);
  for (auto _ : state) {
    const planner::WholeBodyIkResult r = planner::SolveWholeBody(Nao(), goal, q);
    benchmark::DoNotOptimize(r.q.data());
  }
}
BENCHMARK(BM_WholeBodyIkShift)->Unit(benchmark::kMicrosecond);

void BM_PlanStep(benchmark::State& state) {
  const Eigen::VectorXd q = Pose("guard");
  planner::StepDef def;
  def.stepping = planner::Side::kRight;
  for (auto _ : state) {
    const planner::StepPlan plan = planner::PlanStep(Nao(), Eigen::Isometry3d::Identity(), q, def);
    benchmark::DoNotOptimize(plan.trajectory.samples.data());
    state.counters["ticks"] = static_cast<double>(plan.trajectory.samples.size());
  }
}
BENCHMARK(BM_PlanStep)->Unit(benchmark::kMillisecond);

void BM_PlanKick(benchmark::State& state) {
  const Eigen::VectorXd q = Pose("guard");
  const Eigen::Isometry3d X_WB = planner::testing::RedPose();
  const Eigen::Vector3d face = X_WB * Eigen::Vector3d(0.22, 0.0, 0.0);
  for (auto _ : state) {
    const planner::KickPlan plan = planner::PlanKick(Nao(), X_WB, q, face, planner::KickDef{});
    benchmark::DoNotOptimize(plan.trajectory.samples.data());
    state.counters["ticks"] = static_cast<double>(plan.trajectory.samples.size());
  }
}
BENCHMARK(BM_PlanKick)->Unit(benchmark::kMillisecond);

// scenarios/footwork.yaml's walk in: 31 cm in 8 steps, the ZMP preview
// gains (a Riccati solve) and the legs at every tick.
void BM_PlanGait(benchmark::State& state) {
  const Eigen::VectorXd q = Pose("guard");
  const Eigen::Isometry3d X_WB = planner::testing::RedPose();
  robots::Kinematics kin;
  robots::ForwardKinematics(Nao(), X_WB, q, &kin);
  const auto sole = [&](robots::LimbId leg) { return kin.X_WL[static_cast<size_t>(Nao().limb(leg).tip_link)]; };
  planner::WalkDef walk;
  walk.forward_m = 0.31;
  const std::vector<planner::WalkStep> steps =
      planner::PlanWalk(sole(robots::LimbId::kLLeg), sole(robots::LimbId::kRLeg), Eigen::Vector3d::UnitX(), walk);
  for (auto _ : state) {
    const planner::GaitPlan plan = planner::PlanGait(Nao(), X_WB, q, steps, planner::GaitDef{});
    benchmark::DoNotOptimize(plan.trajectory.samples.data());
    state.counters["ticks"] = static_cast<double>(plan.trajectory.samples.size());
  }
}
BENCHMARK(BM_PlanGait)->Unit(benchmark::kMillisecond);

void BM_PreviewGains(benchmark::State& state) {
  for (auto _ : state) {
    const planner::PreviewGains gains = planner::ComputePreviewGains(0.02, 0.26, 1.6);
    benchmark::DoNotOptimize(gains.Gp.data());
  }
}
BENCHMARK(BM_PreviewGains)->Unit(benchmark::kMicrosecond);

}  // namespace
