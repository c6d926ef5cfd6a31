// Shared by the libFuzzer targets: a checked message and a scratch file.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace naobox::fuzz {

// The properties every bad input keeps (docs/scenarios.md, "Errors"): one
// line, starting with the file and ": error: " (or the command's name).
// A message that breaks them is a finding: abort, and libFuzzer keeps the input.
inline void CheckMessage(std::string_view message, std::string_view starts_with) {
  const bool one_line = !message.empty() && message.find('\n') == message.size() - 1;
  const bool located = message.substr(0, starts_with.size()) == starts_with;
  if (!one_line || !located || message.find("error: ") == std::string_view::npos) {
    std::fprintf(stderr, "bad message (expected one line starting with '%.*s'):\n%.*s\n",
                 static_cast<int>(starts_with.size()), starts_with.data(),
                 static_cast<int>(message.size()), message.data());
    std::abort();
  }
}

// A file in the temporary folder, private to this process, rewritten for
// each input; the folder goes when the process exits.
inline const std::filesystem::path& ScratchFile(const char* name) {
  static const std::filesystem::path dir = [] {
    const auto d =
        std::filesystem::temp_directory_path() / ("naobox_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                                      ("naobox_fuzz_" + std::to_string(::getpid())),
                                  ec);
    });
    return d;
  }();
  static std::filesystem::path file;
  file = dir / name;
  return file;
}

inline void WriteFile(const std::filesystem::path& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

}  // namespace naobox::fuzz
