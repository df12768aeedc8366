#include "frame_pairs.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <system_error>

#include "liondance/base/input_error.h"

namespace liondance::cli {
namespace {

namespace fs = std::filesystem;

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

/// Regular files (or links to them) in `folder`, hidden ones (our own
/// temporaries, ".frame_0001.png.tmp-...") left out; none when it does not exist.
std::vector<std::string> filesIn(const fs::path& folder) {
  std::vector<std::string> names;
  std::error_code error;
  if (!fs::is_directory(folder, error)) return names;
  fs::directory_iterator it(folder, error);
  if (error) throw std::runtime_error("cannot list " + folder.string() + ": " + error.message());
  for (const fs::directory_entry& entry : it) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    if (entry.is_regular_file(error)) names.push_back(name);
  }
  return names;
}

bool isImageName(const std::string& name) {
  const std::string extension = lowercase(fs::path(name).extension().string());
  return extension == ".png" || extension == ".exr";
}

/// A frame pattern split at its last run of '#': folder/prefix####suffix.
struct Pattern {
  fs::path folder;
  std::string prefix, suffix;
  std::size_t width = 0;

  explicit Pattern(const std::string& text) {
    const fs::path path(text);
    folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    const std::string name = path.filename().string();
    const std::size_t last = name.find_last_of('#');
    const std::size_t first = name.find_last_not_of('#', last);
    const std::size_t begin = first == std::string::npos ? 0 : first + 1;
    prefix = name.substr(0, begin);
    suffix = name.substr(last + 1);
    width = last + 1 - begin;
  }

  std::string fileName(long long frame) const {
    std::string digits = std::to_string(frame);
    if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
    return prefix + digits + suffix;
  }

  /// The frame number `name` carries, or -1: exactly what fileName() writes.
  long long frameOf(const std::string& name) const {
    if (name.size() < prefix.size() + suffix.size() + width) return -1;
    if (name.compare(0, prefix.size(), prefix) != 0) return -1;
    if (name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) return -1;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (digits.size() > 18 ||
        !std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c) != 0; }))
      return -1;
    const long long frame = std::stoll(digits);
    return fileName(frame) == name ? frame : -1;
  }
};

FramePairs matchPatterns(const std::string& a, const std::string& b) {
  const Pattern pa(a), pb(b);
  std::set<long long> frames;
  for (const Pattern* p : {&pa, &pb})
    for (const std::string& name : filesIn(p->folder))
      if (const long long frame = p->frameOf(name); frame >= 0) frames.insert(frame);
  FramePairs out;
  out.kind = InputKind::kPatterns;
  for (const long long frame : frames) {
    FramePair pair;
    pair.name = pa.fileName(frame);
    pair.a = (pa.folder / pair.name).string();
    pair.b = (pb.folder / pb.fileName(frame)).string();
    std::error_code error;
    pair.a_exists = fs::is_regular_file(pair.a, error);
    pair.b_exists = fs::is_regular_file(pair.b, error);
    out.pairs.push_back(pair);
  }
  return out;
}

FramePairs matchFolders(const std::string& a, const std::string& b) {
  std::map<std::string, FramePair> byName;
  for (const std::string& name : filesIn(a))
    if (isImageName(name)) byName[name].a_exists = true;
  for (const std::string& name : filesIn(b))
    if (isImageName(name)) byName[name].b_exists = true;
  FramePairs out;
  out.kind = InputKind::kFolders;
  for (auto& [name, pair] : byName) {
    pair.name = name;
    pair.a = (fs::path(a) / name).string();
    pair.b = (fs::path(b) / name).string();
    out.pairs.push_back(pair);
  }
  return out;
}

}  // namespace

bool isFramePattern(const std::string& text) {
  return fs::path(text).filename().string().find('#') != std::string::npos;
}

FramePairs matchFrames(const std::string& a, const std::string& b) {
  const bool pattern_a = isFramePattern(a), pattern_b = isFramePattern(b);
  if (pattern_a != pattern_b)
    throw InputError::option(pattern_a ? "B" : "A",
                             "must be a frame pattern too (such as out/lion_####.png), since " +
                                 std::string(pattern_a ? "A" : "B") + " is one: \"" + (pattern_a ? b : a) +
                                 "\"");
  if (pattern_a) return matchPatterns(a, b);

  std::error_code error;
  const bool folder_a = fs::is_directory(a, error);
  const bool folder_b = fs::is_directory(b, error);
  if (folder_a != folder_b) {
    // A folder against a path that does not exist: every frame is missing there.
    const std::string& other = folder_a ? b : a;
    if (fs::exists(other, error))
      throw InputError::option(folder_a ? "B" : "A", "must be a folder too, since " +
                                                         std::string(folder_a ? "A" : "B") + " is one: \"" +
                                                         other + "\" is a file");
  }
  if (folder_a || folder_b) return matchFolders(a, b);

  FramePairs out;
  out.kind = InputKind::kImages;
  FramePair pair;
  pair.name = fs::path(a).filename().string();
  pair.a = a;
  pair.b = b;
  pair.a_exists = fs::exists(a, error);
  pair.b_exists = fs::exists(b, error);
  out.pairs.push_back(pair);
  return out;
}

}  // namespace liondance::cli
