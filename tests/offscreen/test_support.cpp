#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "liondance/animator/animator.h"
#include "liondance/planner/search.h"

namespace liondance::test {

Scene demoScene() { return loadScene(std::string(LIONDANCE_SCENES_DIR) + "/travel.json"); }

const Motion& demoMotion() {
  static const Motion motion = [] {
    const Scene scene = demoScene();
    return animate(scene, planScene(scene), parseAnimationSettings(scene));
  }();
  return motion;
}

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

/// A dancer standing at (x, y) with every joint on a vertical line, pelvis at 1 m.
namespace {

DancerPose standing(double x, double y, double base) {
  DancerPose pose;
  for (int j = 0; j < kJointCount; ++j) pose.joints[static_cast<std::size_t>(j)] = {x, y, base + 1.0};
  pose.joints[kSpine].z = pose.joints[kChest].z = base + 1.3;
  pose.joints[kNeck].z = base + 1.5;
  pose.joints[kHeadJoint].z = base + 1.7;
  for (Joint j : {kLeftAnkle, kRightAnkle, kLeftToe, kRightToe}) pose.joints[j].z = base;
  for (Joint j : {kLeftKnee, kRightKnee}) pose.joints[j].z = base + 0.5;
  pose.joints[kLeftAnkle].x -= 0.1;
  pose.joints[kRightAnkle].x += 0.1;
  return pose;
}

}  // namespace

Motion slidingLion() {
  Motion motion;
  motion.scene = "tiny";
  for (int f = 0; f < 3; ++f) {
    MotionFrame frame;
    frame.time = f / 30.0;
    const double x = 0.3 * f;
    frame.head = standing(x, 0.0, 1.5);
    frame.tail = standing(x, -1.0, 1.5);
    frame.lion_head.position = {x, 0.3, 3.3};
    frame.body = {{x, 0.1, 3.2}, {x, -0.5, 3.0}, {x, -1.2, 2.9}};
    motion.frames.push_back(frame);
  }
  return motion;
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

}  // namespace liondance::test
