#pragma once
// One name table per enum: the enum's values and the words files and command
// lines use for them. nameOf/parseName replace hand-written switches, and the
// error for an unknown word lists every choice, from the same table.

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

#include "liondance/base/input_error.h"

namespace liondance {

template <typename Enum>
struct EnumName {
  Enum value;
  const char* name;
};

/// A table's words quoted for messages: "\"a\", \"b\", \"c\"".
template <typename Enum, std::size_t N>
std::string listNames(const std::array<EnumName<Enum>, N>& table) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) out += (i > 0 ? ", \"" : "\"") + std::string(table[i].name) + "\"";
  return out;
}

/// The reason given for a word that is not in the table.
template <typename Enum, std::size_t N>
std::string unknownNameReason(const std::array<EnumName<Enum>, N>& table, const std::string& text) {
  return "must be one of " + listNames(table) + " (got \"" + text + "\")";
}

/// The word for `value`; std::logic_error when the table lacks it (a bug).
template <typename Enum, std::size_t N>
const char* nameOf(const std::array<EnumName<Enum>, N>& table, Enum value) {
  for (const auto& entry : table)
    if (entry.value == value) return entry.name;
  throw std::logic_error("enum value missing from its name table");
}

/// The value named `text`, or false.
template <typename Enum, std::size_t N>
bool tryParseName(const std::array<EnumName<Enum>, N>& table, const std::string& text, Enum& out) {
  for (const auto& entry : table)
    if (text == entry.name) {
      out = entry.value;
      return true;
    }
  return false;
}

/// The value named `text`; otherwise InputError at (file, pointer):
/// `must be one of "a", "b" (got "text")`.
template <typename Enum, std::size_t N>
Enum parseName(const std::array<EnumName<Enum>, N>& table, const std::string& text, const std::string& file,
               const std::string& pointer) {
  Enum out{};
  if (!tryParseName(table, text, out))
    throw InputError(file, pointer, unknownNameReason(table, text));
  return out;
}

}  // namespace liondance
