// The folder a run writes into, and the rules that keep a run from harming
// files it did not make (docs/report.md, "The output folder"):
//
// - a run writes only into a folder that is new, empty, or marked as a naobox
//   output by an earlier run (the marker file .naobox-output lists what naobox
//   wrote); anything else is refused, unless forced, and even then only the
//   files the marker lists are removed;
// - one run at a time: a lock (flock on .naobox-lock) held for the run;
// - everything is written into a staging folder private to the run
//   (.naobox-run-<pid>-<random>/) and moved to its final name only when whole:
//   a run that fails or is killed leaves no file under a final name that
//   looks complete;
// - free space is checked against an estimate of the run's output first.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "naobox/scenarios/scenario.h"

namespace naobox::scenarios {

// An estimate of what a run writes, from its duration, physics step and
// output settings, meant to be on the high side (it gates free space).
struct OutputEstimate {
  std::int64_t frames = 0;
  std::int64_t timeseries_rows = 0;
  std::uintmax_t bytes = 0;
};
OutputEstimate EstimateOutput(const Scenario& scenario, const OutputSpec& output);

// The largest estimated output a run may have: a 10-minute run of 1920x1080
// frames at 60 fps estimates at about 19 GB; far more is a typo in fps or size.
inline constexpr std::uintmax_t kMaxOutputBytes = std::uintmax_t{32} << 30;

// "" when the output's estimate is within kMaxOutputBytes, else the reason.
std::string CheckOutputSize(const Scenario& scenario, const OutputSpec& output);

// "1.5 GB": a byte count for messages.
std::string HumanBytes(std::uintmax_t bytes);

// The folder cannot be used (bad input: exit 2, nothing in it touched).
// what() is the reason, without a prefix.
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ClaimOptions {
  bool force = false;               // write beside files naobox did not make
  std::uintmax_t needed_bytes = 0;  // the run's estimated output
  // Adding to a finished run's folder (naobox plot): naobox's earlier
  // outputs stay, and stay listed in the marker; these names may be
  // published again, each replacing its earlier self as it is (so a failure
  // before leaves the old one). Empty: a new run, which removes them all.
  std::vector<std::string> replace_only;
};

// An output folder held by one run from construction to destruction.
class OutputFolder {
 public:
  // The marker's and the lock's names in the folder.
  static constexpr std::string_view kMarkerName = ".naobox-output";
  static constexpr std::string_view kLockName = ".naobox-lock";

  // Claims `dir`: creates it when missing, refuses it (OutputFolderError)
  // when it holds files naobox did not write (unless options.force), when
  // another run holds it, when it lacks the space, or when it cannot be
  // written. Then removes the outputs of earlier runs that the marker lists
  // and creates the staging folder.
  OutputFolder(const std::filesystem::path& dir, const ClaimOptions& options);
  // Removes what is left in the staging folder, then unlocks.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  // Where this run writes `name` ("timeseries.csv", "frames") until published.
  std::filesystem::path Staged(std::string_view name) const;
  // The folder those are in (for a writer that names its own files).
  const std::filesystem::path& staging_dir() const { return staging_; }
  // Moves the staged `name`, when it exists, to `final_name` in the folder
  // (one rename: whole or not at all). Throws std::runtime_error on failure.
  void Publish(std::string_view name, std::string_view final_name);
  // Writes `text` into the staging folder as `name` (whole, or throws
  // std::runtime_error "name: cannot be written (reason)" and leaves nothing).
  void Stage(std::string_view name, const std::string& text);

  // The names a run may publish: the only ones a marker can list, and the
  // only ones a later run removes.
  static const std::vector<std::string>& OutputNames();

 private:
  void WriteMarker(const std::vector<std::string>& entries) const;

  std::filesystem::path dir_;
  std::filesystem::path staging_;
  std::string staging_name_;
  std::vector<std::string> published_;  // final names this run moved into place (or kept)
  std::vector<std::string> replace_only_;
  int lock_fd_ = -1;
};

}  // namespace naobox::scenarios
