#include "liondance/base/json.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "liondance/base/format.h"

namespace liondance {
namespace {

std::string describe(const nlohmann::json& v) {
  std::string s = v.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

/// Edits (insert, delete, substitute, swap two neighbours) from `a` to `b`:
/// the optimal string alignment distance, so "widht" is one swap from "width".
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] =
          std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// Line and column (1-based) of byte offset `position` in `text`.
std::string lineColumn(const std::string& text, std::size_t position) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < position && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

namespace {

/// Byte offset of the first byte that does not begin a well-formed UTF-8
/// sequence (RFC 3629: no overlong forms, no surrogates, nothing past
/// U+10FFFF), or npos when the whole text is UTF-8.
std::size_t firstNonUtf8Byte(const std::string& text) {
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    std::uint32_t code = 0;
    if (c >= 0xC2 && c <= 0xDF) {
      length = 2;
      code = c & 0x1Fu;
    } else if (c >= 0xE0 && c <= 0xEF) {
      length = 3;
      code = c & 0x0Fu;
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4;
      code = c & 0x07u;
    } else {
      return i;
    }
    if (n - i < length) return i;
    for (std::size_t k = 1; k < length; ++k) {
      const auto d = static_cast<unsigned char>(text[i + k]);
      if ((d & 0xC0u) != 0x80u) return i;
      code = (code << 6) | (d & 0x3Fu);
    }
    if ((length == 3 && (code < 0x800 || (code >= 0xD800 && code <= 0xDFFF))) ||
        (length == 4 && (code < 0x10000 || code > 0x10FFFF)))
      return i;
    i += length;
  }
  return std::string::npos;
}

/// Builds the document like nlohmann's own DOM parser and keeps, for an
/// error, where the parser was: the byte offset, the token, and the JSON
/// pointer of the value being read (nlohmann's out_of_range error for a
/// number such as 1e999 carries neither).
class LocatingParser {
 public:
  using json = nlohmann::json;
  explicit LocatingParser(json& result) : dom_(result, false) {}

  bool null() { return value(dom_.null()); }
  bool boolean(bool v) { return value(dom_.boolean(v)); }
  bool number_integer(json::number_integer_t v) { return value(dom_.number_integer(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return value(dom_.number_unsigned(v)); }
  bool number_float(json::number_float_t v, const json::string_t& s) {
    return value(dom_.number_float(v, s));
  }
  bool string(json::string_t& v) { return value(dom_.string(v)); }
  bool binary(json::binary_t& v) { return value(dom_.binary(v)); }
  bool start_object(std::size_t n) {
    levels_.push_back(Level{false, 0, std::string()});
    return dom_.start_object(n);
  }
  bool key(json::string_t& k) {
    levels_.back().key = k;
    return dom_.key(k);
  }
  bool end_object() {
    levels_.pop_back();
    return value(dom_.end_object());
  }
  bool start_array(std::size_t n) {
    levels_.push_back(Level{true, 0, std::string()});
    return dom_.start_array(n);
  }
  bool end_array() {
    levels_.pop_back();
    return value(dom_.end_array());
  }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) {
    position_ = position;
    token_ = token;
    id_ = e.id;
    what_ = e.what();
    for (const Level& level : levels_)
      pointer_ = level.array ? childPointer(pointer_, level.index) : childPointer(pointer_, level.key);
    return false;
  }

  std::size_t position() const { return position_; }  ///< bytes read when the error was found
  const std::string& token() const { return token_; }
  int id() const { return id_; }  ///< nlohmann's exception id: 101.. syntax, 406 number overflow
  const std::string& what() const { return what_; }
  const std::string& pointer() const { return pointer_; }

 private:
  struct Level {
    bool array;
    std::size_t index;  ///< of the next element (arrays)
    std::string key;    ///< the last key read (objects)
  };
  /// A value is complete: the next one in an array has the next index.
  bool value(bool ok) {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().index;
    return ok;
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::vector<Level> levels_;
  std::size_t position_ = 0;
  std::string token_;
  int id_ = 0;
  std::string what_;
  std::string pointer_;
};

}  // namespace

nlohmann::json parseJsonText(const std::string& text, const std::string& file) {
  if (text.empty()) throw InputError(file, "", "is empty");
  const std::size_t bad = firstNonUtf8Byte(text);
  if (bad != std::string::npos) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned>(static_cast<unsigned char>(text[bad])));
    std::string reason =
        "is not UTF-8 at byte " + std::to_string(bad) + " (" + lineColumn(text, bad) + ": " + byte + ")";
    const auto first = static_cast<unsigned char>(text[0]);
    const auto second = text.size() > 1 ? static_cast<unsigned char>(text[1]) : 0;
    if ((first == 0xFF && second == 0xFE) || (first == 0xFE && second == 0xFF))
      reason += "; it starts with a UTF-16 byte order mark: save it as UTF-8";
    throw InputError(file, "", reason);
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(file, "", "holds only white space, no JSON value");
  nlohmann::json result;
  LocatingParser parser(result);
  if (nlohmann::json::sax_parse(text, &parser)) return result;
  if (parser.id() == 406) {
    // Overflow is found once the whole number is read: it starts one
    // token's length back.
    const std::size_t length = parser.token().size();
    const std::size_t at = parser.position() >= length ? parser.position() - length : 0;
    throw InputError(file, parser.pointer(),
                     "the number " + parser.token() + " at " + lineColumn(text, at) +
                         " is too large for a double (beyond +-1.8e308)");
  }
  // The position is just past the offending character.
  const std::size_t at = parser.position() > 0 ? parser.position() - 1 : 0;
  std::string reason = "malformed JSON at " + lineColumn(text, at);
  const std::size_t begin = at >= 8 ? at - 8 : 0;
  const std::string near = text.substr(begin, 16);
  if (near.find("NaN") != std::string::npos || near.find("Infinity") != std::string::npos)
    reason += ": NaN and Infinity are not JSON numbers";
  else
    reason += ": " + parser.what();
  throw InputError(file, "", reason);
}

std::string readInputFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw InputError(path, "", std::string("cannot open the file for reading: ") + std::strerror(errno));
  struct stat status {};
  if (::fstat(fd, &status) == 0 && S_ISDIR(status.st_mode)) {
    ::close(fd);
    throw InputError(path, "", "is a directory, not a file");
  }
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      throw InputError(path, "", std::string("cannot read the file: ") + std::strerror(error));
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

nlohmann::json readJsonFile(const std::string& path) { return parseJsonText(readInputFile(path), path); }

namespace {

void formatInto(const nlohmann::json& v, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  if (v.is_object()) {
    if (v.empty()) {
      out += "{}";
      return;
    }
    std::vector<std::string> keys;
    if (v.contains("format")) keys.push_back("format");
    for (auto it = v.begin(); it != v.end(); ++it)
      if (it.key() != "format") keys.push_back(it.key());
    out += "{\n";
    for (std::size_t i = 0; i < keys.size(); ++i) {
      out += pad + nlohmann::json(keys[i]).dump() + ": ";
      formatInto(v.at(keys[i]), indent + 2, out);
      out += i + 1 < keys.size() ? ",\n" : "\n";
    }
    out += std::string(static_cast<std::size_t>(indent), ' ') + "}";
  } else if (v.is_array()) {
    const bool flat =
        std::all_of(v.begin(), v.end(), [](const nlohmann::json& e) { return e.is_primitive(); });
    if (flat) {
      out += "[";
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i].dump();
      out += "]";
      return;
    }
    out += "[\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
      out += pad;
      formatInto(v[i], indent + 2, out);
      out += i + 1 < v.size() ? ",\n" : "\n";
    }
    out += std::string(static_cast<std::size_t>(indent), ' ') + "]";
  } else {
    out += v.dump();
  }
}

}  // namespace

std::string formatJson(const nlohmann::json& value) {
  std::string out;
  formatInto(value, 0, out);
  return out + "\n";
}

std::string childPointer(const std::string& parent, const std::string& key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~')
      escaped += "~0";
    else if (c == '/')
      escaped += "~1";
    else
      escaped += c;
  }
  return parent + "/" + escaped;
}

std::string childPointer(const std::string& parent, std::size_t index) {
  return parent + "/" + std::to_string(index);
}

std::string nearestKey(const std::string& key, const std::set<std::string>& known) {
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const std::string& k : known) {
    const std::size_t d = editDistance(key, k);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  // Close enough to be a typo: at most a third of the longer name differs.
  const std::size_t longest = std::max(key.size(), best.size());
  return best_distance * 3 <= longest + 1 ? best : std::string();
}

double finiteNumberAt(const nlohmann::json& v, const std::string& file, const std::string& pointer) {
  if (!v.is_number()) throw InputError(file, pointer, "must be a number (got " + describe(v) + ")");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(file, pointer, "must be a finite number (got " + describe(v) + ")");
  return d;
}

ObjectReader::ObjectReader(const nlohmann::json& value, std::string file, std::string pointer)
    : value_(value), file_(std::move(file)), pointer_(std::move(pointer)) {
  if (!value_.is_object())
    throw InputError(file_, pointer_, "must be a JSON object (got " + describe(value_) + ")");
}

bool ObjectReader::has(const std::string& key) {
  known_.insert(key);
  return value_.contains(key);
}

const nlohmann::json* ObjectReader::raw(const std::string& key) {
  known_.insert(key);
  auto it = value_.find(key);
  return it == value_.end() ? nullptr : &*it;
}

const nlohmann::json& ObjectReader::required(const std::string& key) {
  const nlohmann::json* v = raw(key);
  if (!v)
    throw InputError(file_, pointer_.empty() ? std::string() : pointer_,
                     "missing required key \"" + key + "\"");
  return *v;
}

void ObjectReader::fail(const std::string& key, const std::string& reason) const {
  throw InputError(file_, key.empty() ? pointer_ : pointerTo(key), reason);
}

double ObjectReader::finiteNumber(const std::string& /*key*/, const nlohmann::json& v,
                                  const std::string& pointer) const {
  return finiteNumberAt(v, file_, pointer);
}

double ObjectReader::number(const std::string& key, double fallback, double min, double max) {
  const nlohmann::json* v = raw(key);
  if (!v) return fallback;
  const double d = finiteNumber(key, *v, pointerTo(key));
  if (d < min || d > max) {
    std::string reason = "must be ";
    if (min > -1e300 && max < 1e300)
      reason += "in [" + formatShort(min) + ", " + formatShort(max) + "]";
    else if (min > -1e300)
      reason += ">= " + formatShort(min);
    else
      reason += "<= " + formatShort(max);
    fail(key, reason + " (got " + formatShort(d) + ")");
  }
  return d;
}

double ObjectReader::positive(const std::string& key, double fallback) {
  const nlohmann::json* v = raw(key);
  if (!v) return fallback;
  const double d = finiteNumber(key, *v, pointerTo(key));
  if (!(d > 0.0)) fail(key, "must be > 0 (got " + formatShort(d) + ")");
  return d;
}

std::int64_t ObjectReader::integer(const std::string& key, std::int64_t fallback, std::int64_t min,
                                   std::int64_t max) {
  const nlohmann::json* v = raw(key);
  if (!v) return fallback;
  const double d = finiteNumber(key, *v, pointerTo(key));
  if (std::floor(d) != d) fail(key, "must be an integer (got " + describe(*v) + ")");
  // In range of an int64 before the cast (2^63 itself is not: double(INT64_MAX)
  // rounds up to it), then against the bounds exactly.
  const bool representable = d >= -9223372036854775808.0 && d < 9223372036854775808.0;
  if (!representable || static_cast<std::int64_t>(d) < min || static_cast<std::int64_t>(d) > max)
    fail(key,
         "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "] (got " + describe(*v) + ")");
  return static_cast<std::int64_t>(d);
}

bool ObjectReader::boolean(const std::string& key, bool fallback) {
  const nlohmann::json* v = raw(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, "must be true or false (got " + describe(*v) + ")");
  return v->get<bool>();
}

std::string ObjectReader::string(const std::string& key, const std::string& fallback,
                                 std::initializer_list<const char*> choices) {
  const nlohmann::json* v = raw(key);
  if (!v) return fallback;
  if (!v->is_string()) fail(key, "must be a string (got " + describe(*v) + ")");
  std::string s = v->get<std::string>();
  if (choices.size() == 0) return s;
  std::string list;
  for (const char* c : choices) {
    if (s == c) return s;
    list += list.empty() ? std::string("\"") + c + "\"" : std::string(", \"") + c + "\"";
  }
  fail(key, "must be one of " + list + " (got \"" + s + "\")");
}

std::vector<std::string> ObjectReader::strings(const std::string& key,
                                               const std::vector<std::string>& fallback,
                                               const std::string& what) {
  const nlohmann::json* v = raw(key);
  if (!v) return fallback;
  if (!v->is_array()) fail(key, "must be an array of strings");
  std::vector<std::string> out;
  out.reserve(v->size());
  for (std::size_t i = 0; i < v->size(); ++i) {
    if (!(*v)[i].is_string()) throw InputError(file_, childPointer(pointerTo(key), i), "must be " + what);
    out.push_back((*v)[i].get<std::string>());
  }
  return out;
}

std::array<double, 2> ObjectReader::range(const std::string& key, std::array<double, 2> fallback, double lo,
                                          double hi) {
  const nlohmann::json* v = raw(key);
  if (!v) return fallback;
  if (!v->is_array() || v->size() != 2) fail(key, "must be an array [min, max] of two numbers");
  std::array<double, 2> out{};
  for (std::size_t i = 0; i < 2; ++i) {
    out[i] = finiteNumberAt((*v)[i], file_, childPointer(pointerTo(key), i));
    if (out[i] < lo || out[i] > hi)
      throw InputError(
          file_, childPointer(pointerTo(key), i),
          "must be in [" + formatShort(lo) + ", " + formatShort(hi) + "] (got " + formatShort(out[i]) + ")");
  }
  if (out[0] > out[1])
    fail(key, "min must not exceed max (got [" + formatShort(out[0]) + ", " + formatShort(out[1]) + "])");
  return out;
}

void ObjectReader::finish() const {
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    if (known_.count(it.key())) continue;
    std::string reason = "unknown key \"" + it.key() + "\"";
    const std::string near = nearestKey(it.key(), known_);
    if (!near.empty()) reason += "; did you mean \"" + near + "\"?";
    throw InputError(file_, pointerTo(it.key()), reason);
  }
}

}  // namespace liondance
