#include "frame_image.h"

#include <Imath/ImathBox.h>
#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfCompression.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <libdeflate.h>
#include <png.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "liondance/base/atomic_file.h"
#include "liondance/base/enum_names.h"
#include "liondance/base/input_error.h"

namespace liondance {

namespace {

/// half -> exposure, filmic tone map, 8-bit sRGB for every half bit pattern:
/// one lookup per channel. Built once per thread for the last exposure asked
/// for (65,536 entries, well under a millisecond), so a sequence with one
/// exposure builds it once per encoder thread.
const std::array<std::uint8_t, 65536>& pngTable(float exposure) {
  thread_local std::array<std::uint8_t, 65536> table{};
  thread_local float built_for = -1.0f;  // no exposure is negative
  if (built_for != exposure) {
    for (std::uint32_t h = 0; h < 65536; ++h)
      table[h] = toneMappedSrgb8(halfToFloat(static_cast<std::uint16_t>(h)), exposure);
    built_for = exposure;
  }
  return table;
}

}  // namespace

const std::array<std::uint8_t, 256>& displayToSrgb8() {
  static const std::array<std::uint8_t, 256> table = [] {
    std::array<std::uint8_t, 256> t{};
    for (int code = 0; code < 256; ++code) {
      const float root = static_cast<float>(code) / 255.0f;
      t[static_cast<std::size_t>(code)] = linearToSrgb8(root * root);
    }
    return t;
  }();
  return table;
}

namespace {

// --- PNG ----------------------------------------------------------------------
// Written here, chunk by chunk, with libdeflate compressing the one image
// stream: at 1280x720 and level 1 it took 18.9 ms a frame where libpng with
// zlib took 23.4, side by side, and the files are about 14 % smaller
// (measured on the default scene, offscreen/README.md). Read with libpng, which reports errors by longjmp:
// the calls that may fail run in small functions of their own (pngReadHeader, pngReadRows) whose locals have
// no destructors, so a longjmp out of libpng skips no C++ clean-up; everything owned lives in the callers.

void putBigEndian(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(value >> shift));
}

/// Appends a chunk: length, type, data, and the CRC of type and data.
void putChunk(std::vector<std::uint8_t>& out, const char (&type)[5], const std::uint8_t* data,
              std::size_t size) {
  putBigEndian(out, static_cast<std::uint32_t>(size));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  if (size) out.insert(out.end(), data, data + size);
  putBigEndian(out, static_cast<std::uint32_t>(libdeflate_crc32(0, out.data() + start, 4 + size)));
}

struct CompressorDeleter {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

/// A PNG file of `h` rows of `w` 8-bit RGB pixels, top row first, each
/// written by `row(y, out)` into 3 w bytes: every row filtered "up" (the
/// difference from the row above, zeros above the first: on rendered
/// frames, smooth vertical gradients, as small as libpng's adaptive choice
/// of five filters in a third of the time) as it comes, one zlib stream at
/// `level` (0..9; 0 stores), the sRGB chunk with the gAMA and cHRM that
/// stand for it in older readers (what libpng's png_set_sRGB_gAMA_and_cHRM
/// writes), no time stamp: the bytes depend only on the pixels and the level.
template <typename Row>
std::vector<std::uint8_t> pngFile(std::size_t w, std::size_t h, int level, const Row& row) {
  if (w == 0 || h == 0 || w > 0x7FFFFFFFu / 4 || h > 0x7FFFFFFFu)
    throw std::invalid_argument("encodePng: " + std::to_string(w) + "x" + std::to_string(h) +
                                " is not a PNG size");
  const std::size_t stride = 3 * w;
  std::vector<std::uint8_t> filtered((stride + 1) * h);
  std::vector<std::uint8_t> above(stride, 0), current(stride);
  for (std::size_t y = 0; y < h; ++y) {
    row(y, current.data());
    std::uint8_t* out = filtered.data() + y * (stride + 1);
    out[0] = 2;  // up
    for (std::size_t i = 0; i < stride; ++i) out[1 + i] = static_cast<std::uint8_t>(current[i] - above[i]);
    std::swap(above, current);
  }
  // One compressor per thread and level, reused frame after frame.
  thread_local std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor;
  thread_local int compressor_level = -1;
  if (!compressor || compressor_level != level) {
    compressor.reset(libdeflate_alloc_compressor(level));
    compressor_level = level;
    if (!compressor) throw std::runtime_error("cannot encode PNG: out of memory");
  }
  std::vector<std::uint8_t> stream(libdeflate_zlib_compress_bound(compressor.get(), filtered.size()));
  const std::size_t stream_size = libdeflate_zlib_compress(compressor.get(), filtered.data(), filtered.size(),
                                                           stream.data(), stream.size());
  if (stream_size == 0)
    throw std::runtime_error("cannot encode PNG: the compressed stream overflowed its bound");

  std::vector<std::uint8_t> file;
  file.reserve(stream_size + 256);
  static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  file.insert(file.end(), kSignature, kSignature + 8);
  std::vector<std::uint8_t> header;
  putBigEndian(header, static_cast<std::uint32_t>(w));
  putBigEndian(header, static_cast<std::uint32_t>(h));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, adaptive filters, not interlaced
  putChunk(file, "IHDR", header.data(), header.size());
  std::vector<std::uint8_t> gamma;
  putBigEndian(gamma, 45455);  // 1 / 2.2, times 100 000
  putChunk(file, "gAMA", gamma.data(), gamma.size());
  const std::uint8_t intent = 0;  // perceptual
  putChunk(file, "sRGB", &intent, 1);
  std::vector<std::uint8_t> chromaticities;
  for (std::uint32_t v : {31270u, 32900u, 64000u, 33000u, 30000u, 60000u, 15000u, 6000u})  // D65, BT.709
    putBigEndian(chromaticities, v);
  putChunk(file, "cHRM", chromaticities.data(), chromaticities.size());
  constexpr std::size_t kIdatBytes = std::size_t{1} << 20;  // split, as encoders do
  for (std::size_t at = 0; at < stream_size; at += kIdatBytes)
    putChunk(file, "IDAT", stream.data() + at, std::min(kIdatBytes, stream_size - at));
  putChunk(file, "IEND", nullptr, 0);
  return file;
}

/// libpng's error message, kept for the exception thrown after the longjmp.
struct PngError {
  char message[256] = "";
};

void pngOnError(png_structp png, png_const_charp message) {
  auto* error = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(error->message, sizeof error->message, "%s", message);
  png_longjmp(png, 1);
}

void pngOnWarning(png_structp, png_const_charp) {}

/// Where pngReadFromMemory reads from.
struct PngSource {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t offset;
};

void pngReadFromMemory(png_structp png, png_bytep out, png_size_t size) {
  auto* source = static_cast<PngSource*>(png_get_io_ptr(png));
  if (size > source->size - source->offset) png_error(png, "the file is truncated");
  std::memcpy(out, source->data + source->offset, size);
  source->offset += size;
}

/// Owns a libpng read struct and its info struct.
struct PngReadStruct {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngReadStruct() { png_destroy_read_struct(&png, &info, nullptr); }
};

/// The image's layout after expanding palettes, low bit depths and tRNS.
struct PngLayout {
  png_uint_32 width;
  png_uint_32 height;
  int channels;
  int bit_depth;
};

bool pngReadHeader(png_structp png, png_infop info, PngLayout* layout) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  png_set_expand(png);  // palette -> RGB, grey < 8 bits -> 8, tRNS -> alpha
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  layout->width = png_get_image_width(png, info);
  layout->height = png_get_image_height(png, info);
  layout->channels = png_get_channels(png, info);
  layout->bit_depth = png_get_bit_depth(png, info);
  return true;
}

bool pngReadRows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

ImageData decodePng(const std::vector<std::uint8_t>& bytes, const std::string& path) {
  PngError error;
  PngReadStruct s;
  s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, pngOnError, pngOnWarning);
  if (s.png) s.info = png_create_info_struct(s.png);
  if (!s.png || !s.info) throw std::runtime_error("cannot read " + path + ": out of memory");
  PngSource source{bytes.data(), bytes.size(), 0};
  png_set_read_fn(s.png, &source, pngReadFromMemory);
  PngLayout layout{};
  if (!pngReadHeader(s.png, s.info, &layout))
    throw std::runtime_error("cannot read " + path + ": " + error.message);
  const std::size_t w = layout.width, h = layout.height, channels = static_cast<std::size_t>(layout.channels);
  const std::size_t bytes_per_value = layout.bit_depth == 16 ? 2 : 1;
  const std::size_t stride = w * channels * bytes_per_value;
  std::vector<std::uint8_t> raw(stride * h);
  std::vector<png_bytep> rows(h);
  for (std::size_t y = 0; y < h; ++y) rows[y] = raw.data() + y * stride;
  if (!pngReadRows(s.png, s.info, rows.data()))
    throw std::runtime_error("cannot read " + path + ": " + error.message);

  ImageData image;
  image.width = static_cast<int>(w);
  image.height = static_cast<int>(h);
  static const std::vector<std::string> kNames[] = {{"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
  image.channels = kNames[channels - 1];
  image.pixels.resize(w * h * channels);
  if (bytes_per_value == 1) {
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
      image.pixels[i] = static_cast<float>(raw[i]) / 255.0f;
  } else {  // big-endian
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
      image.pixels[i] = static_cast<float>(raw[2 * i] << 8 | raw[2 * i + 1]) / 65535.0f;
  }
  return image;
}

// --- OpenEXR ----------------------------------------------------------------

/// An OpenEXR output stream into memory (OutputFile seeks back to write the
/// line offset table, so this is a buffer with a position, not an append).
class MemoryOStream : public Imf::OStream {
 public:
  explicit MemoryOStream(std::size_t expected) : Imf::OStream("memory") { bytes_.reserve(expected); }

  void write(const char c[], int n) override {
    const std::size_t end = position_ + static_cast<std::size_t>(n);
    if (end > bytes_.size()) bytes_.resize(end);
    std::memcpy(bytes_.data() + position_, c, static_cast<std::size_t>(n));
    position_ = end;
  }
  std::uint64_t tellp() override { return position_; }
  void seekp(std::uint64_t position) override { position_ = static_cast<std::size_t>(position); }

  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
  std::size_t position_ = 0;
};

/// An OpenEXR input stream over bytes already read.
class MemoryIStream : public Imf::IStream {
 public:
  MemoryIStream(const std::vector<std::uint8_t>& bytes, const std::string& name)
      : Imf::IStream(name.c_str()), bytes_(bytes) {}

  bool read(char c[], int n) override {
    if (n < 0 || position_ > bytes_.size() || static_cast<std::size_t>(n) > bytes_.size() - position_)
      throw std::runtime_error("the file is truncated");
    std::memcpy(c, bytes_.data() + position_, static_cast<std::size_t>(n));
    position_ += static_cast<std::size_t>(n);
    return position_ < bytes_.size();
  }
  std::uint64_t tellg() override { return position_; }
  void seekg(std::uint64_t position) override { position_ = static_cast<std::size_t>(position); }

 private:
  const std::vector<std::uint8_t>& bytes_;
  std::size_t position_ = 0;
};

ImageData decodeExr(const std::vector<std::uint8_t>& bytes, const std::string& path) {
  try {
    MemoryIStream stream(bytes, path);
    Imf::InputFile file(stream, 0);  // no threads: callers run their own
    const Imath::Box2i window = file.header().dataWindow();
    ImageData image;
    image.width = window.max.x - window.min.x + 1;
    image.height = window.max.y - window.min.y + 1;
    for (const char* name : {"R", "G", "B", "A"})
      if (file.header().channels().findChannel(name)) image.channels.emplace_back(name);
    for (auto c = file.header().channels().begin(); c != file.header().channels().end(); ++c) {
      const std::string name = c.name();
      if (name != "R" && name != "G" && name != "B" && name != "A") image.channels.push_back(name);
    }
    const std::size_t n = image.channels.size();
    image.pixels.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * n);
    Imf::FrameBuffer buffer;
    for (std::size_t i = 0; i < n; ++i)
      buffer.insert(image.channels[i],
                    Imf::Slice::Make(Imf::FLOAT, image.pixels.data() + i, window, n * sizeof(float),
                                     n * sizeof(float) * static_cast<std::size_t>(image.width)));
    file.setFrameBuffer(buffer);
    file.readPixels(window.min.y, window.max.y);
    return image;
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read " + path + ": " + e.what());
  }
}

std::vector<std::uint8_t> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("cannot read " + path + ": read error");
  return bytes;
}

}  // namespace

float halfToFloat(std::uint16_t half) {
  Imath::half value;
  value.setBits(half);
  return static_cast<float>(value);
}

std::uint8_t linearToSrgb8(float linear) {
  if (!(linear > 0.0f)) return 0;  // also NaN
  if (linear >= 1.0f) return 255;
  const double s =
      linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(static_cast<double>(linear), 1.0 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(s * 255.0));
}

float filmicToneMap(float linear) {
  if (!(linear > 0.0f)) return 0.0f;  // also NaN
  const double x = linear;
  // Narkowicz 2015, "ACES Filmic Tone Mapping Curve": a rational fit of the
  // ACES reference rendering + sRGB output transforms' luminance response.
  const double y = x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14);
  return static_cast<float>(std::min(1.0, y));
}

std::uint8_t toneMappedSrgb8(float linear, float exposure) {
  return linearToSrgb8(filmicToneMap(exposure * linear));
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

std::vector<std::uint8_t> encodePng(const FramePixels& frame, int compression_level) {
  if (compression_level < 0 || compression_level > 9)
    throw std::invalid_argument("PNG compression level must be 0..9, not " +
                                std::to_string(compression_level));
  const std::size_t w = static_cast<std::size_t>(frame.width), h = static_cast<std::size_t>(frame.height);
  // RGB rows top first from GL's bottom-up RGBA ones, each channel through `code`.
  const auto rows = [w, h](const auto* pixels, const auto& code) {
    return [pixels, &code, w, h](std::size_t y, std::uint8_t* dst) {
      const auto* src = pixels + (h - 1 - y) * w * 4;
      for (std::size_t x = 0; x < w; ++x)
        for (std::size_t c = 0; c < 3; ++c) dst[3 * x + c] = code[src[4 * x + c]];
    };
  };
  if (!frame.display.empty()) {
    if (frame.display.size() != w * h * 4)
      throw std::invalid_argument("encodePng: display is not width x height x 4 bytes");
    return pngFile(w, h, compression_level, rows(frame.display.data(), displayToSrgb8()));
  }
  return pngFile(w, h, compression_level, rows(frame.rgba.data(), pngTable(frame.exposure)));
}

void writePng(const FramePixels& frame, const std::string& path, int compression_level) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = encodePng(frame, compression_level);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
  writeFileAtomically(path, bytes.data(), bytes.size());
}

const std::array<EnumName<ExrCompression>, 4> kExrCompressionNames{{{ExrCompression::kZip, "zip"},
                                                                    {ExrCompression::kNone, "none"},
                                                                    {ExrCompression::kRle, "rle"},
                                                                    {ExrCompression::kPiz, "piz"}}};

ExrCompression parseExrCompression(const std::string& text, const std::string& option) {
  return parseName(kExrCompressionNames, text, "", option);
}

std::vector<std::uint8_t> encodeExr(const FramePixels& frame, ExrCompression compression) {
  const std::size_t w = static_cast<std::size_t>(frame.width), h = static_cast<std::size_t>(frame.height);
  if (frame.rgba.size() != w * h * 4)
    throw std::invalid_argument(
        "encodeExr: needs linear half RGBA (a frame rendered with ColorOutput::kLinear)");
  const std::vector<float> distance = cameraDistance(frame);
  // The file's channels interleaved, rows top first: R, G, B, A half, Z float.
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
  try {
    // The default header: no time stamp or software name, so the same pixels
    // give the same bytes.
    Imf::Header header(frame.width, frame.height);
    const Imf::Compression kinds[] = {Imf::ZIP_COMPRESSION, Imf::NO_COMPRESSION, Imf::RLE_COMPRESSION,
                                      Imf::PIZ_COMPRESSION};
    header.compression() = kinds[static_cast<int>(compression)];
    // zip at level 1 costs about 100 ms at 1280x720 against 130+ at the
    // default level, for 4 % more bytes. (Not stored in the file.)
    header.zipCompressionLevel() = 1;
    Imf::FrameBuffer buffer;
    char* base = reinterpret_cast<char*>(pixels.data());
    const char* const names[] = {"R", "G", "B", "A"};
    for (std::size_t c = 0; c < 4; ++c) {
      header.channels().insert(names[c], Imf::Channel(Imf::HALF));
      buffer.insert(names[c], Imf::Slice(Imf::HALF, base + c * sizeof(std::uint16_t), sizeof(Pixel),
                                         sizeof(Pixel) * w));
    }
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    buffer.insert("Z", Imf::Slice(Imf::FLOAT, base + offsetof(Pixel, z), sizeof(Pixel), sizeof(Pixel) * w));
    // Rendered frames compress to about a tenth; uncompressed is the pixels.
    MemoryOStream stream(compression == ExrCompression::kNone ? w * h * sizeof(Pixel) + 4096
                                                              : w * h * sizeof(Pixel) / 4);
    {
      Imf::OutputFile file(stream, header, 0);  // no threads: the encode queue runs ours
      file.setFrameBuffer(buffer);
      file.writePixels(frame.height);
    }  // the destructor writes the line offset table
    return stream.take();
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("cannot encode EXR: ") + e.what());
  }
}

void writeExr(const FramePixels& frame, const std::string& path, ExrCompression compression) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = encodeExr(frame, compression);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
  writeFileAtomically(path, bytes.data(), bytes.size());
}

int ImageData::channel(const std::string& name) const {
  for (std::size_t i = 0; i < channels.size(); ++i)
    if (channels[i] == name) return static_cast<int>(i);
  return -1;
}

ImageData readImage(const std::string& path) {
  const std::vector<std::uint8_t> bytes = readBytes(path);
  static const std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  static const std::uint8_t kExr[4] = {0x76, 0x2F, 0x31, 0x01};
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPng, 8) == 0) return decodePng(bytes, path);
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), kExr, 4) == 0) return decodeExr(bytes, path);
  throw std::runtime_error("cannot read " + path + ": not a PNG or EXR file");
}

}  // namespace liondance
