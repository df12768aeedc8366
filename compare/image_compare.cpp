#include "image_compare.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "liondance/base/atomic_file.h"

namespace liondance::cli {
namespace {

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

/// A file inside the --report folder's temporary: written and checked (a
/// full disk is an error), not fsync'ed one by one: the folder appears
/// whole by its rename, and 300 fsyncs would triple the report's time.
void writeFileChecked(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  file.close();
  if (!file) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
}

/// OpenImageIO's messages, which may span lines, on one line.
std::string oneLine(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  for (std::size_t i = text.find('\n'); i != std::string::npos; i = text.find('\n', i))
    text.replace(i, 1, "; ");
  return text;
}

/// A PNG must end with its IEND chunk. libpng stops reading after the last
/// pixel row, so a file cut off just after its pixel data decodes cleanly:
/// this catches those (a render killed while writing its last bytes).
std::optional<std::string> pngTruncation(const std::string& path) {
  static const unsigned char kIend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::ifstream file(path, std::ios::binary);
  unsigned char head[8] = {}, tail[12] = {};
  if (!file.read(reinterpret_cast<char*>(head), sizeof head) ||
      std::memcmp(head, kSignature, sizeof head) != 0)
    return std::nullopt;  // not a PNG (or too short to tell): the decoder says what is wrong
  file.seekg(-static_cast<std::streamoff>(sizeof tail), std::ios::end);
  if (!file.read(reinterpret_cast<char*>(tail), sizeof tail) || std::memcmp(tail, kIend, sizeof tail) != 0)
    return std::string("truncated PNG: the file does not end with its IEND chunk");
  return std::nullopt;
}

/// The first subimage of `path`, every pixel read into memory as floats;
/// the reason it could not be read otherwise. ImageInput directly, not
/// through an ImageCache, so that a decoder error anywhere in the file (a
/// truncated PNG's last rows) fails the read instead of leaving zeros.
std::optional<std::string> readWhole(const std::string& path, OIIO::ImageBuf& out) {
  if (const auto error = pngTruncation(path)) return error;
  auto input = OIIO::ImageInput::open(path);
  if (!input) {
    const std::string error = OIIO::geterror();
    return error.empty() ? std::string("cannot open the file") : oneLine(error);
  }
  OIIO::ImageSpec spec = input->spec();
  spec.set_format(OIIO::TypeFloat);
  OIIO::ImageBuf buffer(spec, OIIO::InitializePixels::No);
  const bool read = input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeFloat, buffer.localpixels());
  std::string error = input->geterror();
  input->close();
  if (error.empty()) error = input->geterror();
  if (!read || !error.empty()) return error.empty() ? std::string("cannot read the pixels") : oneLine(error);
  out = std::move(buffer);
  return std::nullopt;
}

std::string shape(const OIIO::ImageSpec& spec) {
  return std::to_string(spec.width) + "x" + std::to_string(spec.height) +
         (spec.depth > 1 ? "x" + std::to_string(spec.depth) : std::string()) + " with " +
         std::to_string(spec.nchannels) + " channel" + (spec.nchannels == 1 ? "" : "s");
}

/// The heat map: per pixel the largest absolute channel difference d, as
/// t = d / max(--fail, max error) on a black -> red -> yellow -> white ramp
/// (red at t = 1/3, yellow at 2/3, white at 1). The pixel that differs most
/// is white when the pair fails on --fail; nothing is white when every pixel
/// is within it. A pixel over --fail is at least full red (t >= 1/3), so a
/// single failing pixel shows beside a much larger maximum; non-finite
/// differences (NaN, inf) are white.
void writeHeatMap(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, const Metrics& metrics,
                  const Thresholds& thresholds, const std::string& path, bool durable) {
  const OIIO::ImageSpec& spec = a.spec();
  const std::size_t pixels = static_cast<std::size_t>(spec.image_pixels());
  const std::size_t channels = static_cast<std::size_t>(spec.nchannels);
  const float* pa = static_cast<const float*>(a.localpixels());
  const float* pb = static_cast<const float*>(b.localpixels());
  const double scale = std::max(thresholds.fail, std::isfinite(metrics.max) ? metrics.max : 0.0);

  OIIO::ImageSpec heat_spec(spec.width, spec.height, 3, OIIO::TypeFloat);
  OIIO::ImageBuf heat(heat_spec, OIIO::InitializePixels::No);
  float* out = static_cast<float*>(heat.localpixels());
  for (std::size_t i = 0; i < pixels; ++i) {
    double d = 0.0;
    bool finite = true;
    for (std::size_t c = 0; c < channels; ++c) {
      const double difference = std::abs(static_cast<double>(pa[i * channels + c]) - pb[i * channels + c]);
      if (!std::isfinite(difference)) finite = false;
      d = std::max(d, difference);
    }
    double t = !finite ? 1.0 : scale > 0.0 ? d / scale : 0.0;
    if (d > thresholds.fail) t = std::max(t, 1.0 / 3.0);
    t = std::clamp(t, 0.0, 1.0);
    out[3 * i + 0] = static_cast<float>(std::clamp(3.0 * t, 0.0, 1.0));
    out[3 * i + 1] = static_cast<float>(std::clamp(3.0 * t - 1.0, 0.0, 1.0));
    out[3 * i + 2] = static_cast<float>(std::clamp(3.0 * t - 2.0, 0.0, 1.0));
  }

  // Encoded in memory, then written with checked writes and fsync'ed before
  // the rename (writeFileAtomically): a full disk cannot go unnoticed.
  const std::string extension = path.size() >= 4 ? path.substr(path.size() - 4) : std::string();
  const OIIO::ImageSpec file_spec(
      spec.width, spec.height, 3,
      extension == ".exr" || extension == ".EXR" ? OIIO::TypeHalf : OIIO::TypeUInt8);
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  auto output = OIIO::ImageOutput::create(path);
  if (!output) throw std::runtime_error("cannot write " + path + ": " + oneLine(OIIO::geterror()));
  if (!output->set_ioproxy(&memory) || !output->open(path, file_spec) ||
      !output->write_image(OIIO::TypeFloat, heat.localpixels()) || !output->close())
    throw std::runtime_error("cannot write " + path + ": " + oneLine(output->geterror()));
  if (durable)
    writeFileAtomically(path, bytes.data(), bytes.size());
  else
    writeFileChecked(path, bytes);
}

}  // namespace

void writePreviewPng(const std::string& source, const std::string& target) {
  OIIO::ImageBuf image;
  if (const auto error = readWhole(source, image))
    throw std::runtime_error("cannot read " + source + ": " + *error);
  const int channels = std::min(image.spec().nchannels, image.spec().nchannels >= 3 ? 4 : 1);
  OIIO::ImageBuf shown = OIIO::ImageBufAlgo::channels(image, channels, {});
  const std::string format = lowercase(image.spec().get_string_attribute("oiio:ColorSpace", "linear"));
  if (channels >= 3 && format.find("srgb") == std::string::npos)
    shown = OIIO::ImageBufAlgo::colorconvert(shown, "linear", "sRGB");
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  auto output = OIIO::ImageOutput::create(target);
  OIIO::ImageSpec spec(shown.spec().width, shown.spec().height, channels, OIIO::TypeUInt8);
  if (!output || !output->set_ioproxy(&memory) || !output->open(target, spec) ||
      !output->write_image(OIIO::TypeFloat, shown.localpixels()) || !output->close())
    throw std::runtime_error("cannot write " + target + ": " +
                             oneLine(output ? output->geterror() : OIIO::geterror()));
  writeFileChecked(target, bytes);
}

PairResult comparePair(const FramePair& pair, const Thresholds& thresholds, const std::string& diff_path,
                       const std::string& report_diff_path) {
  PairResult result;
  result.pair = pair;
  if (!pair.a_exists || !pair.b_exists) {
    result.verdict = Verdict::kMissing;
    if (!pair.a_exists && !pair.b_exists)
      result.reason = pair.a + " and " + pair.b + ": neither exists";
    else
      result.reason = (pair.a_exists ? pair.b : pair.a) + ": no such file (" +
                      (pair.a_exists ? pair.a : pair.b) + " exists)";
    return result;
  }
  OIIO::ImageBuf a, b;
  for (auto [path, buffer] : {std::pair{&pair.a, &a}, std::pair{&pair.b, &b}})
    if (const auto error = readWhole(*path, *buffer)) {
      result.verdict = Verdict::kUnreadable;
      result.unreadable_side = path == &pair.a ? 1 : 2;
      result.reason = *path + ": cannot read the image: " + *error;
      return result;
    }
  const OIIO::ImageSpec &sa = a.spec(), &sb = b.spec();
  if (sa.width != sb.width || sa.height != sb.height || sa.depth != sb.depth ||
      sa.nchannels != sb.nchannels) {
    result.verdict = Verdict::kMismatch;
    result.reason = pair.a + " is " + shape(sa) + ", " + pair.b + " is " + shape(sb);
    return result;
  }

  const OIIO::ImageBufAlgo::CompareResults cr = OIIO::ImageBufAlgo::compare(
      a, b, static_cast<float>(thresholds.fail), static_cast<float>(thresholds.warn));
  // (cr.error is not an error flag in OpenImageIO 2.4: it is set whenever pixels differ.)
  if (a.has_error() || b.has_error()) {
    result.verdict = Verdict::kUnreadable;
    result.reason = pair.a + " against " + pair.b + ": the comparison failed: " + a.geterror() + b.geterror();
    return result;
  }
  Metrics m;
  m.width = sa.width;
  m.height = sa.height;
  m.channels = sa.nchannels;
  m.mean = cr.meanerror;
  m.rms = cr.rms_error;
  m.psnr = cr.PSNR;
  m.max = cr.maxerror;
  m.max_x = cr.maxx;
  m.max_y = cr.maxy;
  m.max_channel = cr.maxc >= 0 && cr.maxc < static_cast<int>(sa.channelnames.size()) &&
                          !sa.channelnames[static_cast<std::size_t>(cr.maxc)].empty()
                      ? sa.channelnames[static_cast<std::size_t>(cr.maxc)]
                      : std::to_string(cr.maxc);
  m.pixels = static_cast<std::uint64_t>(sa.image_pixels());
  m.over_warn = static_cast<std::uint64_t>(cr.nwarn);
  m.over_fail = static_cast<std::uint64_t>(cr.nfail);
  result.verdict = judge(m, thresholds);
  result.metrics = m;
  if (!diff_path.empty()) {
    writeHeatMap(a, b, m, thresholds, diff_path, true);
    result.diff = diff_path;
  }
  if (!report_diff_path.empty()) writeHeatMap(a, b, m, thresholds, report_diff_path, false);
  return result;
}

}  // namespace liondance::cli
