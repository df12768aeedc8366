#pragma once
// Outputs appear whole or not at all: write to a temporary name beside the
// target, then rename over it (rename is atomic within one file system).
// Every write is checked: a short write (a full disk), a failed fsync or a
// failed close removes the temporary and throws, so a failed write never
// leaves a partial or empty file under either name.

#include <cstddef>
#include <string>
#include <vector>

namespace liondance {

/// A temporary path in the same directory as `path` that keeps its extension
/// (so format-sniffing writers still recognise it) and names its owner, so a
/// later run can tell a dead run's leftovers from a live one's: "out/a.png" ->
/// "out/.a.png.tmp-<host>-<pid>-<n>.png".
std::string temporaryPathFor(const std::string& path);

/// This machine's name as temporaries carry it.
const std::string& hostName();

/// Who made a temporary file, from its name.
struct TemporaryOwner {
  std::string host;
  long pid = 0;
  std::string target;  ///< the file name it was to become
};
/// Parses a temporary's file name (no directory); false for any other name.
bool parseTemporaryName(const std::string& name, TemporaryOwner& owner);

/// Removes the temporaries in `directory` left by runs that are gone: made on
/// this host by a process that no longer exists. Those of other hosts (which
/// this one cannot ask) and of live processes are kept. Returns the removed
/// paths, sorted.
std::vector<std::string> removeStaleTemporaries(const std::string& directory);

/// Renames `temporary` to `path`; on failure removes `temporary` and throws
/// std::runtime_error naming both.
void commitTemporary(const std::string& temporary, const std::string& path);

/// Writes `size` bytes at `data` to `path` through a temporary file: every
/// write() checked (retried on EINTR and short writes), the file fsync'ed
/// before the rename, close() checked. On any failure the temporary is
/// removed and std::runtime_error names `path` and the system's error
/// (strerror), e.g. "cannot write out/a.png: No space left on device".
void writeFileAtomically(const std::string& path, const void* data, std::size_t size);

/// The same for text or bytes held in a string.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// Removes the temporaries of the writes this process has in progress (each
/// writeFileAtomically registers its temporary while it runs).
/// Async-signal-safe: for a signal handler that ends the process at once.
void removeOwnTemporaries();

/// Registers `temporary` for removeOwnTemporaries() while it lives (what
/// writeFileAtomically does for its own). A fixed table without locks
/// backs it; when the table is full the file is simply not registered.
class TemporaryRegistration {
 public:
  explicit TemporaryRegistration(const std::string& temporary);
  ~TemporaryRegistration();
  TemporaryRegistration(const TemporaryRegistration&) = delete;
  TemporaryRegistration& operator=(const TemporaryRegistration&) = delete;

 private:
  int slot_;
};

}  // namespace liondance
