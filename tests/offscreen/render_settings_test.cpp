// The render section: defaults, ranges and errors naming file and pointer.

#include "liondance/offscreen/render_settings.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "liondance/base/input_error.h"
#include "test_support.h"

namespace liondance {
namespace {

Scene withRender(const std::string& json) {
  Scene scene = test::tinyScene();
  scene.file = "scenes/tiny.json";
  scene.render = nlohmann::json::parse(json);
  return scene;
}

std::string errorPointer(const std::string& json) {
  try {
    parseRenderSettings(withRender(json));
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "scenes/tiny.json");
    return e.pointer();
  }
  return "(no error)";
}

TEST(RenderSettingsValidity, ErrorsNameTheField) {
  struct Case {
    const char* json;
    const char* pointer;
  };
  const Case cases[] = {
      {R"({"width": 8})", "/render/width"},
      {R"({"height": 100000})", "/render/height"},
      {R"({"samples": 3})", "/render/samples"},
      {R"({"samples": 0})", "/render/samples"},
      {R"({"camera": {"mode": "crane"}})", "/render/camera/mode"},
      {R"({"camera": {"fov_deg": 0}})", "/render/camera/fov_deg"},
      {R"({"camera": {"near": 1, "far": 0.5}})", "/render/camera/far"},
      {R"({"camera": {"eye": [0, 0, 1], "target": [0, 0, 1]}})", "/render/camera/eye"},
      {R"({"camera": {"eye": [0, 0]}})", "/render/camera/eye"},
      {R"({"light": {"color": [1, -1, 1]}})", "/render/light/color"},
      {R"({"light": {"direction": [0, 0, 0]}})", "/render/light/direction"},
      {R"({"light": {"shadow_map_size": 100}})", "/render/light/shadow_map_size"},
      {R"({"light": {"exposure": 0}})", "/render/light/exposure"},
      {R"({"light": {"shadows": 1}})", "/render/light/shadows"},
      {R"({"light": {"zenith": [0, -1, 0]}})", "/render/light/zenith"},
      {R"({"widht": 100})", "/render/widht"},
      {R"({"camera": {"fov": 30}})", "/render/camera/fov"},
      {R"({"assets": {"poles": "x.glb"}})", "/render/assets/poles"},
  };
  for (const Case& c : cases) EXPECT_EQ(errorPointer(c.json), c.pointer) << c.json;
}

TEST(RenderSettings, DefaultsLookAtThePoles) {
  const RenderSettings s = parseRenderSettings(withRender("{}"));
  EXPECT_EQ(s.width, 1280);
  EXPECT_EQ(s.height, 720);
  EXPECT_EQ(s.samples, 4);
  EXPECT_EQ(s.camera.mode, CameraMode::kFixed);
  // Layout spans x -0.4..2.3, y -0.4..1.3; mean height 1.25.
  EXPECT_NEAR(s.camera.target.x, 0.95, 1e-9);
  EXPECT_NEAR(s.camera.target.y, 0.45, 1e-9);
  EXPECT_NEAR(s.camera.target.z, 1.25, 1e-9);
  EXPECT_LT(s.camera.eye.y, s.camera.target.y);
  EXPECT_GT(s.camera.eye.z, s.camera.target.z);
}

TEST(RenderSettings, ReadsEveryField) {
  const RenderSettings s = parseRenderSettings(withRender(R"({
    "width": 320, "height": 200, "samples": 2, "ground_margin": 1,
    "camera": {"mode": "orbit", "fov_deg": 60, "near": 0.1, "far": 50, "target": [1, 2, 3],
               "radius": 5, "height": 2, "period": 4, "start_angle_deg": 0},
    "light": {"direction": [0, 0, 2], "color": [1, 2, 3], "ambient": [0.1, 0.1, 0.1], "background": [0, 0, 0],
              "ground": [0.3, 0.2, 0.1], "zenith": [0, 0, 1], "shadows": false, "shadow_map_size": 1024,
              "exposure": 0.8},
    "assets": {"pole": "meshes/pole.glb", "ground": "/abs/ground.glb"}})"));
  EXPECT_EQ(s.width, 320);
  EXPECT_EQ(s.samples, 2);
  EXPECT_EQ(s.camera.mode, CameraMode::kOrbit);
  EXPECT_DOUBLE_EQ(s.camera.fov_deg, 60.0);
  EXPECT_DOUBLE_EQ(s.camera.period, 4.0);
  EXPECT_DOUBLE_EQ(s.light.direction.z, 1.0);  // normalised
  EXPECT_DOUBLE_EQ(s.light.ground.x, 0.3);
  EXPECT_DOUBLE_EQ(s.light.zenith.z, 1.0);
  EXPECT_FALSE(s.light.shadows);
  EXPECT_EQ(s.light.shadow_map_size, 1024);
  EXPECT_DOUBLE_EQ(s.light.exposure, 0.8);
  EXPECT_EQ(s.assets.pole, "scenes/meshes/pole.glb");  // relative to the scene file
  EXPECT_EQ(s.assets.ground, "/abs/ground.glb");
  EXPECT_NE(s.assets.bone.find("bone.glb"), std::string::npos);
  EXPECT_EQ(s.assets.body_material, "");  // none: the body's own material
}

TEST(RenderSettings, BodyMaterialIsAnAssetLikeTheMeshes) {
  const RenderSettings s = parseRenderSettings(withRender(R"({"assets": {"body_material": "silk.glb"}})"));
  EXPECT_EQ(s.assets.body_material, "scenes/silk.glb");
  EXPECT_EQ(renderSettingsToJson(s)["assets"], nlohmann::json({{"body_material", "scenes/silk.glb"}}));
  EXPECT_EQ(renderSettingsToJson(parseRenderSettings(withRender("{}")))["assets"], nlohmann::json::object());
}

TEST(RenderSettingsConfinement, SceneAssetsStayInTheScenesFolderOrAnAssetsRoot) {
  const auto dir = test::scratchDir();
  std::filesystem::create_directories(dir / "scenes" / "meshes");
  std::filesystem::create_directories(dir / "library");
  std::filesystem::create_directory_symlink(dir / "library", dir / "scenes" / "lib_link");
  auto scene = [&](const std::string& assets) {
    Scene s = test::tinyScene();
    s.file = (dir / "scenes" / "tiny.json").string();
    s.render = nlohmann::json::parse(R"({"assets": )" + assets + "}");
    return s;
  };
  auto error = [&](const Scene& s, const std::vector<std::string>& roots) -> std::string {
    try {
      confineSceneAssets(s, parseRenderSettings(s), roots);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), s.file);
      return e.pointer() + ": " + e.reason();
    }
    return "";
  };
  const std::string library = (dir / "library").string();
  EXPECT_EQ(error(scene(R"({"pole": "meshes/pole.glb", "lion_head": "meshes/../head.glb"})"), {}), "");
  EXPECT_EQ(error(scene("{}"), {}), "");  // the shipped defaults are not the scene's
  const std::string escape = error(scene(R"({"lion_head": "../library/head.glb"})"), {});
  EXPECT_NE(escape.find("/render/assets/lion_head: \"../library/head.glb\" resolves to " + library +
                        "/head.glb, outside the scene's folder"),
            std::string::npos)
      << escape;
  EXPECT_NE(escape.find("assets_roots"), std::string::npos);
  EXPECT_NE(
      error(scene(R"({"body_material": "lib_link/silk.glb"})"), {}).find("/render/assets/body_material"),
      std::string::npos);
  EXPECT_NE(error(scene(R"({"ground": ")" + library + R"(/ground.glb"})"), {}).find("/render/assets/ground"),
            std::string::npos);
  // An assets root holds them, however they are written.
  EXPECT_EQ(
      error(
          scene(R"({"lion_head": "../library/head.glb", "body_material": "lib_link/silk.glb", "ground": ")" +
                library + R"(/ground.glb"})"),
          {library}),
      "");
  EXPECT_NE(error(scene(R"({"lion_head": "../../head.glb"})"), {library})
                .find("outside every folder of assets_roots"),
            std::string::npos);
}

}  // namespace
}  // namespace liondance
