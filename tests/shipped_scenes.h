// The scene files shipped in scenes/ (every .json but the schema), sorted:
// the tests that check "every shipped scene" all take their list from here.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace liondance::test {

inline std::vector<std::string> shippedSceneFiles(const std::filesystem::path& scenes_dir) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(scenes_dir))
    if (entry.path().extension() == ".json" &&
        entry.path().filename().string().find("schema") == std::string::npos)
      files.push_back(entry.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace liondance::test
