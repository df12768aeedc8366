#include "liondance/base/format_version.h"

#include <cstdlib>

namespace liondance {

namespace {

/// A non-negative decimal integer without sign, leading zeros or spaces.
bool parseNumber(const std::string& text, int& out) {
  if (text.empty() || text.size() > 6 || (text.size() > 1 && text[0] == '0')) return false;
  for (char c : text)
    if (c < '0' || c > '9') return false;
  out = std::atoi(text.c_str());
  return true;
}

}  // namespace

std::string FormatVersion::text() const { return std::to_string(major) + "." + std::to_string(minor); }

std::string formatString(const std::string& kind, FormatVersion version) {
  return "liondance-" + kind + "/" +
         (version.minor == 0 ? std::to_string(version.major) : version.text());
}

FormatVersion parseFormat(const std::string& text, const std::string& kind, const std::vector<FormatVersion>& known,
                          const std::string& file, const std::string& pointer) {
  const std::string prefix = "liondance-" + kind + "/";
  const FormatVersion newest = known.back();
  const std::string expected = "must be \"" + formatString(kind, newest) + "\"";
  if (text.compare(0, prefix.size(), prefix) != 0)
    throw InputError(file, pointer, expected + " (a liondance " + kind + " file), not \"" + text + "\"");
  const std::string version = text.substr(prefix.size());
  const std::size_t dot = version.find('.');
  FormatVersion v;
  v.minor = 0;
  if (!parseNumber(version.substr(0, dot), v.major) ||
      (dot != std::string::npos && !parseNumber(version.substr(dot + 1), v.minor)))
    throw InputError(file, pointer, expected + ": \"" + text + "\" has no <major>.<minor> version");
  for (const FormatVersion& k : known)
    if (k == v) return v;
  if (newest < v)
    throw InputError(file, pointer,
                     "version " + v.text() + " is newer than this program reads (" + newest.text() +
                         "): upgrade liondance to read \"" + text + "\"");
  const std::string reads =
      known.size() == 1 ? newest.text() : "versions " + known.front().text() + " to " + newest.text();
  throw InputError(file, pointer, "version " + v.text() + " of \"" + text + "\" is not one this program reads (it reads " + reads + ")");
}

}  // namespace liondance
