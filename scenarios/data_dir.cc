// ProjectDir(): where the bundled models and scenarios are, in the order
// scenario.h documents. An installed program must not depend on the source
// folder it was built from, so that folder serves only programs in the build
// tree. scenarios/CMakeLists.txt defines the compiled-in places.
#include <algorithm>
#include <cstdlib>
#include <system_error>

#include "naobox/scenarios/scenario.h"

#if !defined(NAOBOX_BIN_TO_DATA_DIR) || !defined(NAOBOX_INSTALL_DATA_DIR) || \
    !defined(NAOBOX_BUILD_DIR) || !defined(NAOBOX_SOURCE_DIR)
#error "scenarios/CMakeLists.txt defines where the bundled data is looked for"
#endif

namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;

// A data folder is one that holds the bundled Nao model.
bool HoldsData(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "robots" / "nao" / "nao.urdf", ec);
}

// This program's file, symbolic links resolved; empty without /proc.
fs::path ThisProgram() {
  std::error_code ec;
  fs::path program = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : program;
}

// `file` is inside `dir` (both absolute).
bool IsInside(const fs::path& file, const fs::path& dir) {
  std::error_code ec;
  const fs::path real_dir = fs::weakly_canonical(dir, ec);
  const fs::path d = (ec ? dir : real_dir).lexically_normal();
  return std::mismatch(d.begin(), d.end(), file.begin(), file.end()).first == d.end();
}

}  // namespace

std::filesystem::path ProjectDir() {
  if (const char* env = std::getenv("NAOBOX_DATA_DIR"); env != nullptr && *env != '\0') {
    std::error_code ec;
    const fs::path dir = fs::absolute(env, ec);
    return ec ? fs::path(env) : dir.lexically_normal();
  }
  const fs::path program = ThisProgram();
  if (!program.empty()) {
    const fs::path beside = (program.parent_path() / NAOBOX_BIN_TO_DATA_DIR).lexically_normal();
    if (HoldsData(beside)) return beside;
  }
  // Before the install prefix: a program being developed must not read an
  // older installed copy.
  if (!program.empty() && IsInside(program, NAOBOX_BUILD_DIR) && HoldsData(NAOBOX_SOURCE_DIR)) {
    return fs::path(NAOBOX_SOURCE_DIR);
  }
  const fs::path installed(NAOBOX_INSTALL_DATA_DIR);
  if (HoldsData(installed)) return installed;
  // Not found: name the install prefix's folder, so that "not found" messages say where it belongs.
  return installed;
}

}  // namespace naobox::scenarios
