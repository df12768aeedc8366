// Regression images: the tiny scene (still), the made-up sliding lion and three shots of the demo
// (scenes/travel.json as the program plans and animates it, through the side, front and top camera
// presets at 640x360) against the reviewed reference set "offscreen" (tests/reference/offscreen, listed
// in tests/reference/manifest.json, whose thresholds every reference check shares). A failing run writes
// the actual image and a diff (|actual - reference|, x8) under the build tree's
// offscreen_reference_failures/. To accept reviewed images as the new references, run
// tests/reference/accept.sh offscreen.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "frame_image.h"
#include "liondance/offscreen/render_job.h"
#include "test_support.h"

namespace liondance {
namespace {

const std::filesystem::path kReferenceDir = LIONDANCE_OFFSCREEN_REFERENCE_DIR;
const std::filesystem::path kFailureDir = LIONDANCE_OFFSCREEN_FAILURE_DIR;

// The same llvmpipe gives identical pixels (OSMesa and EGL included); the
// thresholds (tests/reference/manifest.json's, as the golden frames' check
// reads them) leave room for another Mesa/LLVM release moving edge pixels: at
// most 0.5 % of the pixels may have a channel differing by more than 8/255,
// and the mean absolute difference over all channel values must stay under
// 0.5/255. A lighting, camera or geometry change moves far more than that.
constexpr double kLargeDifference = LIONDANCE_REFERENCE_LARGE_DIFFERENCE / 255.0;
constexpr double kMaxLargeFraction = LIONDANCE_REFERENCE_MAX_LARGE_PERCENT / 100.0;
constexpr double kMaxMeanDifference = LIONDANCE_REFERENCE_MAX_MEAN_DIFFERENCE / 255.0;

void compareWithReference(const std::filesystem::path& actual_path, const std::string& name) {
  const std::filesystem::path reference_path = kReferenceDir / name;
  if (const char* accept = std::getenv("LIONDANCE_ACCEPT_REFERENCES"); accept && std::string(accept) == "1") {
    std::filesystem::create_directories(kReferenceDir);
    std::filesystem::copy_file(actual_path, reference_path,
                               std::filesystem::copy_options::overwrite_existing);
    GTEST_SKIP() << "accepted " << reference_path;
  }
  ASSERT_TRUE(std::filesystem::exists(reference_path))
      << reference_path << " is missing: run tests/reference/accept.sh offscreen";
  const ImageData actual = readImage(actual_path.string());
  const ImageData reference = readImage(reference_path.string());
  ASSERT_EQ(actual.width, reference.width);
  ASSERT_EQ(actual.height, reference.height);
  ASSERT_EQ(actual.channels.size(), reference.channels.size());
  double sum = 0.0;
  std::size_t large = 0;  // pixels with a channel over kLargeDifference
  std::size_t counted_pixel = SIZE_MAX;
  FramePixels diff;
  diff.width = actual.width;
  diff.height = actual.height;
  diff.rgba.assign(static_cast<std::size_t>(actual.width) * static_cast<std::size_t>(actual.height) * 4,
                   0x3C00);
  const std::size_t channels = actual.channels.size();
  for (std::size_t i = 0; i < actual.pixels.size(); ++i) {
    const double d = std::abs(static_cast<double>(actual.pixels[i]) - reference.pixels[i]);
    sum += d;
    // Diff image rows bottom-up, as FramePixels keeps them; 0x3C00 = 1.0.
    const std::size_t pixel = i / channels, c = i % channels;
    if (d > kLargeDifference && counted_pixel != pixel) {
      ++large;
      counted_pixel = pixel;
    }
    const std::size_t x = pixel % static_cast<std::size_t>(actual.width),
                      y = static_cast<std::size_t>(actual.height) - 1 -
                          pixel / static_cast<std::size_t>(actual.width);
    if (c < 3) {
      const double v = std::min(1.0, 8.0 * d);
      // Half of v for v in [0, 1]: good enough through float -> half by hand.
      const float f = static_cast<float>(v);
      std::uint32_t bits;
      std::memcpy(&bits, &f, 4);
      const int exponent = static_cast<int>((bits >> 23) & 0xFF) - 127 + 15;
      std::uint16_t half = 0;
      if (f > 0.0f && exponent > 0)
        half =
            static_cast<std::uint16_t>(static_cast<std::uint32_t>(exponent) << 10 | ((bits >> 13) & 0x3FFu));
      diff.rgba[(y * static_cast<std::size_t>(actual.width) + x) * 4 + c] = half;
    }
  }
  const double mean = sum / static_cast<double>(actual.pixels.size());
  const double large_fraction =
      static_cast<double>(large) / static_cast<double>(actual.pixels.size() / channels);
  const bool ok = mean <= kMaxMeanDifference && large_fraction <= kMaxLargeFraction;
  if (!ok) {
    std::filesystem::create_directories(kFailureDir);
    std::filesystem::copy_file(actual_path, kFailureDir / name,
                               std::filesystem::copy_options::overwrite_existing);
    writePng(diff, (kFailureDir / ("diff_" + name)).string(), 1);
  }
  EXPECT_LE(mean, kMaxMeanDifference) << name << ": see " << kFailureDir;
  EXPECT_LE(large_fraction, kMaxLargeFraction) << name << ": see " << kFailureDir;
}

class ReferenceOnBackend : public ::testing::TestWithParam<Backend> {};

TEST_P(ReferenceOnBackend, TinyStill) {
  const auto dir = test::scratchDir();
  RenderOptions o;
  o.context.backend = GetParam();
  o.output = dir.string();
  renderSequence(test::tinyScene(), nullptr, o, nullptr);
  compareWithReference(dir / "frame_0000.png", "tiny_still.png");
}

INSTANTIATE_TEST_SUITE_P(Offscreen, ReferenceOnBackend, ::testing::ValuesIn(test::cpuBackends()),
                         test::backendName);

TEST(Reference, SlidingLionLastFrame) {
  // Dancers, lion head and cloth from a made-up motion (not the animator's,
  // so that animation changes do not move this picture).
  const auto dir = test::scratchDir();
  const Motion motion = test::slidingLion();
  RenderOptions o;
  o.context.backend = Backend::kEgl;
  o.output = dir.string();
  o.frames = "2";
  Scene scene = test::tinyScene();
  scene.render["camera"] = {{"mode", "fixed"}, {"eye", {3, -7, 4}}, {"target", {0.3, 0, 2}}, {"fov_deg", 40}};
  renderSequence(scene, &motion, o, nullptr);
  compareWithReference(dir / "frame_0002.png", "sliding_lion_0002.png");
}

// The demo through the framing presets: frames picked where the lion is mid-move
// and its head, cloth and both dancers' legs show (the look of the whole
// pipeline: plans, motion, meshes, light). A change to the planner, animator
// or look moves these on purpose; re-accept them with tests/reference/accept.sh offscreen.
struct DemoShot {
  CameraMode camera;
  int frame;
};

class DemoReference : public ::testing::TestWithParam<DemoShot> {};

TEST_P(DemoReference, Frame) {
  const DemoShot shot = GetParam();
  const auto dir = test::scratchDir();
  const Motion& motion = test::demoMotion();
  ASSERT_LT(static_cast<std::size_t>(shot.frame), motion.frames.size());
  RenderOptions o;
  o.context.backend = Backend::kEgl;
  o.output = dir.string();
  o.frames = std::to_string(shot.frame);
  o.render.width = 640;
  o.render.height = 360;
  o.render.camera = shot.camera;
  renderSequence(test::demoScene(), &motion, o, nullptr);
  char frame[32];
  std::snprintf(frame, sizeof frame, "frame_%04d.png", shot.frame);
  compareWithReference(dir / frame, std::string("demo_") + toString(shot.camera) + ".png");
}

INSTANTIATE_TEST_SUITE_P(Offscreen, DemoReference,
                         ::testing::Values(DemoShot{CameraMode::kSide, 160}, DemoShot{CameraMode::kFront, 40},
                                           DemoShot{CameraMode::kTop, 110}),
                         [](const ::testing::TestParamInfo<DemoShot>& shot) {
                           return std::string(toString(shot.param.camera));
                         });

}  // namespace
}  // namespace liondance
