// naobox table: the report's Table I, measured in physics from the bundled
// scenarios in scenarios/table1/ (one documented setup, docs/planner.md).
#include <cstdio>
#include <ostream>

#include <nlohmann/json.hpp>

#include "naobox/input/diagnostic.h"
#include "naobox/robots/robot_model.h"
#include "naobox/scenarios/commands.h"
#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

struct TableRow {
  const char* file;    // in scenarios/table1/
  const char* motion;  // the report's row name
  double report_momentum_kg_m_s;
  int report_waypoints;
};

// The report's Table I, beside which each measured row is printed.
constexpr TableRow kRows[] = {
    {"straight.yaml", "straight", 0.00619446, 136},
    {"straight_bezier.yaml", "straight w/ Bezier", 0.0331979, 2},
    {"potential_field.yaml", "straight w/ PF", 0.000650383, 351},
    {"bezier_potential_field.yaml", "Bezier + PF", 0.0416244, 6},
};

struct Measured {
  StrikeRecord strike;
  double max_speed_ratio = 0.0;  // largest servo-driven joint speed / that joint's limit
};

}  // namespace

int RunTableCommand(const TableCommandOptions& options, std::ostream& out, std::ostream& err) {
  const std::filesystem::path dir = options.dir.empty() ? ProjectDir() / "scenarios" / "table1"
                                                        : std::filesystem::path(options.dir);
  std::vector<Measured> measured;
  for (const TableRow& row : kRows) {
    try {
      const Scenario scenario = LoadScenario(dir / row.file);
      Simulation simulation(scenario);
      if (!options.quiet) err << "naobox table: running " << (dir / row.file).string() << "\n";
      const arena::StepStatus status = simulation.RunToEnd();
      if (!status.ok) {
        err << "naobox table: " << (dir / row.file).string() << ": " << status.error << "\n";
        return kExitRunFailure;
      }
      if (simulation.strikes().empty()) {
        err << (dir / row.file).string() << ": error: the scenario has no punch action\n";
        return kExitBadInput;
      }
      Measured m;
      m.strike = simulation.strikes().front();
      m.strike.action = nullptr;  // points into the scenario, which goes out of scope
      const arena::Arena& a = simulation.arena();
      m.max_speed_ratio = std::max(a.stats(0).max_speed_ratio, a.stats(1).max_speed_ratio);
      measured.push_back(m);
    } catch (const input::InputError& e) {
      err << e.what() << "\n";
      return kExitBadInput;
    }
  }

  if (options.json) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (size_t i = 0; i < measured.size(); ++i) {
      const StrikeRecord& s = measured[i].strike;
      rows.push_back({{"motion", kRows[i].motion},
                      {"scenario", (dir / kRows[i].file).string()},
                      {"waypoints", s.waypoints},
                      {"feature_waypoints", s.feature_waypoints},
                      {"hit", s.hit},
                      {"blocked", s.blocked},
                      {"struck_link", s.contact ? nlohmann::ordered_json(s.struck_link) : nlohmann::ordered_json(nullptr)},
                      {"fist_speed_m_s", s.fist_speed_m_s},
                      {"limb_momentum_kg_m_s", s.limb_momentum_kg_m_s},
                      {"impact_impulse_kg_m_s", s.impact_impulse_W.norm()},
                      {"push_impulse_kg_m_s", s.push_impulse_W.norm()},
                      {"contact_impulse_kg_m_s", s.contact_impulse_n_s},
                      {"max_speed_ratio", measured[i].max_speed_ratio},
                      {"report_momentum_kg_m_s", kRows[i].report_momentum_kg_m_s},
                      {"report_waypoints", kRows[i].report_waypoints}});
    }
    out << rows.dump(2) << "\n";
    return kExitOk;
  }

  char line[256];
  out << "Table I of the report, measured in physics (scenarios/table1/, docs/planner.md)\n\n";
  std::snprintf(line, sizeof line, "%-19s %9s %8s %-12s %7s %9s %8s %8s %6s | %11s %6s\n", "motion",
                "waypoints", "result", "struck", "fist", "limb p", "impact", "push", "w/lim", "report p", "wpts");
  out << line;
  std::snprintf(line, sizeof line, "%-19s %9s %8s %-12s %7s %9s %8s %8s %6s | %11s %6s\n", "", "raw/feat",
                "", "", "m/s", "kg m/s", "N s", "N s", "", "kg m/s", "");
  out << line;
  for (size_t i = 0; i < measured.size(); ++i) {
    const StrikeRecord& s = measured[i].strike;
    const std::string waypoints = std::to_string(s.waypoints) + "/" + std::to_string(s.feature_waypoints);
    const char* result = !s.contact ? "miss" : s.hit ? "hit" : s.blocked ? "blocked" : "other";
    std::snprintf(line, sizeof line, "%-19s %9s %8s %-12s %7.3f %9.5f %8.4f %8.4f %6.3f | %11.6g %6d\n",
                  kRows[i].motion, waypoints.c_str(), result, s.contact ? s.struck_link.c_str() : "-",
                  s.fist_speed_m_s, s.limb_momentum_kg_m_s, s.impact_impulse_W.norm(), s.push_impulse_W.norm(),
                  measured[i].max_speed_ratio, kRows[i].report_momentum_kg_m_s, kRows[i].report_waypoints);
    out << line;
  }
  out << "\nlimb p: sum m v of the arm along the attack direction at first contact (the report's figure);\n"
         "impact: the blow's impulse on the opponent (docs/measurements.md); push: the rest of that contact;\n"
         "w/lim: largest servo-driven joint speed over that joint's own limit.\n";
  return kExitOk;
}

}  // namespace naobox::scenarios
