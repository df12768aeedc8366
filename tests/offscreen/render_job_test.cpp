// Whole sequences: every frame written under its name, frame ranges, the
// follow camera, bad assets named.

#include "liondance/offscreen/render_job.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "default_assets.h"
#include "frame_image.h"
#include "liondance/animator/animator.h"
#include "liondance/base/input_error.h"
#include "liondance/planner/search.h"
#include "test_support.h"

namespace liondance {
namespace {

RenderOptions options(const std::filesystem::path& output) {
  RenderOptions o;
  o.context.backend = Backend::kEgl;
  o.output = output.string();
  o.encode_threads = 2;
  return o;
}

TEST(RenderJobValidity, OptionsAndAssets) {
  const auto dir = test::scratchDir();
  RenderOptions o = options(dir);
  o.png_compression = 10;
  EXPECT_THROW(renderSequence(test::tinyScene(), nullptr, o, nullptr), InputError);
  o = options(dir);
  o.frames = "5";  // a still has one frame
  EXPECT_THROW(renderSequence(test::tinyScene(), nullptr, o, nullptr), InputError);
  Scene scene = test::tinyScene();
  scene.file = (dir / "tiny.json").string();
  scene.render["assets"] = {{"pole", "missing.glb"}};
  try {
    renderSequence(scene, nullptr, options(dir), nullptr);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir / "missing.glb").string());
  }
}

/// Pixels of a PNG whose green is more than twice its red and blue.
int greenPixels(const std::string& path) {
  const ImageData image = readImage(path);
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y, 1) > 2.0f * image.at(x, y, 0) && image.at(x, y, 1) > 2.0f * image.at(x, y, 2)) ++n;
  return n;
}

TEST(RenderJob, SceneMayNameItsOwnMeshes) {
  const auto dir = test::scratchDir();
  Model green = defaultAssets()[1].make();  // the pole, with a green plate
  ASSERT_EQ(green.parts.back().name, "plate");
  green.parts.back().base_color = {0.0f, 0.8f, 0.0f, 1.0f};
  std::filesystem::create_directories(dir / "meshes");
  saveModel((dir / "meshes" / "green_pole.glb").string(), green);
  Scene scene = test::tinyScene();
  renderSequence(scene, nullptr, options(dir / "default"), nullptr);
  scene.file = (dir / "tiny.json").string();
  scene.render["assets"] = {{"pole", "meshes/green_pole.glb"}};  // relative to the scene file
  renderSequence(scene, nullptr, options(dir / "green"), nullptr);
  EXPECT_EQ(greenPixels((dir / "default" / "frame_0000.png").string()), 0);
  EXPECT_GT(greenPixels((dir / "green" / "frame_0000.png").string()), 20);
}

TEST(RenderJob, WritesEveryFrameUnderItsName) {
  const auto dir = test::scratchDir();
  const Motion motion = test::slidingLion();
  RenderOptions o = options(dir / "seq" / "lion_###.png");
  o.formats = {ImageFormat::kPng, ImageFormat::kExr};
  std::ostringstream log;
  const RenderReport report = renderSequence(test::tinyScene(), &motion, o, &log);
  EXPECT_EQ(report.frames, 3);
  EXPECT_EQ(report.backend, "egl-surfaceless");
  EXPECT_NE(log.str().find("backend: egl-surfaceless (llvmpipe"), std::string::npos) << log.str();
  for (const char* name : {"lion_000.png", "lion_001.png", "lion_002.png", "lion_000.exr", "lion_002.exr"})
    EXPECT_TRUE(std::filesystem::exists(dir / "seq" / name)) << name;
  EXPECT_EQ(report.files.size(), 6u);
  EXPECT_GT(report.triangles, 1000u);
  EXPECT_TRUE(test::leftoverTemporaries(dir).empty());
  // The lion moves, so the frames differ.
  EXPECT_NE(test::readBytes(dir / "seq" / "lion_000.png"), test::readBytes(dir / "seq" / "lion_002.png"));
}

TEST(RenderJob, FrameRangeAndFollowCamera) {
  const auto dir = test::scratchDir();
  const Motion motion = test::slidingLion();
  Scene scene = test::tinyScene();
  scene.render["camera"] = {{"mode", "follow"}, {"offset", {0, -5, 2}}};
  RenderOptions o = options(dir);
  o.frames = "1-2";
  const RenderReport report = renderSequence(scene, &motion, o, nullptr);
  EXPECT_EQ(report.frames, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "frame_0000.png"));
  ASSERT_TRUE(std::filesystem::exists(dir / "frame_0002.png"));
  // The camera moves with the lion: the lion's head stays where it was in
  // the picture while the poles shift, so the frames differ.
  EXPECT_NE(test::readBytes(dir / "frame_0001.png"), test::readBytes(dir / "frame_0002.png"));
}

// A frame's camera depends only on the motion: frame 40 rendered alone is
// byte for byte frame 40 of a 0-40 run (shards and --frames agree).
TEST(RenderJob, FramingCameraIsTheSameWhicheverFramesRender) {
  const Scene scene = loadScene(std::string(LIONDANCE_SCENES_DIR) + "/default.json");
  const Motion motion = animate(scene, planScene(scene), parseAnimationSettings(scene));
  const auto dir = test::scratchDir();
  for (const char* mode : {"follow", "side"}) {
    RenderOptions o = options(dir / mode / "alone");
    o.render.width = 64;
    o.render.height = 36;
    o.render.camera = parseName(kCameraModeNames, mode, "", "--camera");
    o.frames = "40";
    renderSequence(scene, &motion, o, nullptr);
    o.output = (dir / mode / "all").string();
    o.frames = "0-40";
    renderSequence(scene, &motion, o, nullptr);
    EXPECT_EQ(test::readBytes(dir / mode / "alone" / "frame_0040.png"),
              test::readBytes(dir / mode / "all" / "frame_0040.png"))
        << mode;
  }
}

}  // namespace
}  // namespace liondance
