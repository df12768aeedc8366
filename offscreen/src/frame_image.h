#pragma once
// Frames to files, through libdeflate, libpng and OpenEXR (which no other file
// includes): PNG 8-bit sRGB RGB after exposure and a filmic tone map
// (toneMappedSrgb8), EXR half RGBA (linear) + float Z (camera
// distance, metres; +infinity where nothing was drawn). A frame is encoded in
// memory, then written with one checked, atomic write (atomic_file.h): the
// file appears whole or not at all, and a failed write (a full disk) throws
// naming the file. No timestamps or software versions go into the files, so
// the same pixels give the same bytes.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "frame_renderer.h"
#include "liondance/base/enum_names.h"
#include "liondance/offscreen/render_choices.h"  // ExrCompression

namespace liondance {

/// Linear value -> 8-bit sRGB (IEC 61966-2-1), clamped to [0, 1], rounded.
std::uint8_t linearToSrgb8(float linear);
/// The filmic tone curve (ACES fitted, Narkowicz 2015) applied per channel:
/// x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), clamped to [0, 1]; maps
/// 0.18 to 0.27, 1 to 0.80 and 4 to 0.97, so highlights roll off instead of clipping.
float filmicToneMap(float linear);
/// What a PNG stores for a linear value: linearToSrgb8(filmicToneMap(exposure × linear)).
std::uint8_t toneMappedSrgb8(float linear, float exposure);
/// A kDisplay frame's code (the square root of the tone-mapped value, x 255)
/// -> its 8-bit sRGB code: linearToSrgb8((code / 255)^2).
const std::array<std::uint8_t, 256>& displayToSrgb8();
/// IEEE half (its bit pattern) -> float, through Imath's half.
float halfToFloat(std::uint16_t half);

/// Camera distance per pixel (rows bottom-up, like `frame.depth`), metres;
/// +infinity where the depth is 1 (background). Needs `frame.depth`.
std::vector<float> cameraDistance(const FramePixels& frame);

/// The PNG file's bytes: 8-bit sRGB RGB, rows top first, the "up" filter,
/// one zlib stream from libdeflate at level `compression_level` 0..9 (0:
/// stored; 1: fast, the default; 9: smallest). std::invalid_argument for a
/// level outside 0..9, std::runtime_error when memory runs out.
std::vector<std::uint8_t> encodePng(const FramePixels& frame, int compression_level);
/// encodePng, then written atomically; std::runtime_error naming `path`.
void writePng(const FramePixels& frame, const std::string& path, int compression_level);
/// The EXR file's bytes (scan lines, increasing y). Needs `frame.depth`.
std::vector<std::uint8_t> encodeExr(const FramePixels& frame,
                                    ExrCompression compression = ExrCompression::kZip);
/// encodeExr, then written atomically; std::runtime_error naming `path`.
void writeExr(const FramePixels& frame, const std::string& path,
              ExrCompression compression = ExrCompression::kZip);

/// An image read back for tests and comparisons: float pixels, top row first.
/// PNG: 8- or 16-bit values scaled to [0, 1] (no colour conversion), channels
/// R G B [A] or Y [A]. EXR: every channel as float, R G B A first (those
/// present), then the others in the file's (alphabetical) order.
struct ImageData {
  int width = 0;
  int height = 0;
  std::vector<std::string> channels;
  std::vector<float> pixels;  ///< width * height * channels.size()
  /// Channel `c` of pixel (x, y), y = 0 at the top.
  float at(int x, int y, int c) const {
    return pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                   static_cast<std::size_t>(x)) *
                      channels.size() +
                  static_cast<std::size_t>(c)];
  }
  int channel(const std::string& name) const;  ///< index, or -1
};
/// PNG or EXR, told apart by the file's signature. Throws std::runtime_error
/// naming `path` when the file cannot be read.
ImageData readImage(const std::string& path);

}  // namespace liondance
