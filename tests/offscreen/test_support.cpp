#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace liondance::offscreen::test {

Scene tinyScene() {
  Scene scene;
  scene.name = "tiny";
  scene.poles = {{0.0, 0.0, 1.5, 0.4}, {2.0, 1.0, 1.0, 0.3}};
  scene.render = nlohmann::json::parse(R"({
    "width": 160, "height": 90, "samples": 4,
    "camera": {"mode": "fixed", "eye": [0, -6, 4], "target": [0, 0, 1], "fov_deg": 40},
    "light": {"direction": [0, 0, 1], "color": [1, 1, 1], "ambient": [0.2, 0.2, 0.2],
              "background": [0.2, 0.4, 0.8]}
  })");
  return scene;
}

std::string writeTinySceneFile(const std::filesystem::path& dir, const std::string& render_json) {
  const std::filesystem::path path = dir / "tiny.json";
  std::ofstream(path) << R"({"name": "tiny",
    "poles": [{"x": -0.25, "y": 0, "height": 1.5, "radius": 0.2}, {"x": 0.25, "y": 0, "height": 1.5, "radius": 0.2},
              {"x": -0.25, "y": -1, "height": 1.0, "radius": 0.2}, {"x": 0.25, "y": -1, "height": 1.0, "radius": 0.2}],
    "start": [0, 1, 2, 3], "goal": [0, 1, 2, 3],
    "render": )" << render_json
                      << "}\n";
  return path.string();
}

std::filesystem::path scratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name)
    if (c == '/') c = '_';
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "liondance_offscreen_tests" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> leftoverTemporaries(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos)
      out.push_back(entry.path().string());
  return out;
}

}  // namespace liondance::offscreen::test
