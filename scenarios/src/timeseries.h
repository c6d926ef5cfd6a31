// Internal to scenarios: timeseries.csv, one row per physics step. The
// summary mode holds what a glance at a fight needs; the full mode holds what
// an audit of the servos and the contacts needs (docs/report.md).
#pragma once

#include <filesystem>
#include <fstream>

#include "naobox/arena/arena.h"

namespace naobox::scenarios {

class Timeseries {
 public:
  // Writes to `path` (in the run's staging folder: the runner moves it to
  // its final name). A failed write throws, stopping the run at that step.
  Timeseries(const std::filesystem::path& path, const arena::Arena& arena, bool full);
  void Row(const arena::Arena& arena);
  void Close();

 private:
  [[noreturn]] void Fail() const;
  std::ofstream out_;
  bool full_;
};

}  // namespace naobox::scenarios
