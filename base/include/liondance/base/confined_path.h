#pragma once
// Paths confined to a folder: the rule for every file a scene or a glTF asset
// names (offscreen/README.md, "Assets stay in their folder"). A location is
// compared after resolving it the way the system will open it: made
// absolute, `.` and `..` removed, and every symbolic link along the part that
// exists followed (std::filesystem::weakly_canonical).

#include <filesystem>
#include <string>
#include <vector>

namespace liondance {

/// `path` as the system would open it: absolute, symbolic links followed for
/// the part that exists, `.` and `..` resolved. Never throws; on an error
/// (e.g. a loop of links) the lexically normalised absolute path.
std::filesystem::path resolvedLocation(const std::filesystem::path& path);

/// True when `path`, resolved, is `folder` (resolved) or lies inside it,
/// compared component by component (`/a/bc` is not inside `/a/b`).
bool isInside(const std::filesystem::path& path, const std::filesystem::path& folder);

/// The first of `folders` that holds `path` (both resolved), or -1.
int folderHolding(const std::filesystem::path& path, const std::vector<std::filesystem::path>& folders);

/// Why a URI written in a file cannot name a file inside that file's folder,
/// or "" when it can: it is not a `data:` URI and has a scheme
/// (`http://...`, `file:...`), is absolute (`/...`, `\...`, `C:...`), or,
/// joined to `folder` and resolved, lies outside it. Percent-escapes are
/// checked both as written and decoded, since readers differ on decoding.
std::string uriOutsideFolder(const std::string& uri, const std::filesystem::path& folder);

}  // namespace liondance
