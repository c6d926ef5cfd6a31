// Steps per second of the two-robot world: standing apart, and in a clinch
// (arms resting on each other). Real-time factor = steps/s x step_s.
#include <benchmark/benchmark.h>

#include "naobox/arena/arena.h"
#include "naobox/robots/poses.h"

namespace {

using naobox::arena::Arena;
using naobox::arena::ArenaDef;
using naobox::robots::RobotModel;

const RobotModel& Nao() {
  static const RobotModel model =
      RobotModel::LoadFile(std::string(NAOBOX_SOURCE_DIR) + "/robots/nao/nao.urdf");
  return model;
}

ArenaDef Def(double distance) {
  ArenaDef def;
  def.distance_m = distance;
  Eigen::VectorXd guard;
  naobox::robots::NamedPose(Nao(), "guard", &guard);
  def.boxers[0] = {&Nao(), "red", guard};
  def.boxers[1] = {&Nao(), "blue", guard};
  return def;
}

void StepLoop(benchmark::State& state, Arena& arena) {
  for (auto _ : state) {
    if (!arena.Step().ok) state.SkipWithError("physics blow-up");
  }
  const double steps = static_cast<double>(state.iterations());
  state.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] =
      benchmark::Counter(steps * arena.def().physics.step_s, benchmark::Counter::kIsRate);
}

void BM_StandingApart(benchmark::State& state) {
  Arena arena(Def(0.32));
  for (int i = 0; i < 200; ++i) arena.Step();  // settle the feet first
  StepLoop(state, arena);
}
BENCHMARK(BM_StandingApart)->Unit(benchmark::kMicrosecond);

void BM_Clinch(benchmark::State& state) {
  // Both reach forward onto each other's guard and stay pressed together. At
  // full torque the light Naos push each other over; at 30% of the URDF
  // effort they lean on each other and stand. At 0.27 m the hands only bump
  // now and then; at 0.26 m (the closest the arena allows) they settle into
  // 9 steady contact points within 0.8 s.
  ArenaDef def = Def(0.26);
  def.servo.effort_scale = 0.3;
  Arena arena(def);
  for (int r = 0; r < 2; ++r) {
    Eigen::VectorXd goal = arena.state(r).q;
    for (const char* side : {"L", "R"}) {
      const double sign = side[0] == 'L' ? -1.0 : 1.0;
      goal[Nao().FindDof(std::string(side) + "ShoulderPitch")] = -0.2;
      goal[Nao().FindDof(std::string(side) + "ElbowYaw")] = 0.0;
      goal[Nao().FindDof(std::string(side) + "ElbowRoll")] = 1.4 * sign;
    }
    arena.CommandPose(r, goal);
  }
  for (int i = 0; i < 1000; ++i) arena.Step();
  if (arena.ledger().robot_contacts.empty()) state.SkipWithError("no clinch: the robots do not touch");
  StepLoop(state, arena);
  state.counters["contacts"] = static_cast<double>(arena.ledger().robot_contacts.size());
}
BENCHMARK(BM_Clinch)->Unit(benchmark::kMicrosecond);

}  // namespace
