#pragma once
// Reading one JSON object field by field, with defaults, range checks and
// errors that name the file and the JSON pointer of the field. Unknown keys
// are rejected by finish(), with the nearest known key suggested. Every stage
// parses its own section of the scene file with this reader.

#include <array>
#include <cstdint>
#include <initializer_list>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "liondance/base/enum_names.h"
#include "liondance/base/input_error.h"

namespace liondance {

/// Parses a whole JSON document. InputError for an empty text ("is empty"),
/// one that is not UTF-8 ("is not UTF-8 at byte N", from 0, with its line
/// and column), a syntax error (line and column), and a number too large for
/// a double such as 1e999 (its line, column and JSON pointer).
nlohmann::json parseJsonText(const std::string& text, const std::string& file);
/// The whole of an input file. InputError for a directory ("is a
/// directory"), a file that cannot be opened or read (the system's reason).
std::string readInputFile(const std::string& path);
/// Reads and parses a JSON file (readInputFile, then parseJsonText).
nlohmann::json readJsonFile(const std::string& path);

/// Serialises `value` for people and diffs: objects one key a line (a
/// "format" key first, the rest sorted), arrays of numbers or strings on one
/// line, two-space indent, a final newline. Deterministic.
std::string formatJson(const nlohmann::json& value);

/// RFC 6901 pointer of `key` under `parent` ("/a" + "b" -> "/a/b").
std::string childPointer(const std::string& parent, const std::string& key);
std::string childPointer(const std::string& parent, std::size_t index);

/// The known key closest to `key` by edit distance, or "" when none is close.
std::string nearestKey(const std::string& key, const std::set<std::string>& known);

class ObjectReader {
 public:
  /// Throws InputError unless `value` is a JSON object.
  ObjectReader(const nlohmann::json& value, std::string file, std::string pointer);
  /// The reader keeps a reference to `value`: a temporary would dangle.
  ObjectReader(nlohmann::json&& value, std::string file, std::string pointer) = delete;

  const std::string& file() const { return file_; }
  const std::string& pointer() const { return pointer_; }
  std::string pointerTo(const std::string& key) const { return childPointer(pointer_, key); }

  /// Marks `key` as known and tells whether it is present.
  bool has(const std::string& key);
  /// The raw value of a present key (marks it known); nullptr when absent.
  const nlohmann::json* raw(const std::string& key);

  /// A finite number in [min, max]; `fallback` when absent.
  double number(const std::string& key, double fallback, double min = -1e300, double max = 1e300);
  /// A finite number > 0.
  double positive(const std::string& key, double fallback);
  /// An integer in [min, max].
  std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t min, std::int64_t max);
  bool boolean(const std::string& key, bool fallback);
  /// A string; when `choices` is not empty it must be one of them.
  std::string string(const std::string& key, const std::string& fallback,
                     std::initializer_list<const char*> choices = {});
  /// A [min, max] pair of finite numbers with min <= max, both in [lo, hi].
  std::array<double, 2> range(const std::string& key, std::array<double, 2> fallback, double lo = -1e300,
                              double hi = 1e300);
  /// One of a name table's words, as its enum value; `fallback` when absent.
  template <typename Enum, std::size_t N>
  Enum name(const std::string& key, Enum fallback, const std::array<EnumName<Enum>, N>& table);
  /// The same for a required key.
  template <typename Enum, std::size_t N>
  Enum requiredName(const std::string& key, const std::array<EnumName<Enum>, N>& table) {
    required(key);
    return name(key, Enum{}, table);
  }
  /// A fixed-size array of finite numbers.
  template <std::size_t N>
  std::array<double, N> numbers(const std::string& key, std::array<double, N> fallback);
  /// An array of strings; `fallback` when absent. Each element that is not a
  /// string is an error at its own pointer, saying what it should hold (`what`).
  std::vector<std::string> strings(const std::string& key, const std::vector<std::string>& fallback = {},
                                   const std::string& what = "a string");
  /// A required key: fails naming it when absent.
  const nlohmann::json& required(const std::string& key);

  /// Rejects every key not asked about, suggesting the nearest known key.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

 private:
  double finiteNumber(const std::string& key, const nlohmann::json& v, const std::string& pointer) const;

  const nlohmann::json& value_;
  std::string file_;
  std::string pointer_;
  std::set<std::string> known_;
};

/// A finite JSON number at `pointer`, or an InputError.
double finiteNumberAt(const nlohmann::json& v, const std::string& file, const std::string& pointer);

template <typename Enum, std::size_t N>
Enum ObjectReader::name(const std::string& key, Enum fallback, const std::array<EnumName<Enum>, N>& table) {
  const nlohmann::json* v = raw(key);
  if (!v) return fallback;
  const std::string text = string(key, "");
  Enum out{};
  if (!tryParseName(table, text, out)) fail(key, unknownNameReason(table, text));
  return out;
}

template <std::size_t N>
std::array<double, N> ObjectReader::numbers(const std::string& key, std::array<double, N> fallback) {
  const nlohmann::json* v = raw(key);
  if (!v) return fallback;
  if (!v->is_array() || v->size() != N) fail(key, "must be an array of " + std::to_string(N) + " numbers");
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i)
    out[i] = finiteNumberAt((*v)[i], file_, childPointer(pointerTo(key), i));
  return out;
}

}  // namespace liondance
