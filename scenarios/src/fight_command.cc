// naobox fight: a series of bouts between two styles, one per seed.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "naobox/input/diagnostic.h"
#include "naobox/input/utf8.h"
#include "naobox/referee/report.h"
#include "naobox/scenarios/commands.h"
#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace naobox::scenarios {
namespace {

using Json = nlohmann::ordered_json;

// "A-B", "A" or "A,B,C": seeds in [0, 2^32), at most kMaxSeeds.
constexpr size_t kMaxSeeds = 1000;
bool ParseSeeds(const std::string& text, std::vector<long long>* seeds) {
  const auto number = [](const std::string& t, long long* v) {
    if (t.empty() || t.size() > 10 || t.find_first_not_of("0123456789") != std::string::npos) return false;
    *v = std::stoll(t);
    return *v <= 4294967295LL;
  };
  seeds->clear();
  if (const size_t dash = text.find('-'); dash != std::string::npos) {
    long long a = 0, b = 0;
    if (!number(text.substr(0, dash), &a) || !number(text.substr(dash + 1), &b) || b < a ||
        static_cast<unsigned long long>(b - a) >= kMaxSeeds) {
      return false;
    }
    for (long long s = a; s <= b; ++s) seeds->push_back(s);
    return true;
  }
  std::istringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    long long v = 0;
    if (!number(part, &v)) return false;
    seeds->push_back(v);
  }
  return !seeds->empty() && seeds->size() <= kMaxSeeds;
}

struct Bout {
  long long seed = 0;
  referee::MatchResult result;
  std::string line;
  std::array<double, 2> clean_impulse_n_s = {0.0, 0.0};  // summed over its clean hits
  std::array<int, 2> punches = {0, 0};       // every strike
  std::array<int, 2> step_strikes = {0, 0};  // of those, the step-and-strikes
  double simulated_s = 0.0, wall_s = 0.0;
  std::string error;  // a physics failure
};

}  // namespace

int RunFightCommand(const FightCommandOptions& options, std::ostream& out, std::ostream& err) {
  const std::string prefix = "naobox fight: error: ";
  std::vector<std::string> styles;
  for (const BoxerStyle& s : BoxerStyles()) styles.push_back(s.name);
  for (const auto& [flag, style] : {std::pair{"--red", options.red}, std::pair{"--blue", options.blue}}) {
    if (style.empty()) continue;  // the scenario's
    if (std::find(styles.begin(), styles.end(), style) == styles.end()) {
      err << prefix << flag << ": unknown style '" << input::Printable(style) << "'" << input::DidYouMean(style, styles)
          << " (expected one of " << input::JoinNames(styles) << ")\n";
      return kExitBadInput;
    }
  }
  std::vector<long long> seeds;
  if (!ParseSeeds(options.seeds, &seeds)) {
    err << prefix << "--seeds: '" << input::Printable(options.seeds)
        << "' is not A-B, A or A,B,C with seeds in [0, 2^32) (at most " << kMaxSeeds << ")\n";
    return kExitBadInput;
  }
  if (options.jobs < 1) {
    err << prefix << "-j: must be at least 1\n";
    return kExitBadInput;
  }
  const std::filesystem::path file =
      options.scenario.empty() ? ProjectDir() / "scenarios" / "fight.yaml" : std::filesystem::path(options.scenario);
  // The file must be a fight (the options below would make any file one).
  if (!LoadScenario(file).fight) {
    err << prefix << file.string() << ": has no fight: section (docs/fight.md)\n";
    return kExitBadInput;
  }
  // Every bout's scenario is read (and so checked) before any runs.
  std::vector<Scenario> scenarios;
  for (long long seed : seeds) {
    std::vector<ScenarioOverride> o{{"--seeds", {"seed"}, std::to_string(seed)},
                                    {"(fight series)", {"output", "frames"}, "false"}};
    if (!options.red.empty()) o.push_back({"--red", {"fight", "red"}, options.red});
    if (!options.blue.empty()) o.push_back({"--blue", {"fight", "blue"}, options.blue});
    if (options.rounds > 0) o.push_back({"--rounds", {"fight", "rounds"}, std::to_string(options.rounds)});
    if (options.round_s > 0.0) {
      std::ostringstream v;
      v.precision(17);
      v << options.round_s;
      o.push_back({"--round-s", {"fight", "round_s"}, v.str()});
    }
    scenarios.push_back(LoadScenarioWithOverrides(file, o));
  }

  // Every bout's world is built here, before any runs: what only building
  // it can tell (robots touching at a drawn start, a punch out of reach)
  // is bad input like the rest, reported from this thread.
  std::vector<std::unique_ptr<Simulation>> sims;
  for (const Scenario& sc : scenarios) sims.push_back(std::make_unique<Simulation>(sc));
  std::vector<Bout> bouts(seeds.size());
  std::atomic<size_t> next{0};
  std::mutex print;
  const auto worker = [&] {
    for (size_t i; (i = next++) < bouts.size();) {
      Bout& b = bouts[i];
      b.seed = seeds[i];
      const auto start = std::chrono::steady_clock::now();
      Simulation sim(scenarios[i]);
      const arena::StepStatus status = sim.RunToEnd();
      if (!status.ok) b.error = status.error;
      b.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      b.simulated_s = sim.arena().time_s();
      const referee::Referee match = *sim.Match();
      b.result = match.result();
      for (const referee::Event& e : match.events()) {
        if (e.kind == referee::Event::Kind::kHit && e.call == referee::HitCall::kClean) {
          b.clean_impulse_n_s[static_cast<size_t>(e.robot)] += e.impulse_n_s;
        }
      }
      for (const StrikeRecord& s : sim.strikes()) {
        ++b.punches[static_cast<size_t>(s.robot)];
        if (s.kind == "step_strike") ++b.step_strikes[static_cast<size_t>(s.robot)];
      }
      b.line = referee::ResultLine(b.result);
      if (!options.quiet && !options.json) {
        const std::lock_guard<std::mutex> lock(print);
        char wall[64];
        std::snprintf(wall, sizeof wall, " (%.0f s simulated in %.1f s)", b.simulated_s, b.wall_s);
        out << "naobox fight: seed " << b.seed << ": " << (b.error.empty() ? b.line : "failed: " + b.error) << wall
            << "\n"
            << std::flush;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::min<int>(options.jobs, static_cast<int>(bouts.size())); ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();

  // The summary, per style (robot).
  std::array<std::string, 2> names;
  for (size_t r = 0; r < 2; ++r) {
    const std::optional<BoxerStyle>& boxer = scenarios.front().fight->boxers[r];
    names[r] = boxer ? boxer->name : "scripted";
  }
  struct Tally {
    int wins = 0, ko = 0, tko = 0, decision = 0, clean_hits = 0, punches = 0, step_strikes = 0;
    double clean_impulse = 0.0;
  };
  std::array<Tally, 2> tally;
  int draws = 0, failed = 0;
  double simulated = 0.0, wall = 0.0;
  for (const Bout& b : bouts) {
    if (!b.error.empty()) {  // a failed bout is reported, not scored
      ++failed;
      continue;
    }
    simulated += b.simulated_s;
    wall += b.wall_s;
    if (b.result.winner < 0) ++draws;
    for (size_t r = 0; r < 2; ++r) {
      tally[r].clean_hits += b.result.clean_hits[r];
      tally[r].clean_impulse += b.clean_impulse_n_s[r];
      tally[r].punches += b.punches[r];
      tally[r].step_strikes += b.step_strikes[r];
    }
    if (b.result.winner >= 0) {
      Tally& t = tally[static_cast<size_t>(b.result.winner)];
      ++t.wins;
      if (b.result.method == referee::Method::kKo) ++t.ko;
      if (b.result.method == referee::Method::kTko) ++t.tko;
      if (b.result.method == referee::Method::kDecision) ++t.decision;
    }
  }
  const double n = std::max(1.0, static_cast<double>(bouts.size() - static_cast<size_t>(failed)));
  if (options.json) {
    Json j;
    j["scenario"] = file.string();
    Json per = Json::array();
    for (const Bout& b : bouts) {
      per.push_back({{"seed", b.seed},
                     {"winner", b.result.winner < 0 ? Json(nullptr) : Json(names[static_cast<size_t>(b.result.winner)])},
                     {"method", referee::MethodName(b.result.method)},
                     {"points", {b.result.points[0], b.result.points[1]}},
                     {"clean_hits", {b.result.clean_hits[0], b.result.clean_hits[1]}},
                     {"simulated_s", b.simulated_s},
                     {"error", b.error.empty() ? Json(nullptr) : Json(b.error)}});
    }
    j["bouts"] = per;
    Json summary = Json::array();
    for (size_t r = 0; r < 2; ++r) {
      const Tally& t = tally[r];
      summary.push_back({{"robot", r == 0 ? "red" : "blue"},
                         {"style", names[r]},
                         {"wins", t.wins},
                         {"ko", t.ko},
                         {"tko", t.tko},
                         {"decisions", t.decision},
                         {"punches_per_bout", t.punches / n},
                         {"step_strikes_per_bout", t.step_strikes / n},
                         {"clean_hits_per_bout", t.clean_hits / n},
                         {"mean_clean_impact_n_s", t.clean_hits > 0 ? Json(t.clean_impulse / t.clean_hits) : Json(nullptr)}});
    }
    j["summary"] = summary;
    j["draws"] = draws;
    out << j.dump(2) << "\n";
  } else {
    char row[200];
    out << "naobox fight: " << bouts.size() << " bouts, " << names[0] << " (red) against " << names[1] << " (blue)\n";
    std::snprintf(row, sizeof row, "%-16s %5s %4s %4s %9s %14s %19s %16s %22s\n", "style", "wins", "KO", "TKO",
                  "decision", "punches/bout", "step-strikes/bout", "clean hits/bout", "mean clean impact N s");
    out << row;
    for (size_t r = 0; r < 2; ++r) {
      const Tally& t = tally[r];
      std::snprintf(row, sizeof row, "%-16s %5d %4d %4d %9d %14.1f %19.1f %16.1f %22.3f\n", names[r].c_str(), t.wins,
                    t.ko, t.tko, t.decision, t.punches / n, t.step_strikes / n, t.clean_hits / n,
                    t.clean_hits > 0 ? t.clean_impulse / t.clean_hits : 0.0);
      out << row;
    }
    std::snprintf(row, sizeof row, "draws %d; %.0f s simulated in %.1f s of bout time (%.2fx real time per bout)\n",
                  draws, simulated, wall, wall > 0.0 ? simulated / wall : 0.0);
    out << row;
  }
  if (failed > 0) {
    err << prefix << failed << " bout(s) failed in the physics (their lines say where)\n";
    return kExitRunFailure;
  }
  return kExitOk;
}

}  // namespace naobox::scenarios
