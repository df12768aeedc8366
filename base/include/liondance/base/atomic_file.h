#pragma once
// Outputs appear whole or not at all: write to a temporary name beside the
// target, then rename over it (rename is atomic within one file system).

#include <string>

namespace liondance {

/// A temporary path in the same directory as `path` that keeps its extension
/// (so format-sniffing writers still recognise it): "out/a.png" ->
/// "out/.a.png.tmp-<pid>-<n>.png".
std::string temporaryPathFor(const std::string& path);

/// Renames `temporary` to `path`; on failure removes `temporary` and throws
/// std::runtime_error naming both.
void commitTemporary(const std::string& temporary, const std::string& path);

/// Writes `contents` to `path` through a temporary file.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace liondance
