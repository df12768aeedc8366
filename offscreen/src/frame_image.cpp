#include "liondance/offscreen/frame_image.h"

#include <OpenImageIO/imageio.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "liondance/base/atomic_file.h"
#include "liondance/base/input_error.h"

namespace liondance {

namespace {

/// half -> 8-bit sRGB for every half bit pattern: one lookup per channel.
const std::array<std::uint8_t, 65536>& srgbTable() {
  static const std::array<std::uint8_t, 65536> table = [] {
    std::array<std::uint8_t, 65536> t{};
    for (std::uint32_t h = 0; h < 65536; ++h)
      t[h] = linearToSrgb8(halfToFloat(static_cast<std::uint16_t>(h)));
    return t;
  }();
  return table;
}

/// Opens `path` for writing or throws naming it and OIIO's error.
std::unique_ptr<OIIO::ImageOutput> openOutput(const std::string& path, const OIIO::ImageSpec& spec) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw std::runtime_error("cannot write " + path + ": " + OIIO::geterror());
  if (!out->open(path, spec)) throw std::runtime_error("cannot write " + path + ": " + out->geterror());
  return out;
}

/// Writes through a temporary file; the temporary is removed on failure.
template <typename Write>
void writeAtomically(const std::string& path, Write&& write) {
  const std::string temporary = temporaryPathFor(path);
  try {
    write(temporary);
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
  commitTemporary(temporary, path);
}

}  // namespace

float halfToFloat(std::uint16_t half) {
  const std::uint32_t sign = (half & 0x8000u) << 16;
  const std::uint32_t exponent = (half >> 10) & 0x1Fu;
  std::uint32_t mantissa = half & 0x3FFu;
  std::uint32_t bits;
  if (exponent == 0) {
    if (mantissa == 0) {
      bits = sign;
    } else {  // subnormal: normalise
      int e = -1;
      do {
        ++e;
        mantissa <<= 1;
      } while ((mantissa & 0x400u) == 0);
      bits = sign | static_cast<std::uint32_t>(127 - 15 - e) << 23 | (mantissa & 0x3FFu) << 13;
    }
  } else if (exponent == 31) {
    bits = sign | 0x7F800000u | mantissa << 13;
  } else {
    bits = sign | (exponent + 127 - 15) << 23 | mantissa << 13;
  }
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

std::uint8_t linearToSrgb8(float linear) {
  if (!(linear > 0.0f)) return 0;  // also NaN
  if (linear >= 1.0f) return 255;
  const double s =
      linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(static_cast<double>(linear), 1.0 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(s * 255.0));
}

std::vector<float> cameraDistance(const FramePixels& frame) {
  const std::size_t w = static_cast<std::size_t>(frame.width), h = static_cast<std::size_t>(frame.height);
  if (frame.depth.size() != w * h) throw std::logic_error("cameraDistance: the frame has no depth");
  std::vector<float> out(w * h);
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const float d = frame.depth[y * w + x];
      if (d >= 1.0f) {
        out[y * w + x] = std::numeric_limits<float>::infinity();
        continue;
      }
      const glm::dvec4 clip(2.0 * (static_cast<double>(x) + 0.5) / static_cast<double>(w) - 1.0,
                            2.0 * (static_cast<double>(y) + 0.5) / static_cast<double>(h) - 1.0,
                            2.0 * d - 1.0, 1.0);
      const glm::dvec4 eye = frame.inverse_projection * clip;
      out[y * w + x] = static_cast<float>(glm::length(glm::dvec3(eye) / eye.w));
    }
  return out;
}

void writePng(const FramePixels& frame, const std::string& path, int compression_level) {
  const std::size_t w = static_cast<std::size_t>(frame.width), h = static_cast<std::size_t>(frame.height);
  const auto& table = srgbTable();
  std::vector<std::uint8_t> rgb(w * h * 3);
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint16_t* src = frame.rgba.data() + (h - 1 - y) * w * 4;  // GL rows are bottom-up
    std::uint8_t* dst = rgb.data() + y * w * 3;
    for (std::size_t x = 0; x < w; ++x) {
      dst[3 * x] = table[src[4 * x]];
      dst[3 * x + 1] = table[src[4 * x + 1]];
      dst[3 * x + 2] = table[src[4 * x + 2]];
    }
  }
  OIIO::ImageSpec spec(frame.width, frame.height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  spec.attribute("png:compressionLevel", compression_level);
  // libpng's adaptive filtering tries five filters per row; "up" alone gives
  // the same size on rendered frames (smooth vertical gradients) in a third
  // of the time (1280x720: 9 ms instead of 28 ms at level 1).
  constexpr int kPngFilterUp = 0x20;  // PNG_FILTER_UP
  spec.attribute("png:filter", kPngFilterUp);
  writeAtomically(path, [&](const std::string& temporary) {
    auto out = openOutput(temporary, spec);
    if (!out->write_image(OIIO::TypeDesc::UINT8, rgb.data()) || !out->close())
      throw std::runtime_error("cannot write " + path + ": " + out->geterror());
  });
}

ExrCompression parseExrCompression(const std::string& text, const std::string& option) {
  if (text == "zip") return ExrCompression::kZip;
  if (text == "none") return ExrCompression::kNone;
  if (text == "rle") return ExrCompression::kRle;
  if (text == "piz") return ExrCompression::kPiz;
  throw InputError("", option, "must be zip, none, rle or piz, not \"" + text + "\"");
}

void writeExr(const FramePixels& frame, const std::string& path, ExrCompression compression) {
  const std::size_t w = static_cast<std::size_t>(frame.width), h = static_cast<std::size_t>(frame.height);
  const std::vector<float> distance = cameraDistance(frame);
  // Native layout of the file's channels: R, G, B, A half, Z float.
  struct Pixel {
    std::uint16_t rgba[4];
    float z;
  };
  static_assert(sizeof(Pixel) == 12);
  std::vector<Pixel> pixels(w * h);
  for (std::size_t y = 0; y < h; ++y) {
    const std::size_t src_row = h - 1 - y;
    for (std::size_t x = 0; x < w; ++x) {
      Pixel& p = pixels[y * w + x];
      std::memcpy(p.rgba, frame.rgba.data() + (src_row * w + x) * 4, sizeof p.rgba);
      p.z = distance[src_row * w + x];
    }
  }
  OIIO::ImageSpec spec(frame.width, frame.height, 5, OIIO::TypeDesc::HALF);
  spec.channelnames = {"R", "G", "B", "A", "Z"};
  spec.channelformats = {OIIO::TypeDesc::HALF, OIIO::TypeDesc::HALF, OIIO::TypeDesc::HALF,
                         OIIO::TypeDesc::HALF, OIIO::TypeDesc::FLOAT};
  spec.alpha_channel = 3;
  spec.z_channel = 4;
  // zip at level 1 costs about 100 ms at 1280x720 against 130+ at the
  // default level, for 4 % more bytes.
  const char* const names[] = {"zip:1", "none", "rle", "piz"};
  spec.attribute("compression", names[static_cast<int>(compression)]);
  spec.attribute("oiio:ColorSpace", "Linear");
  // OpenImageIO stamps EXR files with the current time unless DateTime is
  // set; a fixed value keeps reruns byte-identical.
  spec.attribute("DateTime", "1970:01:01 00:00:00");
  writeAtomically(path, [&](const std::string& temporary) {
    auto out = openOutput(temporary, spec);
    if (!out->write_image(OIIO::TypeDesc::UNKNOWN, pixels.data(), sizeof(Pixel)) || !out->close())
      throw std::runtime_error("cannot write " + path + ": " + out->geterror());
  });
}

int ImageData::channel(const std::string& name) const {
  for (std::size_t i = 0; i < channels.size(); ++i)
    if (channels[i] == name) return static_cast<int>(i);
  return -1;
}

ImageData readImage(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  ImageData image;
  image.width = spec.width;
  image.height = spec.height;
  image.channels.assign(spec.channelnames.begin(), spec.channelnames.end());
  image.pixels.resize(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) *
                      static_cast<std::size_t>(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
    throw std::runtime_error("cannot read " + path + ": " + in->geterror());
  in->close();
  return image;
}

}  // namespace liondance
