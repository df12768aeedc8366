#include "liondance/base/image_size.h"

#include <regex>

#include "liondance/base/input_error.h"

namespace liondance {

ImageSize parseImageSize(const std::string& text, const std::string& file, const std::string& where,
                         const std::string& example) {
  static const std::regex pattern(R"((\d{1,5})x(\d{1,5}))");
  std::smatch m;
  if (!std::regex_match(text, m, pattern))
    throw InputError(file, where,
                     "must be WIDTHxHEIGHT in pixels (e.g. " + example + "), not \"" + text + "\"");
  return {std::stoi(m[1]), std::stoi(m[2])};
}

}  // namespace liondance
