// Runs the first 0.3 s of the bundled default fight from the installed
// data and prints the report: exit 0 only when the run went to its end.
#include <exception>
#include <iostream>
#include <string>

#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

int main() {
  using namespace naobox::scenarios;
  try {
    const std::filesystem::path data = ProjectDir();
    std::cout << "data: " << data.string() << "\n";
    Scenario scenario = LoadScenario(data / "scenarios" / "default.yaml");
    scenario.duration_s = 0.3;  // red's step-and-strike starts at 0.2 s
    Simulation simulation(scenario);
    const naobox::arena::StepStatus status = simulation.RunToEnd();
    const std::string report = simulation.ReportJson(status.error);
    std::cout << report;
    if (!status.ok || !simulation.done() || report.find("\"status\": \"ok\"") == std::string::npos) {
      std::cerr << "short_fight: the run did not finish: " << status.error << "\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "short_fight: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
