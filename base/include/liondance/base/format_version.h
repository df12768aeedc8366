#pragma once
// One versioning rule for every file format liondance writes (plan, motion,
// and those to come): the "format" key holds "liondance-<kind>/<major>.<minor>"
// ("/1" reads as "/1.0"). A reader names each minor version it knows, each
// with its own keys; it refuses another major version, and a newer minor one,
// with an error naming both versions. Writers write the newest version they
// know; version <major>.0 is written "/<major>" (so files of version 1.0 stay
// byte-identical to those written before the rule), later ones "/1.1".

#include <string>
#include <vector>

#include "liondance/base/input_error.h"

namespace liondance {

struct FormatVersion {
  int major = 1;
  int minor = 0;

  friend bool operator==(FormatVersion a, FormatVersion b) { return a.major == b.major && a.minor == b.minor; }
  friend bool operator!=(FormatVersion a, FormatVersion b) { return !(a == b); }
  friend bool operator<(FormatVersion a, FormatVersion b) {
    return a.major != b.major ? a.major < b.major : a.minor < b.minor;
  }
  friend bool operator<=(FormatVersion a, FormatVersion b) { return !(b < a); }
  /// "1.0"
  std::string text() const;
};

/// What a writer puts in "format": "liondance-plan/1" for {1, 0},
/// "liondance-plan/1.1" for {1, 1}.
std::string formatString(const std::string& kind, FormatVersion version);

/// Reads a "format" value. `known` lists the versions this reader knows,
/// oldest first (one major version). Throws InputError at (file, pointer)
/// when the text is not "liondance-<kind>/…", when its version is malformed,
/// or when the version is not known (a newer one names both versions).
FormatVersion parseFormat(const std::string& text, const std::string& kind, const std::vector<FormatVersion>& known,
                          const std::string& file, const std::string& pointer);

}  // namespace liondance
