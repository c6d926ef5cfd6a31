// Runs a scenario headless and writes its outputs: report.json,
// timeseries.csv and frames/frame_000001.png ... (docs/report.md).
#pragma once

#include <atomic>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "naobox/scenarios/scenario.h"

namespace naobox::scenarios {

struct RunOptions {
  std::filesystem::path out_dir;  // empty: out/<scenario name> in the working directory
  // Command-line overrides of the scenario's output section.
  std::optional<bool> frames;
  std::optional<int> fps;
  std::optional<int> width, height;
  std::optional<std::string> camera;
  bool progress = false;  // a progress line on `log` (the CLI sets it when stderr is a terminal)
  bool quiet = false;     // nothing on `log` but errors
  bool video = false;     // fight.mp4 from the frames with ffmpeg, when installed
  bool profile = false;   // wall-clock split of physics, rendering and encoding on `log`
  bool force = false;     // write into a folder that holds files naobox did not write
  bool replay = true;     // replay.html: the fight in a browser (docs/replay.md); --no-replay
  bool plots = true;      // plots/ and contact_sheet.png (matplotlib); --no-plots
  // Non-zero (a signal number, set by a signal handler) stops the run at the
  // next step: it ends as a failed run.
  const std::atomic<int>* stop_signal = nullptr;
};

struct RunResult {
  int exit_code = 0;  // 0 ok, 1 run failure (physics blow-up, I/O during the run), 2 bad input
  std::string error;  // one line, ready to print (located for bad scenario input)
  std::filesystem::path out_dir;
  int frames = 0;
};

// Validates the options against the scenario (bad input: exit 2, nothing
// written), claims the output folder (OutputFolder: refused, busy, short of
// space or unwritable is exit 2 before any simulation), runs, and moves the
// outputs into place. report.json comes last; a failed run's report says
// status "failed" beside timeseries.csv.partial and frames.partial/.
RunResult RunScenario(const Scenario& scenario, const RunOptions& options, std::ostream& log);

}  // namespace naobox::scenarios
