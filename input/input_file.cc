#include "naobox/input/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "naobox/input/utf8.h"

namespace naobox::input {
namespace {

// Closes the descriptor on every path out of ReadInputFile.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

struct Where {
  Location location;
  std::string what;
};

[[noreturn]] void Fail(const Where& where, const std::string& reason) {
  throw InputFileError(where.location, where.what, reason);
}

std::string Errno(const char* doing) {
  return std::string(doing) + " (" + std::strerror(errno) + ")";
}

}  // namespace

std::string ReadInputFile(const std::filesystem::path& path, std::uintmax_t max_bytes,
                          std::string_view what) {
  const Where prefix{Location{Printable(path.string(), std::string::npos), 0, 0}, std::string(what)};
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below.
  const FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0) {
    if (errno == ENOENT || errno == ENOTDIR) Fail(prefix, "not found");
    Fail(prefix, Errno("cannot be read"));
  }
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0) Fail(prefix, Errno("cannot be read"));
  if (S_ISDIR(info.st_mode)) Fail(prefix, "is a folder, not a file");
  if (!S_ISREG(info.st_mode)) Fail(prefix, "is not a regular file (a device, FIFO or socket)");
  const auto limit_text = [&] {
    return "is larger than the limit of " + std::to_string(max_bytes) + " bytes";
  };
  if (static_cast<std::uintmax_t>(info.st_size) > max_bytes) Fail(prefix, limit_text());

  // Read to the end rather than trusting st_size: the file may be growing.
  std::string text;
  text.reserve(static_cast<std::size_t>(info.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) Fail(prefix, Errno("cannot be read"));
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) Fail(prefix, limit_text());
  }
  return text;
}

}  // namespace naobox::input
