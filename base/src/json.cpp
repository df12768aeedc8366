#include "liondance/base/json.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace liondance {
namespace {

std::string describe(const nlohmann::json& v) {
  std::string s = v.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

std::string formatNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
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

nlohmann::json parseJsonText(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    std::string reason = "malformed JSON at " + lineColumn(text, at);
    const std::size_t begin = at >= 8 ? at - 8 : 0;
    const std::string near = text.substr(begin, 16);
    if (near.find("NaN") != std::string::npos || near.find("Infinity") != std::string::npos)
      reason += ": NaN and Infinity are not JSON numbers";
    else
      reason += std::string(": ") + e.what();
    throw InputError(file, "", reason);
  } catch (const nlohmann::json::out_of_range& e) {
    // nlohmann rejects numbers that overflow a double, such as 1e999.
    throw InputError(file, "", std::string("a number is not finite: ") + e.what());
  }
}

nlohmann::json readJsonFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "cannot read the file");
  return parseJsonText(text.str(), path);
}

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
      reason += "in [" + formatNumber(min) + ", " + formatNumber(max) + "]";
    else if (min > -1e300)
      reason += ">= " + formatNumber(min);
    else
      reason += "<= " + formatNumber(max);
    fail(key, reason + " (got " + formatNumber(d) + ")");
  }
  return d;
}

double ObjectReader::positive(const std::string& key, double fallback) {
  const nlohmann::json* v = raw(key);
  if (!v) return fallback;
  const double d = finiteNumber(key, *v, pointerTo(key));
  if (!(d > 0.0)) fail(key, "must be > 0 (got " + formatNumber(d) + ")");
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
      throw InputError(file_, childPointer(pointerTo(key), i),
                       "must be in [" + formatNumber(lo) + ", " + formatNumber(hi) + "] (got " +
                           formatNumber(out[i]) + ")");
  }
  if (out[0] > out[1])
    fail(key, "min must not exceed max (got [" + formatNumber(out[0]) + ", " + formatNumber(out[1]) + "])");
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
