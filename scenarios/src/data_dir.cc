// ProjectDir(): where the bundled models and scenarios are, in the order
// scenario.h documents. An installed program must not depend on the source
// folder it was built from, so that folder serves only programs in the build
// tree. scenarios/CMakeLists.txt defines the compiled-in places.
#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <system_error>
#include <vector>

#include "naobox/scenarios/scenario.h"
#include "replay.h"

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

// The files this code runs from, symbolic links resolved: the program, and
// the shared object holding naobox when that is another (the Python module
// in a program that is python3).
std::vector<fs::path> ThisCode() {
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::path program = fs::read_symlink("/proc/self/exe", ec); !ec) files.push_back(program);
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&ProjectDir), &info) != 0 && info.dli_fname != nullptr &&
      *info.dli_fname != '\0') {
    const fs::path object = fs::weakly_canonical(info.dli_fname, ec);
    if (!ec && std::find(files.begin(), files.end(), object) == files.end()) files.push_back(object);
  }
  return files;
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
  const std::vector<fs::path> code = ThisCode();
  for (const fs::path& file : code) {
    const fs::path beside = (file.parent_path() / NAOBOX_BIN_TO_DATA_DIR).lexically_normal();
    if (HoldsData(beside)) return beside;
  }
  // Before the install prefix: a program being developed must not read an
  // older installed copy.
  for (const fs::path& file : code) {
    if (IsInside(file, NAOBOX_BUILD_DIR) && HoldsData(NAOBOX_SOURCE_DIR)) return fs::path(NAOBOX_SOURCE_DIR);
  }
  const fs::path installed(NAOBOX_INSTALL_DATA_DIR);
  if (HoldsData(installed)) return installed;
  // Not found: name the install prefix's folder, so that "not found" messages say where it belongs.
  return installed;
}

std::optional<std::filesystem::path> ReplayBundlePath() {
  std::error_code ec;
  const fs::path installed = ProjectDir() / "replay" / "replay.js";
  if (fs::is_regular_file(installed, ec)) return installed;
  const fs::path built = fs::path(NAOBOX_BUILD_DIR) / "replay" / "replay.js";
  for (const fs::path& file : ThisCode()) {
    if (IsInside(file, NAOBOX_BUILD_DIR) && fs::is_regular_file(built, ec)) return built;
  }
  return std::nullopt;
}

}  // namespace naobox::scenarios
