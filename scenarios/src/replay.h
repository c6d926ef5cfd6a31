// Internal to scenarios: replay.html, the fight in a browser (docs/replay.md).
// The page is one self-contained file: the recorded fight as JSON and the
// replay bundle (replay/: three.js, built at build time) inline, so that it
// opens from the file system with no server.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "naobox/arena/arena.h"
#include "naobox/render/camera.h"

namespace naobox::scenarios {

// Samples per simulated second: 10 ms resolves a punch (~100 ms) and keeps
// the default 5 s fight's page near 1 MB. Sample k shows the state at
// t = k / kReplayRate_hz, by the rule frames use, so a frame at an fps that
// divides it (50, 25, ...) shows the state of a sample.
inline constexpr int kReplayRate_hz = 100;

class ReplayRecorder {
 public:
  // Records the start (t = 0). `camera` and `aspect` (width / height) are
  // the run's: each sample keeps that camera fitted as the frame's is.
  ReplayRecorder(const arena::Arena& arena, render::CameraPreset camera, double aspect, std::string title);
  // Records every sample time that the arena's clock has reached.
  void Step(const arena::Arena& arena);
  // The page; `report_json` is the run's report.json, `bundle` the built
  // replay script.
  std::string Html(const arena::Arena& arena, const std::string& report_json, const std::string& bundle) const;

 private:
  void Record(const arena::Arena& arena);
  render::CameraPreset camera_;
  double aspect_;
  std::string title_;
  std::vector<double> times_s_;  // per sample
  std::vector<float> poses_;     // per sample and link: x y z, qx qy qz qw
  std::vector<float> cameras_;   // per sample: eye, target, up (world), fov_y (rad)
};

// Throws std::runtime_error when the built bundle cannot be inlined in a
// page (it holds "</script" or "<!--"; esbuild escapes them in strings).
void CheckReplayBundle(const std::string& bundle);

// The built replay bundle: <data dir>/replay/replay.js when installed, the
// build tree's replay/replay.js for a program in it; nullopt when neither
// exists (built without Node.js: scripts/setup installs it).
std::optional<std::filesystem::path> ReplayBundlePath();

}  // namespace naobox::scenarios
