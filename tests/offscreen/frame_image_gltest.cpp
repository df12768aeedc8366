// Files from rendered frames on each CPU back end: EXR channels and camera
// distance, PNG sRGB values, identical bytes for identical frames. (The
// encoders on made-up frames, without a GL context: frame_image_test.cpp.)

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "frame_image.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/offscreen/scene_view.h"
#include "test_support.h"

namespace liondance {
namespace {

/// The tiny scene drawn once on `backend`.
FramePixels tinyFrame(Backend backend) {
  ContextRequest request;
  request.backend = backend;
  std::unique_ptr<GlContext> context = createContext(request);
  const Scene scene = test::tinyScene();
  const RenderSettings settings = parseRenderSettings(scene);
  FramePixels pixels;
  FrameRenderer renderer(*context, settings.width, settings.height, settings.samples);
  const SceneModels models = loadSceneModels(renderer, settings.assets);
  renderer.render(buildFrame(scene, settings, models, nullptr, cameraTrack(settings, nullptr)[0]), true,
                  pixels);
  return pixels;
}

class FilesOnBackend : public ::testing::TestWithParam<Backend> {};

TEST_P(FilesOnBackend, ExrHasHalfRgbaAndFloatCameraDistance) {
  const FramePixels frame = tinyFrame(GetParam());
  const auto dir = test::scratchDir();
  const std::string path = (dir / "f.exr").string();
  writeExr(frame, path);
  const ImageData image = readImage(path);
  ASSERT_EQ(image.width, 160);
  ASSERT_EQ(image.height, 90);
  ASSERT_EQ(image.channels, (std::vector<std::string>{"R", "G", "B", "A", "Z"}));
  const std::vector<float> distance = cameraDistance(frame);
  // Top-left in the file is the last GL row; compare a few pixels exactly.
  for (int y : {0, 45, 89})
    for (int x : {0, 80, 159}) {
      const std::size_t gl = static_cast<std::size_t>(89 - y) * 160 + static_cast<std::size_t>(x);
      EXPECT_EQ(image.at(x, y, 0), halfToFloat(frame.rgba[4 * gl]));
      EXPECT_EQ(image.at(x, y, 3), 1.0f);
      EXPECT_EQ(image.at(x, y, 4), distance[gl]);
    }
  EXPECT_TRUE(std::isinf(image.at(80, 0, 4)));  // sky
  EXPECT_TRUE(test::leftoverTemporaries(dir).empty());
}

TEST_P(FilesOnBackend, PngIsEightBitSrgbOfTheToneMappedFrame) {
  const FramePixels frame = tinyFrame(GetParam());
  const auto dir = test::scratchDir();
  const std::string path = (dir / "f.png").string();
  writePng(frame, path, 1);
  const ImageData image = readImage(path);
  ASSERT_EQ(image.channels.size(), 3u);
  for (int y : {0, 45, 89})
    for (int x : {0, 80, 159}) {
      const std::size_t gl = static_cast<std::size_t>(89 - y) * 160 + static_cast<std::size_t>(x);
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(
            std::lround(image.at(x, y, c) * 255.0f),
            toneMappedSrgb8(halfToFloat(frame.rgba[4 * gl + static_cast<std::size_t>(c)]), frame.exposure));
    }
}

TEST_P(FilesOnBackend, SameFrameSameBytes) {
  const auto dir = test::scratchDir();
  const FramePixels a = tinyFrame(GetParam());
  const FramePixels b = tinyFrame(GetParam());
  writePng(a, (dir / "a.png").string(), 1);
  writePng(b, (dir / "b.png").string(), 1);
  writeExr(a, (dir / "a.exr").string());
  writeExr(b, (dir / "b.exr").string());
  EXPECT_EQ(test::readBytes(dir / "a.png"), test::readBytes(dir / "b.png"));
  EXPECT_EQ(test::readBytes(dir / "a.exr"), test::readBytes(dir / "b.exr"));
}

INSTANTIATE_TEST_SUITE_P(Offscreen, FilesOnBackend, ::testing::ValuesIn(test::cpuBackends()),
                         test::backendName);

}  // namespace
}  // namespace liondance
