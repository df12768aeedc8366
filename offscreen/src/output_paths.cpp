#include "output_paths.h"

#include <array>
#include <cstdio>
#include <filesystem>

#include "liondance/base/enum_names.h"
#include "liondance/base/input_error.h"

namespace liondance {

namespace {

/// The --format words: one format, or both.
enum class FormatChoice { kPng, kExr, kBoth };
const std::array<EnumName<FormatChoice>, 3> kFormatChoiceNames{
    {{FormatChoice::kPng, "png"}, {FormatChoice::kExr, "exr"}, {FormatChoice::kBoth, "both"}}};

}  // namespace

std::vector<ImageFormat> parseFormats(const std::string& text, const std::string& option) {
  switch (parseName(kFormatChoiceNames, text, "", option)) {
    case FormatChoice::kPng:
      return {ImageFormat::kPng};
    case FormatChoice::kExr:
      return {ImageFormat::kExr};
    case FormatChoice::kBoth:
      break;
  }
  return {ImageFormat::kPng, ImageFormat::kExr};
}

const char* extension(ImageFormat format) { return format == ImageFormat::kPng ? ".png" : ".exr"; }

OutputNaming::OutputNaming(const std::string& output) {
  if (output.empty()) throw InputError::setting("output", "must not be empty");
  const std::size_t last_hash = output.rfind('#');
  if (last_hash == std::string::npos) {
    const std::filesystem::path p(output);
    const std::string ext = p.extension().string();
    if (ext == ".png" || ext == ".exr")
      throw InputError::setting(
          "output",
          "\"" + output + "\" names one file; use a directory or a pattern with #### for the frame number");
    directory_ = output;
    prefix_ = (p / "frame_").string();
    return;
  }
  std::size_t first_hash = last_hash;
  while (first_hash > 0 && output[first_hash - 1] == '#') --first_hash;
  digits_ = static_cast<int>(last_hash - first_hash + 1);
  prefix_ = output.substr(0, first_hash);
  suffix_ = output.substr(last_hash + 1);
  const std::size_t dot = suffix_.rfind('.');
  if (dot != std::string::npos && suffix_.find('/') == std::string::npos) {
    const std::string ext = suffix_.substr(dot);
    if (ext != ".png" && ext != ".exr")
      throw InputError::setting("output", "pattern extension must be .png or .exr, not \"" + ext + "\"");
    suffix_ = suffix_.substr(0, dot);
  }
  if (prefix_.find('#') != std::string::npos || suffix_.find('/') != std::string::npos)
    throw InputError::setting("output", "use one run of # for the frame number, in the file name");
  directory_ = std::filesystem::path(prefix_).parent_path().string();
}

std::string OutputNaming::path(int frame, ImageFormat format) const {
  char number[32];
  std::snprintf(number, sizeof number, "%0*d", digits_, frame);
  return prefix_ + number + suffix_ + extension(format);
}

}  // namespace liondance
