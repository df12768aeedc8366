// Files: sRGB PNG, EXR half RGBA + float Z, atomic writes; on made-up
// frames, no GL context (frames from the renderer: frame_image_gltest.cpp).

#include "liondance/offscreen/frame_image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "liondance/base/input_error.h"
#include "test_support.h"

namespace liondance {
namespace {

TEST(FrameImageValidity, SrgbEncoding) {
  EXPECT_EQ(linearToSrgb8(0.0f), 0);
  EXPECT_EQ(linearToSrgb8(-1.0f), 0);
  EXPECT_EQ(linearToSrgb8(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(linearToSrgb8(1.0f), 255);
  EXPECT_EQ(linearToSrgb8(7.0f), 255);
  EXPECT_EQ(linearToSrgb8(0.5f), 188);   // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354
  EXPECT_EQ(linearToSrgb8(0.18f), 118);  // middle grey
  EXPECT_EQ(linearToSrgb8(0.002f), 7);   // linear toe: 12.92 * 0.002 * 255 = 6.6
}

TEST(FrameImageValidity, HalfDecoding) {
  EXPECT_EQ(halfToFloat(0x0000), 0.0f);
  EXPECT_EQ(halfToFloat(0x3C00), 1.0f);
  EXPECT_EQ(halfToFloat(0xC000), -2.0f);
  EXPECT_EQ(halfToFloat(0x3555), 0.333251953125f);
  EXPECT_EQ(halfToFloat(0x7BFF), 65504.0f);
  EXPECT_EQ(halfToFloat(0x0001), std::ldexp(1.0f, -24));
  EXPECT_TRUE(std::isinf(halfToFloat(0x7C00)));
  EXPECT_TRUE(std::isnan(halfToFloat(0x7E00)));
}

TEST(FrameImage, CompressionLevelChangesSizeNotPixels) {
  FramePixels frame;
  frame.width = 64;
  frame.height = 32;
  frame.rgba.resize(64 * 32 * 4);
  for (std::size_t i = 0; i < frame.rgba.size(); ++i)
    frame.rgba[i] = static_cast<std::uint16_t>(0x3000 + (i * 7) % 2048);
  const auto dir = test::scratchDir();
  writePng(frame, (dir / "fast.png").string(), 1);
  writePng(frame, (dir / "small.png").string(), 9);
  writePng(frame, (dir / "none.png").string(), 0);
  EXPECT_GT(std::filesystem::file_size(dir / "none.png"), std::filesystem::file_size(dir / "small.png"));
  EXPECT_EQ(readImage((dir / "fast.png").string()).pixels, readImage((dir / "small.png").string()).pixels);
}

TEST(FrameImage, EveryExrCompressionKeepsThePixels) {
  FramePixels frame;
  frame.width = 32;
  frame.height = 16;
  frame.rgba.resize(32 * 16 * 4);
  for (std::size_t i = 0; i < frame.rgba.size(); ++i)
    frame.rgba[i] = static_cast<std::uint16_t>(0x3000 + (i * 13) % 4096);
  frame.depth.assign(32 * 16, 0.25f);
  const auto dir = test::scratchDir();
  std::vector<float> reference;
  for (const char* name : {"zip", "none", "rle", "piz"}) {
    const std::string path = (dir / (std::string(name) + ".exr")).string();
    writeExr(frame, path, parseExrCompression(name, "--exr-compression"));
    const ImageData image = readImage(path);
    if (reference.empty()) reference = image.pixels;
    EXPECT_EQ(image.pixels, reference) << name;
  }
  EXPECT_THROW(parseExrCompression("lzw", "--exr-compression"), InputError);
}

TEST(FrameImage, FailedWriteLeavesNoFile) {
  FramePixels frame;
  frame.width = 16;
  frame.height = 16;
  frame.rgba.assign(16 * 16 * 4, 0x3C00);
  frame.depth.assign(16 * 16, 0.5f);
  const auto dir = test::scratchDir();
  // The target name is taken by a directory: the rename fails after the
  // whole temporary was written, and the temporary must go.
  std::filesystem::create_directories(dir / "taken.png" / "x");
  std::filesystem::create_directories(dir / "taken.exr" / "x");
  EXPECT_THROW(writePng(frame, (dir / "taken.png").string(), 1), std::runtime_error);
  EXPECT_THROW(writeExr(frame, (dir / "taken.exr").string()), std::runtime_error);
  EXPECT_THROW(writePng(frame, (dir / "no" / "such" / "dir.png").string(), 1), std::runtime_error);
  EXPECT_TRUE(test::leftoverTemporaries(dir).empty());
}

}  // namespace
}  // namespace liondance
