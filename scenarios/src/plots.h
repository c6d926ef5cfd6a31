// Plots of a finished run: plots/strike_NN.png, plots/fight.png and
// contact_sheet.png, drawn by python/naobox/plot.py with matplotlib
// (docs/plots.md). The script is run by a python3 that has matplotlib; without
// one the plots are skipped, not failed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace naobox::scenarios {

struct PlotOutcome {
  enum class Status { kOk, kSkipped, kFailed } status;
  std::string message;  // one line: what was written, why nothing was, or why it failed
};

// Runs plot.py on the run folder `run_dir` (its report.json, timeseries.csv
// and frames/) and writes into_dir/plots/ and into_dir/contact_sheet.png.
// The script is ProjectDir()/python/naobox/plot.py; the interpreter the first
// of $NAOBOX_PYTHON, /usr/bin/python3 and python3 on PATH that runs it with
// numpy and matplotlib (one process for the usual case: the script itself
// tells a missing matplotlib, status 3). No such python3: kSkipped, "plots
// skipped: no python3 with matplotlib (apt-get install python3-matplotlib)".
// The script failing (a malformed run folder, a write error): kFailed with its
// message. kOk's message names the files relative to into_dir ("plots: wrote
// plots/ (strike_01.png, fight.png) and contact_sheet.png"), so that into_dir
// may be a run's staging folder, published after.
// `fps`: the run's frame rate (else plot.py infers it from report.json's
// frame count and duration).
PlotOutcome MakePlots(const std::filesystem::path& run_dir, const std::filesystem::path& into_dir,
                      std::optional<int> fps = std::nullopt);

}  // namespace naobox::scenarios
