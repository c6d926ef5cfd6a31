// Fight mode's speed (issue 13: a bout at least 3x faster than real time
// without frames): scenarios/fight.yaml shortened to one 20 s round, both
// boxers deciding, no frames. real_time_factor = simulated s per s of CPU
// time (Google Benchmark's rate counters divide by it: on a shared machine
// it is steadier than the wall clock, and the same on an idle one);
// BM_BoutIdle is the same bout with both boxers' aggression 0, no blocks
// and no step-and-strikes (physics, perception and plain steps only), so
// the difference is what the decisions cost.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace {

using naobox::scenarios::LoadScenarioWithOverrides;
using naobox::scenarios::Scenario;
using naobox::scenarios::ScenarioOverride;
using naobox::scenarios::Simulation;

Scenario Bout(bool idle) {
  std::vector<ScenarioOverride> o{{"rounds", {"fight", "rounds"}, "1"},
                                  {"round_s", {"fight", "round_s"}, "20"},
                                  {"frames", {"output", "frames"}, "false"}};
  if (idle) {
    o.push_back({"red", {"fight", "red"}, "{style: swarmer, aggression: 0, step_strike_share: 0}"});
    o.push_back({"blue", {"fight", "blue"}, "{style: counterpuncher, aggression: 0, blocks: false}"});
  }
  return LoadScenarioWithOverrides(std::string(NAOBOX_SOURCE_DIR) + "/scenarios/fight.yaml", o);
}

void RunBout(benchmark::State& state, bool idle) {
  const Scenario scenario = Bout(idle);
  double simulated = 0.0;
  for (auto _ : state) {
    Simulation sim(scenario);
    if (!sim.RunToEnd().ok) state.SkipWithError("physics failure");
    simulated += sim.arena().time_s();
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

void BM_Bout(benchmark::State& state) { RunBout(state, false); }
void BM_BoutIdle(benchmark::State& state) { RunBout(state, true); }

BENCHMARK(BM_Bout)->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK(BM_BoutIdle)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
