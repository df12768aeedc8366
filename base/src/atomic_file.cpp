#include "liondance/base/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace liondance {

namespace {

/// Removes `temporary` (best effort: the error being reported is the
/// first one) and throws naming the user's `path` and `error`.
[[noreturn]] void failWrite(const std::string& path, const std::string& temporary, int error) {
  std::remove(temporary.c_str());
  throw std::runtime_error("cannot write " + path + ": " + std::strerror(error));
}

}  // namespace

std::string temporaryPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = base.find_last_of('.');
  const std::string extension = dot == std::string::npos || dot == 0 ? std::string() : base.substr(dot);
  return dir + "." + base + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) +
         extension;
}

void commitTemporary(const std::string& temporary, const std::string& path) {
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot rename " + temporary + " to " + path + ": " + std::strerror(error));
  }
}

void writeFileAtomically(const std::string& path, const void* data, std::size_t size) {
  const std::string temporary = temporaryPathFor(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  // Name the file the user asked for; the temporary beside it is ours.
  if (fd < 0) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  const char* next = static_cast<const char*>(data);
  std::size_t left = size;
  while (left > 0) {
    const ssize_t written = ::write(fd, next, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      failWrite(path, temporary, error);
    }
    if (written == 0) {  // no progress and no error: treat as a full disk
      ::close(fd);
      failWrite(path, temporary, ENOSPC);
    }
    next += written;
    left -= static_cast<std::size_t>(written);
  }
  // Delayed allocation may only fail here (or at close) on some file systems;
  // and the data must be on disk before the rename makes it visible.
  if (::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    failWrite(path, temporary, error);
  }
  if (::close(fd) != 0) failWrite(path, temporary, errno);
  commitTemporary(temporary, path);
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
  writeFileAtomically(path, contents.data(), contents.size());
}

}  // namespace liondance
