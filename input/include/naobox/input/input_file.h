// Reading a file that a user named (a URDF, a scenario): only regular files,
// and only up to a size limit, so that a folder, /dev/zero or a FIFO gets a
// message instead of a hang or an empty document.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "naobox/input/diagnostic.h"

namespace naobox::input {

// what() reads "<path>: error: <what>: <reason>", e.g.
// "robots/x.urdf: error: URDF file: is a folder, not a file".
class InputFileError : public InputError {
 public:
  using InputError::InputError;
};

// The whole content of the regular file at `path`, at most `max_bytes` long.
// `what` names the file's role in messages ("URDF file", "scenario file").
// Throws InputFileError when the file is missing, unreadable, not a regular
// file, or longer than `max_bytes`.
std::string ReadInputFile(const std::filesystem::path& path, std::uintmax_t max_bytes,
                          std::string_view what);

}  // namespace naobox::input
