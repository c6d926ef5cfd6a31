#include "naobox/scenarios/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>

#include "naobox/input/utf8.h"

namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;

// The estimate's figures, each on the high side of what was measured.
// A rendered frame (zlib level 1, SUB filter) measured 0.14-0.16 bytes a
// pixel at 640x480 and 1280x720, 0.09 at 2048x2048 and 0.38 at 160x120,
// where the fixed part dominates: a fixed part plus a rate above all of them.
constexpr double kPngFixedBytes = 4096;
constexpr double kPngBytesPerPixel = 0.25;
// timeseries.csv rows measured 86 bytes; the printf formats cap one at 128.
constexpr double kTimeseriesRowBytes = 128;
// report.json measured 10 KB for the default fight; hits add about 0.5 KB each.
constexpr double kReportBytes = 1 << 20;
// replay.html: 0.57 MB of script, and per simulated second 100 samples of
// 40 links' poses and a camera in base64 (the default 5 s fight's page
// measured 1.37 MB): a fixed part and a rate above both. The plots are
// about 0.4 MB for a few strikes.
constexpr double kReplayFixedBytes = 2 << 20;
constexpr double kReplayBytesPerSecond = 200e3;

constexpr std::string_view kStagingPrefix = ".naobox-run-";
constexpr std::string_view kMarkerTempPrefix = ".naobox-output.tmp-";
// How many foreign names a refusal lists before "and N more".
constexpr size_t kNamesShown = 3;

// The output entries that are folders; each holds only files of its own kind.
bool IsOutputFolderName(std::string_view name) {
  return name == "frames" || name == "frames.partial" || name == "plots";
}

bool IsNumberedName(std::string_view name, std::string_view prefix, std::string_view suffix);

// frame_000001.png ...: the only files naobox puts in a frames folder.
bool IsFrameFileName(std::string_view name) { return IsNumberedName(name, "frame_", ".png"); }

// "<prefix><digits><suffix>".
bool IsNumberedName(std::string_view name, std::string_view prefix, std::string_view suffix) {
  if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) || !name.ends_with(suffix)) {
    return false;
  }
  const std::string_view digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  return std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// plots/: fight.png and strike_01.png ... (docs/report.md).
bool IsPlotFileName(std::string_view name) { return name == "fight.png" || IsNumberedName(name, "strike_", ".png"); }

// What naobox puts in its output folder `folder`.
bool BelongsIn(std::string_view folder, std::string_view file) {
  return folder == "plots" ? IsPlotFileName(file) : IsFrameFileName(file);
}

bool IsStagingName(std::string_view name) {
  if (!name.starts_with(kStagingPrefix) || name.size() == kStagingPrefix.size()) return false;
  const std::string_view id = name.substr(kStagingPrefix.size());
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || c == '-';
  });
}

bool IsOutputName(std::string_view name) {
  const auto& names = OutputFolder::OutputNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool IsRegularFile(const fs::path& p) {
  std::error_code ec;
  return fs::symlink_status(p, ec).type() == fs::file_type::regular;
}
bool IsRealFolder(const fs::path& p) {
  std::error_code ec;
  return fs::symlink_status(p, ec).type() == fs::file_type::directory;
}

// Sums the sizes of the files below `p` into *bytes; false when anything in
// it is not what naobox writes there (`staging`: a run's staging folder, else
// the output folder named `p`'s file name).
bool HoldsOnlyNaoboxFiles(const fs::path& p, bool staging, std::uintmax_t* bytes) {
  const std::string folder = p.filename().string();
  std::error_code ec;
  for (fs::directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code size_ec;
    if (staging && IsOutputName(name) && !IsOutputFolderName(name) && IsRegularFile(it->path())) {
      *bytes += fs::file_size(it->path(), size_ec);
    } else if (staging && (name == "frames" || name == "plots") && IsRealFolder(it->path())) {
      if (!HoldsOnlyNaoboxFiles(it->path(), false, bytes)) return false;
    } else if (!staging && BelongsIn(folder, name) && IsRegularFile(it->path())) {
      *bytes += fs::file_size(it->path(), size_ec);
    } else {
      return false;
    }
  }
  return !ec;
}

std::vector<std::string> ReadMarker(const fs::path& dir) {
  std::vector<std::string> entries;
  std::ifstream in(dir / OutputFolder::kMarkerName);
  // Only names naobox writes count: a marker cannot make a run remove anything else.
  for (std::string line; std::getline(in, line);) {
    if (IsOutputName(line) || IsStagingName(line)) entries.push_back(line);
  }
  return entries;
}

// What is in the folder: naobox's earlier outputs (to remove) and the rest.
struct Contents {
  std::vector<std::string> owned;    // listed in the marker and holding only naobox files
  std::vector<std::string> foreign;  // everything else but the marker and the lock
  std::uintmax_t owned_bytes = 0;
};

Contents Survey(const fs::path& dir) {
  const std::vector<std::string> listed = ReadMarker(dir);
  Contents c;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name == OutputFolder::kMarkerName || name == OutputFolder::kLockName) continue;
    if (name.starts_with(kMarkerTempPrefix) && IsRegularFile(it->path())) {
      c.owned.push_back(name);  // a marker update cut short
      continue;
    }
    bool ours = std::find(listed.begin(), listed.end(), name) != listed.end();
    std::uintmax_t bytes = 0;
    if (ours && IsOutputFolderName(name)) {
      ours = IsRealFolder(it->path()) && HoldsOnlyNaoboxFiles(it->path(), false, &bytes);
    } else if (ours && IsStagingName(name)) {
      ours = IsRealFolder(it->path()) && HoldsOnlyNaoboxFiles(it->path(), true, &bytes);
    } else if (ours) {
      ours = IsRegularFile(it->path());
      std::error_code size_ec;
      if (ours) bytes = fs::file_size(it->path(), size_ec);
    }
    (ours ? c.owned : c.foreign).push_back(name);
    if (ours) c.owned_bytes += bytes;
  }
  if (ec) throw OutputFolderError("cannot be read (" + ec.message() + ")");
  std::sort(c.owned.begin(), c.owned.end());
  std::sort(c.foreign.begin(), c.foreign.end());
  return c;
}

std::string ListNames(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size() && i < kNamesShown; ++i) {
    out += (i ? ", " : "") + input::Printable(names[i]);
  }
  if (names.size() > kNamesShown)
    out += " and " + std::to_string(names.size() - kNamesShown) + " more";
  return out;
}

void CheckForeign(const Contents& c, bool force) {
  if (!c.foreign.empty() && !force) {
    throw OutputFolderError("holds files naobox did not write (" + ListNames(c.foreign) +
                            "): choose a new or empty folder, or add --force to write beside them "
                            "(only naobox's own earlier outputs are then removed)");
  }
  for (const std::string& name : c.foreign) {
    if (IsOutputName(name)) {
      throw OutputFolderError("its " + name +
                              " was not written by naobox, and is not replaced even "
                              "with --force: move it, or choose another folder");
    }
  }
}

std::string RandomHex() {
  std::random_device device;
  std::ostringstream os;
  os << std::hex << device() << device();
  return os.str();
}

// Writes the file in one go and reports any failure (a full disk shows at close).
void WriteWhole(const fs::path& path, const std::string& text) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) throw std::runtime_error(std::strerror(errno));
  const size_t written = std::fwrite(text.data(), 1, text.size(), file);
  const int write_errno = errno;
  const bool flushed = std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(file) == 0;
  const int close_errno = errno;
  std::string reason;
  if (written != text.size())
    reason = std::strerror(write_errno);
  else if (!flushed)
    reason = std::strerror(flush_errno);
  else if (!closed)
    reason = std::strerror(close_errno);
  if (!reason.empty()) {
    std::error_code ignored;
    fs::remove(path, ignored);
    throw std::runtime_error(reason);
  }
}

// Free bytes for an unprivileged writer on the file system that holds `p`
// (or would: the nearest folder that exists); nullopt when unknown.
std::optional<std::uintmax_t> FreeBytes(const fs::path& p) {
  fs::path existing = fs::absolute(p);
  std::error_code ec;
  while (!fs::exists(existing, ec) && existing.has_parent_path() &&
         existing != existing.parent_path()) {
    existing = existing.parent_path();
  }
  struct statvfs space {};
  if (::statvfs(existing.c_str(), &space) != 0) return std::nullopt;
  return static_cast<std::uintmax_t>(space.f_bavail) * space.f_frsize;
}

void CheckSpace(const fs::path& dir, std::uintmax_t reclaimed, std::uintmax_t needed) {
  const std::optional<std::uintmax_t> free = FreeBytes(dir);
  if (!free || *free + reclaimed >= needed) return;
  throw OutputFolderError("has " + HumanBytes(*free + reclaimed) +
                          " free, and the run needs about " + HumanBytes(needed) +
                          ": free some space, lower fps or the frame size, or use --no-frames");
}

void RemoveOwned(const fs::path& dir, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const fs::path p = dir / name;
    std::error_code ec;
    if (IsRealFolder(p)) {
      // Only naobox's own files were found in it (Survey); remove them, not whatever else.
      fs::remove_all(p, ec);
    } else {
      fs::remove(p, ec);
    }
    if (ec)
      throw OutputFolderError("cannot remove the earlier output " + name + " (" + ec.message() +
                              ")");
  }
}

}  // namespace

OutputEstimate EstimateOutput(const Scenario& scenario, const OutputSpec& output) {
  OutputEstimate e;
  if (output.frames)
    e.frames = static_cast<std::int64_t>(std::floor(scenario.duration_s * output.fps + 1e-9));
  if (output.timeseries)
    e.timeseries_rows = std::llround(scenario.duration_s / scenario.physics.step_s) + 1;
  const double pixels = static_cast<double>(output.width) * static_cast<double>(output.height);
  const double bytes =
      static_cast<double>(e.frames) * (kPngFixedBytes + kPngBytesPerPixel * pixels) +
      static_cast<double>(e.timeseries_rows) * kTimeseriesRowBytes + kReportBytes + kReplayFixedBytes +
      kReplayBytesPerSecond * scenario.duration_s;
  e.bytes = static_cast<std::uintmax_t>(std::min(bytes, 1e18));
  return e;
}

std::string CheckOutputSize(const Scenario& scenario, const OutputSpec& output) {
  const OutputEstimate e = EstimateOutput(scenario, output);
  if (e.bytes <= kMaxOutputBytes) return "";
  return "the run would write about " + HumanBytes(e.bytes) + " (" + std::to_string(e.frames) +
         " frames of " + std::to_string(output.width) + "x" + std::to_string(output.height) +
         "), more than the limit of " + HumanBytes(kMaxOutputBytes) +
         ": lower fps or the frame size, shorten duration_s, or turn frames off";
}

std::string HumanBytes(std::uintmax_t bytes) {
  char text[32];
  const double b = static_cast<double>(bytes);
  if (b >= 1e9)
    std::snprintf(text, sizeof text, "%.1f GB", b / 1e9);
  else if (b >= 1e6)
    std::snprintf(text, sizeof text, "%.1f MB", b / 1e6);
  else
    std::snprintf(text, sizeof text, "%.0f KB", std::ceil(b / 1e3));
  return text;
}

const std::vector<std::string>& OutputFolder::OutputNames() {
  static const std::vector<std::string> names{
      "report.json", "timeseries.csv", "timeseries.csv.partial",
      "frames",      "frames.partial", "fight.mp4",
      "replay.html", "plots",          "contact_sheet.png"};
  return names;
}

OutputFolder::OutputFolder(const fs::path& dir, const ClaimOptions& options) : dir_(dir) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir_, ec);
  if (fs::exists(status) && !fs::is_directory(status)) throw OutputFolderError("is not a folder");
  if (!fs::exists(status)) {
    CheckSpace(dir_, 0, options.needed_bytes);  // before the folder is made
    fs::create_directories(dir_, ec);
    if (ec) throw OutputFolderError("cannot be created (" + ec.message() + ")");
  }
  // Refused before anything is written into it.
  {
    const Contents c = Survey(dir_);
    CheckForeign(c, options.force);
    CheckSpace(dir_, c.owned_bytes, options.needed_bytes);  // the earlier outputs' space comes back
  }

  lock_fd_ = ::open((dir_ / kLockName).c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (lock_fd_ < 0)
    throw OutputFolderError(std::string("cannot be written (") + std::strerror(errno) + ")");
  try {
    if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      throw OutputFolderError("another naobox run is writing into it (it holds " +
                              std::string(kLockName) + "): wait for it, or choose another folder");
    }
    // Again under the lock: another run may have been writing during the first look.
    const Contents c = Survey(dir_);
    CheckForeign(c, options.force);
    staging_name_ = std::string(kStagingPrefix) + std::to_string(::getpid()) + "-" + RandomHex();
    staging_ = dir_ / staging_name_;
    // What goes: all of naobox's earlier outputs; when adding to a finished
    // run only the leftovers of a run cut short (the rest stay its own, and
    // what is written again replaces its old self only when published).
    replace_only_ = options.replace_only;
    std::vector<std::string> removed;
    for (const std::string& name : c.owned) {
      const bool leftover = IsStagingName(name) || name.starts_with(kMarkerTempPrefix);
      if (replace_only_.empty() || leftover) {
        removed.push_back(name);
      } else {
        published_.push_back(name);
      }
    }
    // The marker names everything this run may leave, before any of it exists.
    std::vector<std::string> entries = OutputNames();
    entries.insert(entries.end(), c.owned.begin(), c.owned.end());
    entries.push_back(staging_name_);
    WriteMarker(entries);
    RemoveOwned(dir_, removed);
    entries = OutputNames();
    entries.push_back(staging_name_);
    WriteMarker(entries);
    fs::create_directory(staging_, ec);
    if (ec) throw OutputFolderError("cannot be written (" + ec.message() + ")");
  } catch (...) {
    ::close(lock_fd_);
    throw;
  }
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  // What this run left: a later run removes these, and nothing else.
  try {
    std::vector<std::string> entries = published_;
    if (fs::exists(staging_, ec)) entries.push_back(staging_name_);
    WriteMarker(entries);
  } catch (const std::exception&) {
    // The marker written at the start still lists everything this run may have left.
  }
  ::close(lock_fd_);
}

fs::path OutputFolder::Staged(std::string_view name) const { return staging_ / name; }

void OutputFolder::Publish(std::string_view name, std::string_view final_name) {
  std::error_code ec;
  const fs::path from = staging_ / name;
  if (!fs::exists(fs::symlink_status(from, ec))) return;
  const bool replaces = std::find(replace_only_.begin(), replace_only_.end(), final_name) != replace_only_.end();
  if (replaces) {
    // The earlier one (naobox's own: the claim checked) goes just before its
    // replacement arrives; a folder cannot be renamed over.
    fs::remove_all(dir_ / final_name, ec);
    if (ec) {
      throw std::runtime_error(std::string(final_name) + ": the earlier one cannot be removed (" + ec.message() +
                               ")");
    }
  }
  fs::rename(from, dir_ / final_name, ec);
  if (ec)
    throw std::runtime_error(std::string(final_name) + ": cannot be moved into place (" +
                             ec.message() + ")");
  if (std::find(published_.begin(), published_.end(), final_name) == published_.end()) {
    published_.emplace_back(final_name);
  }
}

void OutputFolder::Stage(std::string_view name, const std::string& text) {
  try {
    WriteWhole(staging_ / name, text);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(name) + ": cannot be written (" + e.what() + ")");
  }
}

void OutputFolder::WriteMarker(const std::vector<std::string>& entries) const {
  std::string text =
      "# naobox output folder: naobox wrote the entries below, and a later run into this folder\n"
      "# removes them (and nothing else) before writing its own.\n";
  for (const std::string& e : entries) text += e + "\n";
  const fs::path temp = dir_ / (std::string(kMarkerTempPrefix) + staging_name_);
  try {
    WriteWhole(temp, text);
  } catch (const std::exception& e) {
    throw OutputFolderError("cannot be written (" + std::string(e.what()) + ")");
  }
  std::error_code ec;
  fs::rename(temp, dir_ / kMarkerName, ec);
  if (ec) throw OutputFolderError("cannot be written (" + ec.message() + ")");
}

}  // namespace naobox::scenarios
