// Load once: a scenario's URDF is parsed once, and both robots run on one
// robots::RobotModel and one compiled robot in the arena's Model, whether the
// reader loaded the model or the Simulation did (a hand-made Scenario).
#include <gtest/gtest.h>

#include "naobox/arena/arena.h"
#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

void ExpectOneModel(const Simulation& simulation) {
  const arena::Arena& arena = simulation.arena();
  EXPECT_EQ(&arena.model(0), &arena.model(1));
  EXPECT_TRUE(arena.compiled()->SharesRobotBodies());
}

TEST(SharedModelTest, BothRobotsOfAScenarioShareOneModel) {
  const Scenario scenario = LoadScenario(ProjectDir() / "scenarios" / "stand.yaml");
  ASSERT_NE(scenario.robots[0].model, nullptr);
  EXPECT_EQ(scenario.robots[0].model, scenario.robots[1].model);
  const Simulation simulation(scenario);
  EXPECT_EQ(&simulation.arena().model(0), scenario.robots[0].model.get())
      << "the reader's model, not a second parse";
  ExpectOneModel(simulation);
}

TEST(SharedModelTest, AHandMadeScenarioLoadsItsModelOnceToo) {
  Scenario scenario = LoadScenario(ProjectDir() / "scenarios" / "kick.yaml");
  for (RobotSpec& robot : scenario.robots) robot.model = nullptr;  // the Simulation loads it
  ExpectOneModel(Simulation(scenario));
}

}  // namespace
}  // namespace naobox::scenarios
