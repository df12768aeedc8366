#pragma once
// The named choices a render job is given, and their parsers: the back end
// and the context to create, the image formats, the EXR compression. What
// the command line needs to fill RenderOptions (render_job.h) without the
// renderer's own headers, which are private to offscreen/src.

#include <array>
#include <string>
#include <vector>

#include "liondance/base/enum_names.h"

namespace liondance {

enum class Backend { kAuto, kOsmesa, kEgl };
/// "auto", "osmesa", "egl".
extern const std::array<EnumName<Backend>, 3> kBackendNames;
const char* toString(Backend backend);
/// Parses "auto" | "osmesa" | "egl"; throws InputError naming `option` otherwise.
Backend parseBackend(const std::string& text, const std::string& option);

/// Which context to create.
struct ContextRequest {
  Backend backend = Backend::kAuto;
  /// EGL device index (EGL_EXT_device_enumeration order); -1 means "not
  /// chosen": the environment variable LIONDANCE_EGL_DEVICE, else the first
  /// hardware device. Setting it restricts the EGL back end to that device.
  int device = -1;
};

enum class ImageFormat { kPng, kExr };
/// "png" | "exr" | "both" -> the formats to write; InputError otherwise.
std::vector<ImageFormat> parseFormats(const std::string& text, const std::string& option);
const char* extension(ImageFormat format);  ///< ".png", ".exr"

/// EXR compression: "zip" (level 1, fast; the default), "none", "rle",
/// "piz" (smaller, slower). All lossless.
enum class ExrCompression { kZip, kNone, kRle, kPiz };
/// Parses the names above; InputError naming `option` otherwise.
/// "zip", "none", "rle", "piz".
extern const std::array<EnumName<ExrCompression>, 4> kExrCompressionNames;
ExrCompression parseExrCompression(const std::string& text, const std::string& option);

}  // namespace liondance
