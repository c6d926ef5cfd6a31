// MakePlots: python/naobox/plot.py run on a finished run (docs/plots.md), and
// the `naobox plot RUN_DIR` command.
#include "plots.h"

#include "child_process.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

#include "naobox/input/utf8.h"
#include "naobox/scenarios/commands.h"
#include "naobox/scenarios/output_folder.h"
#include "naobox/scenarios/scenario.h"


namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;

// plot.py's exit statuses (its docstring): 1 a write failed, 2 bad input, 3 no numpy/matplotlib.
constexpr int kScriptBadInput = 2;
constexpr int kScriptNoMatplotlib = 3;
constexpr const char* kNoPython = "plots skipped: no python3 with matplotlib (apt-get install python3-matplotlib)";

std::string Shown(const fs::path& p) { return input::Printable(p.string(), std::string::npos); }

// The interpreters to try, in order, each once: $NAOBOX_PYTHON (a path or a
// name looked up on PATH), /usr/bin/python3 (Debian's, where apt installs
// matplotlib), python3 on PATH.
std::vector<std::string> Interpreters() {
  std::vector<std::string> found;
  if (const char* env = std::getenv("NAOBOX_PYTHON"); env != nullptr && *env != '\0') found.emplace_back(env);
  if (::access("/usr/bin/python3", X_OK) == 0) found.emplace_back("/usr/bin/python3");
  if (const auto on_path = FindOnPath("python3")) found.push_back(on_path->string());
  std::vector<std::string> unique, seen;
  for (const std::string& program : found) {
    std::error_code ec;
    const fs::path real = program.find('/') == std::string::npos ? fs::path(program)
                                                                  : fs::weakly_canonical(program, ec);
    const std::string key = ec ? program : real.string();
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
    seen.push_back(key);
    unique.push_back(program);
  }
  return unique;
}

// The script's output: "wrote PATH" lines, "plot.py: error: ..." and
// "plot.py: ..." notes, anything else (a traceback).
struct ScriptOutput {
  std::vector<std::string> wrote, errors, notes;
  std::string last_other;
};

ScriptOutput ParseOutput(const std::string& text) {
  ScriptOutput out;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    if (line.starts_with("wrote ")) {
      out.wrote.push_back(line.substr(6));
    } else if (line.starts_with("plot.py: error: ")) {
      out.errors.push_back(line.substr(16));
    } else if (line.starts_with("plot.py: ")) {
      out.notes.push_back(line.substr(9));
    } else {
      out.last_other = line;
    }
  }
  return out;
}

std::string Join(const std::vector<std::string>& parts, const std::string& separator) {
  std::string joined;
  for (size_t i = 0; i < parts.size(); ++i) joined += (i ? separator : "") + parts[i];
  return joined;
}

// "plots: wrote plots/ (strike_01.png, strike_02.png, fight.png) and
// contact_sheet.png", the names under `shown_dir` (empty: as they are in into_dir).
std::string WroteMessage(const ScriptOutput& script, const fs::path& into_dir, const fs::path& shown_dir) {
  std::vector<std::string> strikes, in_plots, elsewhere;
  for (const std::string& file : script.wrote) {
    const fs::path relative = fs::path(file).lexically_relative(into_dir);
    const bool inside = !relative.empty() && *relative.begin() != "..";
    if (inside && relative.parent_path() == "plots") {
      const std::string name = relative.filename().string();
      (name.starts_with("strike_") ? strikes : in_plots).push_back(name);
    } else {
      elsewhere.push_back(Shown(inside ? shown_dir / relative : fs::path(file)));
    }
  }
  if (strikes.size() > 3) strikes = {strikes.front() + " to " + strikes.back()};
  strikes.insert(strikes.end(), in_plots.begin(), in_plots.end());
  std::vector<std::string> parts;
  if (!strikes.empty()) parts.push_back(Shown(shown_dir / "plots") + "/ (" + Join(strikes, ", ") + ")");
  parts.insert(parts.end(), elsewhere.begin(), elsewhere.end());
  std::string message = parts.empty() ? "plots: wrote nothing" : "plots: wrote " + Join(parts, " and ");
  for (const std::string& note : script.notes) message += "; " + input::Printable(note, std::string::npos);
  return message;
}

// MakePlots, with plot.py's exit status (-1 when it did not run or exit).
// Messages name the files under `shown_dir`.
PlotOutcome RunPlotScript(const fs::path& run_dir, const fs::path& into_dir, const fs::path& shown_dir,
                          std::optional<int> fps, int* script_status) {
  *script_status = -1;
  const fs::path script = ProjectDir() / "python" / "naobox" / "plot.py";
  std::error_code ec;
  if (!fs::is_regular_file(script, ec)) {
    return {PlotOutcome::Status::kFailed,
            "plots failed: " + Shown(script) + " not found (naobox's data folder lacks its plot script)"};
  }
  for (const std::string& python : Interpreters()) {
    std::vector<std::string> args = {python, script.string(), "--into", into_dir.string()};
    if (fps) args.insert(args.end(), {"--fps", std::to_string(*fps)});
    args.insert(args.end(), {"--", run_dir.string()});  // a folder named "-x" is a folder
    const ChildResult child = RunCaptured(std::move(args));
    if (child.start_error != 0) continue;  // not there, not executable: the next
    *script_status = child.exit_status;
    if (child.exit_status == kScriptNoMatplotlib) continue;
    const ScriptOutput output = ParseOutput(child.output);
    if (child.exit_status == 0) return {PlotOutcome::Status::kOk, WroteMessage(output, into_dir, shown_dir)};
    std::string why;
    if (!output.errors.empty()) {
      why = Join(output.errors, "; ");
    } else if (child.signal != 0) {
      why = "plot.py was ended by signal " + std::to_string(child.signal) + " (" + strsignal(child.signal) + ")";
    } else {
      why = "plot.py exited with status " + std::to_string(child.exit_status);
      if (!output.last_other.empty()) why += ": " + output.last_other;
    }
    return {PlotOutcome::Status::kFailed, "plots failed: " + input::Printable(why, std::string::npos)};
  }
  *script_status = kScriptNoMatplotlib;
  return {PlotOutcome::Status::kSkipped, kNoPython};
}

}  // namespace

PlotOutcome MakePlots(const fs::path& run_dir, const fs::path& into_dir, std::optional<int> fps) {
  int status = 0;
  // Relative names: the caller may have pointed into_dir at a staging folder.
  return RunPlotScript(run_dir, into_dir, fs::path(), fps, &status);
}

int RunPlotCommand(const PlotCommandOptions& options, std::ostream& out, std::ostream& err) {
  const std::string prefix = "naobox plot: error: ";
  const fs::path dir(options.run_dir);
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) {
    err << prefix << Shown(dir) << ": not found\n";
    return kExitBadInput;
  }
  if (!fs::is_directory(status)) {
    err << prefix << Shown(dir) << ": is not a folder (give a naobox run's output folder)\n";
    return kExitBadInput;
  }
  if (!fs::is_regular_file(dir / "report.json", ec)) {
    err << prefix << Shown(dir) << ": holds no report.json (not a naobox run's output folder)\n";
    return kExitBadInput;
  }
  // As a run does: hold the folder's lock, list what is written in its
  // marker, write into a staging folder and move the plots into place (the
  // run's own outputs stay).
  std::unique_ptr<OutputFolder> folder;
  try {
    ClaimOptions claim;
    claim.force = options.force;
    claim.replace_only = {"plots", "contact_sheet.png"};
    folder = std::make_unique<OutputFolder>(dir, claim);
  } catch (const OutputFolderError& e) {
    err << prefix << Shown(dir) << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  int script_status = 0;
  PlotOutcome outcome = RunPlotScript(dir, folder->staging_dir(), dir, std::nullopt, &script_status);
  if (outcome.status == PlotOutcome::Status::kOk) {
    try {
      folder->Publish("plots", "plots");
      folder->Publish("contact_sheet.png", "contact_sheet.png");
    } catch (const std::exception& e) {
      outcome = {PlotOutcome::Status::kFailed, std::string("plots failed: ") + e.what()};
    }
  }
  switch (outcome.status) {
    case PlotOutcome::Status::kOk:
      out << outcome.message << "\n";
      return kExitOk;
    case PlotOutcome::Status::kSkipped:
      // As for --video without ffmpeg: what is missing is the user's to install.
      err << prefix << outcome.message << "\n";
      return kExitBadInput;
    case PlotOutcome::Status::kFailed:
      break;
  }
  constexpr std::string_view kFailedPrefix = "plots failed: ";
  std::string_view why = outcome.message;
  if (why.starts_with(kFailedPrefix)) why.remove_prefix(kFailedPrefix.size());
  err << prefix << why << "\n";
  return script_status == kScriptBadInput ? kExitBadInput : kExitRunFailure;
}

}  // namespace naobox::scenarios
