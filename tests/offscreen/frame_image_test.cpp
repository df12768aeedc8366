// Files: sRGB PNG, EXR half RGBA + float Z, atomic and checked writes,
// identical bytes, reading back; on made-up frames, no GL context (frames
// from the renderer: frame_image_gltest.cpp).

#include "frame_image.h"

#include <sys/mount.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "liondance/base/atomic_file.h"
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

TEST(FrameImageValidity, FilmicToneMap) {
  EXPECT_EQ(filmicToneMap(0.0f), 0.0f);
  EXPECT_EQ(filmicToneMap(-1.0f), 0.0f);
  EXPECT_EQ(filmicToneMap(std::numeric_limits<float>::quiet_NaN()), 0.0f);
  EXPECT_NEAR(filmicToneMap(0.18f), 0.267f,
              1e-3f);  // 0.18 (2.51 0.18 + 0.03) / (0.18 (2.43 0.18 + 0.59) + 0.14)
  EXPECT_NEAR(filmicToneMap(1.0f), 0.804f, 1e-3f);  // 2.54 / 3.16
  EXPECT_EQ(filmicToneMap(1e6f), 1.0f);
  // Monotonic, and highlights roll off below white instead of clipping.
  EXPECT_LT(filmicToneMap(2.0f), filmicToneMap(4.0f));
  EXPECT_LT(toneMappedSrgb8(4.0f, 1.0f), 255);
  EXPECT_EQ(toneMappedSrgb8(0.5f, 2.0f), toneMappedSrgb8(1.0f, 1.0f));
  EXPECT_EQ(toneMappedSrgb8(1.0f, 1.0f), linearToSrgb8(filmicToneMap(1.0f)));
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

/// A frame of smooth made-up colours, with depth.
FramePixels madeUpFrame(int width, int height) {
  FramePixels frame;
  frame.width = width;
  frame.height = height;
  frame.rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  for (std::size_t i = 0; i < frame.rgba.size(); ++i)
    frame.rgba[i] = static_cast<std::uint16_t>(0x3000 + (i * 13) % 4096);
  frame.depth.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0.25f);
  return frame;
}

TEST(FrameImage, ExrStaysLinearPngIsToneMapped) {
  // 0x3400 = 0.25, 0x3C00 = 1, 0x4400 = 4 (half bit patterns), at exposure 1.5.
  FramePixels frame = madeUpFrame(3, 1);
  const std::uint16_t halves[3] = {0x3400, 0x3C00, 0x4400};
  for (std::size_t x = 0; x < 3; ++x)
    for (std::size_t c = 0; c < 3; ++c) frame.rgba[4 * x + c] = halves[x];
  frame.exposure = 1.5f;
  const auto dir = test::scratchDir();
  writeExr(frame, (dir / "f.exr").string());
  writePng(frame, (dir / "f.png").string(), 1);
  const ImageData exr = readImage((dir / "f.exr").string());
  const ImageData png = readImage((dir / "f.png").string());
  for (int x = 0; x < 3; ++x) {
    const float linear = halfToFloat(halves[x]);
    EXPECT_EQ(exr.at(x, 0, 0), linear) << "EXR is the framebuffer, neither exposed nor tone mapped";
    EXPECT_EQ(std::lround(png.at(x, 0, 0) * 255.0f), toneMappedSrgb8(linear, 1.5f));
  }
  // Linear 4 is white in a plain sRGB encoding; tone mapped it keeps detail.
  EXPECT_EQ(linearToSrgb8(4.0f), 255);
  EXPECT_LT(std::lround(png.at(2, 0, 0) * 255.0f), 255);
}

/// The PNG's chunk types in order.
std::vector<std::string> pngChunks(const std::vector<std::uint8_t>& png) {
  std::vector<std::string> chunks;
  for (std::size_t at = 8; at + 8 <= png.size();) {
    const std::size_t length = static_cast<std::size_t>(png[at]) << 24 |
                               static_cast<std::size_t>(png[at + 1]) << 16 |
                               static_cast<std::size_t>(png[at + 2]) << 8 | png[at + 3];
    chunks.emplace_back(reinterpret_cast<const char*>(&png[at + 4]), 4);
    at += 12 + length;
  }
  return chunks;
}

TEST(FrameImageValidity, UnreadableFilesNameThemselves) {
  const auto dir = test::scratchDir();
  auto message = [](const std::string& path) {
    try {
      readImage(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string missing = (dir / "missing.png").string();
  EXPECT_NE(message(missing).find("cannot read " + missing), std::string::npos) << message(missing);
  const std::string text = (dir / "text.png").string();
  std::ofstream(text) << "not an image";
  EXPECT_NE(message(text).find("not a PNG or EXR file"), std::string::npos) << message(text);
  // Cut short: libpng's and OpenEXR's own errors, still naming the file.
  const FramePixels frame = madeUpFrame(32, 16);
  for (const auto& [name, bytes] :
       {std::pair<std::string, std::vector<std::uint8_t>>{"cut.png", encodePng(frame, 1)},
        {"cut.exr", encodeExr(frame)}}) {
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size() / 2));
    EXPECT_EQ(message(path).rfind("cannot read " + path + ": ", 0), 0u) << message(path);
  }
}

TEST(FrameImage, PngIsRgbEightBitWithAnSrgbChunkAndNoTime) {
  const std::vector<std::uint8_t> png = encodePng(madeUpFrame(32, 16), 1);
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png[24], 8);  // IHDR bit depth
  EXPECT_EQ(png[25], 2);  // IHDR colour type: RGB
  const std::vector<std::string> chunks = pngChunks(png);
  EXPECT_EQ(chunks.front(), "IHDR");
  EXPECT_EQ(chunks.back(), "IEND");
  EXPECT_NE(std::find(chunks.begin(), chunks.end(), "sRGB"), chunks.end());
  EXPECT_EQ(std::find(chunks.begin(), chunks.end(), "tIME"), chunks.end());
}

/// CRC-32 (ISO 3309, as PNG uses it), bit by bit: independent of the encoder's.
std::uint32_t crc32Of(const std::uint8_t* data, std::size_t size) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    c ^= data[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}

std::uint32_t bigEndian(const std::vector<std::uint8_t>& b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) << 24 | static_cast<std::uint32_t>(b[at + 1]) << 16 |
         static_cast<std::uint32_t>(b[at + 2]) << 8 | b[at + 3];
}

TEST(FrameImage, PngChunksAreInOrderWithValidChecksums) {
  // 1024x1024 of noise, stored (level 0): about 3 MiB of image stream, so
  // more than one IDAT chunk; and a small frame at the default level.
  FramePixels noise;
  noise.width = noise.height = 1024;
  noise.display.resize(1024 * 1024 * 4);
  std::uint32_t x = 12345;
  for (std::uint8_t& v : noise.display) {
    x = x * 1664525u + 1013904223u;
    v = static_cast<std::uint8_t>(x >> 24);
  }
  for (const auto& [frame, level] : {std::pair<FramePixels, int>{noise, 0}, {madeUpFrame(32, 16), 1}}) {
    const std::vector<std::uint8_t> png = encodePng(frame, level);
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(std::vector<std::uint8_t>(png.begin(), png.begin() + 8),
              (std::vector<std::uint8_t>{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'}));
    std::vector<std::string> types;
    std::size_t at = 8;
    while (at + 12 <= png.size()) {
      const std::size_t length = bigEndian(png, at);
      ASSERT_LE(at + 12 + length, png.size());
      types.emplace_back(reinterpret_cast<const char*>(&png[at + 4]), 4);
      EXPECT_EQ(bigEndian(png, at + 8 + length), crc32Of(&png[at + 4], 4 + length)) << types.back();
      at += 12 + length;
    }
    EXPECT_EQ(at, png.size());  // nothing after IEND
    ASSERT_GE(types.size(), 6u);
    EXPECT_EQ(std::vector<std::string>(types.begin(), types.begin() + 4),
              (std::vector<std::string>{"IHDR", "gAMA", "sRGB", "cHRM"}));
    EXPECT_EQ(types.back(), "IEND");
    const auto idat = static_cast<std::size_t>(std::count(types.begin(), types.end(), "IDAT"));
    EXPECT_EQ(idat, types.size() - 5);
    if (level == 0) {
      EXPECT_GE(idat, 3u);  // split at 1 MiB
    }
    EXPECT_EQ(encodePng(frame, level), png);  // the same bytes again
  }
  // And they decode to the pixels (noise: no filter or compression can hide an error).
  const auto dir = test::scratchDir();
  writePng(noise, (dir / "noise.png").string(), 0);
  const ImageData image = readImage((dir / "noise.png").string());
  ASSERT_EQ(image.width, 1024);
  for (int y : {0, 1, 511, 1023})
    for (int xx : {0, 1, 700, 1023})
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(image.at(xx, y, c) * 255.0f,
                    displayToSrgb8()[noise.display[4 * ((1023 - y) * 1024 + xx) + c]], 1e-3)
            << xx << "," << y << "," << c;
}

TEST(FrameImage, ExrBytesDependOnThePixelsAlone) {
  const FramePixels frame = madeUpFrame(40, 24);
  const std::vector<std::uint8_t> a = encodeExr(frame), b = encodeExr(frame);
  EXPECT_EQ(a, b);
  const std::string bytes(a.begin(), a.end());
  for (const char* stamp : {"capDate", "utcOffset", "DateTime", "software"})
    EXPECT_EQ(bytes.find(stamp), std::string::npos) << stamp;
  const auto dir = test::scratchDir();
  writeExr(frame, (dir / "f.exr").string());
  EXPECT_EQ(test::readBytes(dir / "f.exr"), bytes);
  const ImageData image = readImage((dir / "f.exr").string());
  ASSERT_EQ(image.channels, (std::vector<std::string>{"R", "G", "B", "A", "Z"}));
  // Top-left in the file is the last GL row.
  EXPECT_EQ(image.at(3, 0, 1), halfToFloat(frame.rgba[4 * (23 * 40 + 3) + 1]));
  EXPECT_EQ(image.at(3, 0, 4), cameraDistance(frame)[23 * 40 + 3]);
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

/// A 200 KiB tmpfs mounted for one test (needs root); empty() when mounting
/// is not allowed here.
class TinyFileSystem {
 public:
  explicit TinyFileSystem(const std::filesystem::path& dir) : dir_(dir) {
    std::filesystem::create_directories(dir);
    if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=200k") == 0)
      mounted_ = true;
    else
      error_ = std::strerror(errno);
  }
  ~TinyFileSystem() {
    if (mounted_) ::umount(dir_.c_str());
  }
  TinyFileSystem(const TinyFileSystem&) = delete;
  TinyFileSystem& operator=(const TinyFileSystem&) = delete;
  bool mounted() const { return mounted_; }
  const std::string& error() const { return error_; }

 private:
  std::filesystem::path dir_;
  bool mounted_ = false;
  std::string error_;
};

TEST(FrameImage, FullDiskFailsNamingTheFileAndLeavesNothing) {
  const auto dir = test::scratchDir() / "full";
  const TinyFileSystem disk(dir);
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a 200 KiB tmpfs here (needs root): " << disk.error();
  // 256x256 uncompressed is 768 KiB of pixels: the write runs out of space
  // part-way.
  const FramePixels frame = madeUpFrame(256, 256);
  const std::string path = (dir / "big.exr").string();
  try {
    writeExr(frame, path, ExrCompression::kNone);
    FAIL() << "a 768 KiB file fit in 200 KiB";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + path + ": " + std::strerror(ENOSPC));
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << "a partial or empty file was left";
  // The space was given back: a small file still fits.
  writePng(madeUpFrame(16, 16), (dir / "small.png").string(), 1);
  EXPECT_TRUE(std::filesystem::exists(dir / "small.png"));
  EXPECT_TRUE(test::leftoverTemporaries(dir).empty());
}

}  // namespace
}  // namespace liondance
