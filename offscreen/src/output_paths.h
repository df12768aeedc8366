#pragma once
// Where frames go: `-o DIR` writes DIR/frame_0000.png, ...; a Blender-style
// pattern such as out/lion_####.png replaces the last run of '#' with the
// frame number, zero-padded to the run's length. The pattern's extension is
// replaced by each format's (.png, .exr).

#include <string>
#include <vector>

#include "liondance/offscreen/render_choices.h"  // ImageFormat, parseFormats, extension

namespace liondance {

class OutputNaming {
 public:
  /// `output` as given to -o. Throws InputError for an empty output or a
  /// pattern whose extension is neither .png nor .exr.
  explicit OutputNaming(const std::string& output);

  /// The path of frame `frame` in `format`.
  std::string path(int frame, ImageFormat format) const;
  /// The directory the files go to ("" for the current one).
  const std::string& directory() const { return directory_; }

 private:
  std::string directory_;
  std::string prefix_;  ///< up to the '#' run (directory included)
  std::string suffix_;  ///< after the '#' run, extension removed
  int digits_ = 4;
};

}  // namespace liondance
