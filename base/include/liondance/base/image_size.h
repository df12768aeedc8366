#pragma once
// An image size written as text, "WIDTHxHEIGHT" ("1280x720"): the one reader
// for every place that takes one (render --size, a batch request's "size").

#include <string>

namespace liondance {

struct ImageSize {
  int width = 0;   ///< pixels
  int height = 0;  ///< pixels
};

/// Reads "WIDTHxHEIGHT", 1 to 5 digits each. Otherwise InputError at (`file`,
/// `where`): "must be WIDTHxHEIGHT in pixels (e.g. `example`), not "TEXT"";
/// `file` "" names a setting or an option (`where`) instead of a field. The
/// values are not range-checked here: the render settings' table does that.
ImageSize parseImageSize(const std::string& text, const std::string& file, const std::string& where,
                         const std::string& example = "1280x720");

}  // namespace liondance
