#pragma once
// Which files `liondance compare A B` compares: A and B are two images, two
// folders (every *.png and *.exr in either, matched by file name), or two
// frame patterns such as out/lion_####.png (every frame number present in
// either; the last run of '#' is the number, zero-padded to the run's length,
// as `liondance render -o` writes it). Plain std::filesystem: no image library.

#include <string>
#include <vector>

namespace liondance::cli {

enum class InputKind { kImages, kFolders, kPatterns };

/// One comparison: the same frame on both sides. A side whose file does not
/// exist is still listed (the pair is then reported as missing).
struct FramePair {
  std::string name;  ///< the file name (folders), the frame's file name (patterns), or A's path (images)
  std::string a;     ///< path on side A
  std::string b;     ///< path on side B
  bool a_exists = false;
  bool b_exists = false;
};

struct FramePairs {
  InputKind kind = InputKind::kImages;
  std::vector<FramePair> pairs;  ///< sorted by name (folders) or frame number (patterns)
};

/// True when `text` names a frame pattern (its file name has a run of '#').
bool isFramePattern(const std::string& text);

/// Matches A against B. A folder or pattern side that does not exist counts as
/// empty (its pairs are then missing). Throws InputError (a usage error) when
/// A and B are not of one kind (a folder against a file, a pattern against a
/// plain path); std::runtime_error when a folder cannot be listed.
FramePairs matchFrames(const std::string& a, const std::string& b);

}  // namespace liondance::cli
