// A running fight as a value: snapshot it, run on, restore it, run again.
#include <string>

#include <gtest/gtest.h>

#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

const std::string kDefault = std::string(NAOBOX_SOURCE_DIR) + "/scenarios/default.yaml";

// Steps until the first blow has landed, and one step more: the state
// holds an impact in progress and a strike in flight.
void RunIntoTheFirstBlow(Simulation* sim) {
  while (sim->arena().ledger().hits.empty()) ASSERT_TRUE(sim->Step().ok);
  ASSERT_TRUE(sim->Step().ok);
}

TEST(SnapshotTest, RestoredFightRepeatsItsReportToTheByte) {
  const Scenario scenario = LoadScenario(kDefault);
  Simulation sim(scenario);
  RunIntoTheFirstBlow(&sim);
  const SimulationState snapshot = sim.Snapshot();
  // More snapshots on the way, every 0.25 s: each rebuilds the world.
  while (!sim.done()) {
    if (sim.arena().steps() % 250 == 0) sim.Snapshot();
    ASSERT_TRUE(sim.Step().ok);
  }
  const std::string first = sim.ReportJson();
  const std::uint64_t end_hash = sim.Snapshot().Hash();

  sim.Restore(snapshot);
  EXPECT_EQ(sim.arena().time_s(), snapshot.time_s());
  ASSERT_TRUE(sim.RunToEnd().ok);
  EXPECT_EQ(sim.ReportJson(), first);
  EXPECT_EQ(sim.Snapshot().Hash(), end_hash);
  EXPECT_NE(snapshot.Hash(), end_hash);

  // Taking the snapshots did not change the fight either: the arena solves
  // contacts in an order given by the state alone.
  Simulation untouched(scenario);
  ASSERT_TRUE(untouched.RunToEnd().ok);
  EXPECT_EQ(untouched.ReportJson(), first);
}

TEST(SnapshotTest, ASnapshotBelongsToItsSimulation) {
  const Scenario scenario = LoadScenario(std::string(NAOBOX_SOURCE_DIR) + "/scenarios/stand.yaml");
  Simulation a(scenario), b(scenario);
  EXPECT_THROW(b.Restore(a.Snapshot()), std::invalid_argument);
  EXPECT_THROW(b.Restore(SimulationState()), std::invalid_argument);
}

}  // namespace
}  // namespace naobox::scenarios
