#include "liondance/base/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace liondance {

namespace {

/// Removes `temporary` (best effort: the error being reported is the
/// first one) and throws naming the user's `path` and `error`.
[[noreturn]] void failWrite(const std::string& path, const std::string& temporary, int error) {
  std::remove(temporary.c_str());
  throw std::runtime_error("cannot write " + path + ": " + std::strerror(error));
}

/// This process's temporaries being written, for a signal handler to
/// remove: a fixed table of slots, each claimed with one atomic exchange,
/// its path copied, then marked ready. No locks and no allocation, so
/// removeOwnTemporaries() may run in a signal handler. One slot per write in
/// progress (writes are synchronous: one per thread at most).
constexpr int kSlots = 288;  // --threads allows 256 encoders, plus the main thread
constexpr std::size_t kPathBytes = 4096;
struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 ready (path valid)
  char path[kPathBytes];
};
Slot g_slots[kSlots];

/// Claims a slot for `temporary`; -1 when none is free or the path is too
/// long (the write still happens; a handler only cannot remove it).
int registerTemporary(const std::string& temporary) {
  if (temporary.size() >= kPathBytes) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!g_slots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_slots[i].path, temporary.c_str(), temporary.size() + 1);
    g_slots[i].state.store(2, std::memory_order_release);
    return i;
  }
  return -1;
}

void unregisterTemporary(int slot) {
  if (slot >= 0) g_slots[slot].state.store(0, std::memory_order_release);
}

}  // namespace

TemporaryRegistration::TemporaryRegistration(const std::string& temporary)
    : slot_(registerTemporary(temporary)) {}

TemporaryRegistration::~TemporaryRegistration() { unregisterTemporary(slot_); }

void removeOwnTemporaries() {
  for (Slot& slot : g_slots)
    if (slot.state.load(std::memory_order_acquire) == 2) ::unlink(slot.path);
}

const std::string& hostName() {
  static const std::string name = [] {
    char buffer[256] = {};
    if (::gethostname(buffer, sizeof buffer - 1) != 0 || !buffer[0]) return std::string("localhost");
    std::string host = buffer;
    for (char& c : host)  // keep the name one path component of plain characters
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '_')) c = '_';
    return host;
  }();
  return name;
}

std::string temporaryPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = base.find_last_of('.');
  const std::string extension = dot == std::string::npos || dot == 0 ? std::string() : base.substr(dot);
  return dir + "." + base + ".tmp-" + hostName() + "-" + std::to_string(::getpid()) + "-" +
         std::to_string(counter++) + extension;
}

bool parseTemporaryName(const std::string& name, TemporaryOwner& owner) {
  // ".<base>.tmp-<host>-<pid>-<n><extension>"
  if (name.size() < 2 || name[0] != '.') return false;
  const std::size_t tag = name.rfind(".tmp-");
  if (tag == std::string::npos || tag == 0) return false;
  const std::string target = name.substr(1, tag - 1);
  const std::size_t dot = target.find_last_of('.');
  const std::string extension = dot == std::string::npos || dot == 0 ? std::string() : target.substr(dot);
  std::string rest = name.substr(tag + 5);
  if (rest.size() < extension.size() ||
      rest.compare(rest.size() - extension.size(), extension.size(), extension) != 0)
    return false;
  rest.resize(rest.size() - extension.size());
  const std::size_t n_dash = rest.rfind('-');
  if (n_dash == std::string::npos || n_dash == 0) return false;
  const std::size_t pid_dash = rest.rfind('-', n_dash - 1);
  if (pid_dash == std::string::npos || pid_dash == 0) return false;
  const std::string pid = rest.substr(pid_dash + 1, n_dash - pid_dash - 1);
  const std::string n = rest.substr(n_dash + 1);
  auto digits = [](const std::string& s) {
    return !s.empty() && s.size() <= 10 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (!digits(pid) || !digits(n)) return false;
  owner.host = rest.substr(0, pid_dash);
  owner.pid = std::stol(pid);
  owner.target = target;
  return true;
}

std::vector<std::string> removeStaleTemporaries(const std::string& directory) {
  std::vector<std::string> removed;
  std::error_code error;
  const std::filesystem::path dir =
      directory.empty() ? std::filesystem::path(".") : std::filesystem::path(directory);
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    TemporaryOwner owner;
    const std::string name = entry.path().filename().string();
    if (!parseTemporaryName(name, owner) || owner.host != hostName()) continue;
    // Gone: no such process. A live pid (even another program's that took
    // the number) keeps its file: never remove what a running render owns.
    if (owner.pid <= 0 || owner.pid == ::getpid() ||
        !(::kill(static_cast<pid_t>(owner.pid), 0) != 0 && errno == ESRCH))
      continue;
    if (std::filesystem::remove(entry.path(), error)) removed.push_back(entry.path().string());
  }
  std::sort(removed.begin(), removed.end());
  return removed;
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
  const TemporaryRegistration registration(temporary);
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
