#pragma once
// One table per settings section: each field's name, unit, range, default
// and meaning, written once (in the manner of Recast's rcConfig comments:
// `[Limit: >=0] [Units: vx]` on every field). The table drives
//   - reading the section (readSettings, ObjectReader's error conventions),
//   - writing it resolved (settingsToJson: `liondance scene --resolved`),
//   - the listing `liondance scene --settings` and the READMEs' tables
//     (settingsMarkdown; a test fails when a README's table differs).
// Relations between fields (far > near, jump_reach > step_reach, ...) are
// not the table's: each section checks them in code after the table pass.
//
//   const SettingsTable<Foo> kFoo{"foo", Wording::kWithValue, {
//       number<&Foo::speed>("speed", "m/s", inRange(0.1, 4.0), "how fast it goes"),
//       boolean<&Foo::loud>("loud", "", "whether it shouts")}};

#include <array>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "liondance/base/enum_names.h"
#include "liondance/base/format.h"
#include "liondance/base/json.h"

namespace liondance {

/// An end of a range that is not there: |v| <= 1e300 is what ObjectReader
/// accepts as a finite number anyway.
constexpr double kUnbounded = 1e300;

/// The values a number may take: [min, max], either end open or absent.
struct Bounds {
  double min = -kUnbounded;
  double max = kUnbounded;
  bool open_min = false;  ///< min itself is not allowed
  bool open_max = false;  ///< max itself is not allowed

  bool hasMin() const { return min > -kUnbounded; }
  bool hasMax() const { return max < kUnbounded; }
  bool contains(double v) const { return (open_min ? v > min : v >= min) && (open_max ? v < max : v <= max); }
};
constexpr Bounds anyNumber() { return {}; }
constexpr Bounds inRange(double min, double max, bool open_min = false, bool open_max = false) {
  return {min, max, open_min, open_max};
}
constexpr Bounds atLeast(double min) { return {min, kUnbounded, false, false}; }
constexpr Bounds above(double min) { return {min, kUnbounded, true, false}; }

/// How a section words a value out of range. Two, as the sections were
/// written: the scene's own sections and the animation's give the value
/// ("must be in [0, 90] (got 95)", "must be > 0 (got 0)"), the render
/// section names the unit ("must be in (1, 170) degrees", "must be
/// 16..8192 pixels").
enum class Wording { kWithValue, kWithUnit };

enum class SettingKind { kNumber, kInteger, kBoolean, kChoice, kInterval, kNumbers, kPoint, kColour, kText };

template <typename S>
struct Setting {
  const char* key = "";
  const char* unit = "";     ///< "m", "s", "degrees", ... ; "" for none
  Bounds bounds;             ///< numbers and integers; each element of intervals, arrays and colours
  const char* meaning = "";  ///< one line, Markdown
  /// The default when it is not the default-constructed struct's value
  /// (derived from other fields or the scene); "{}" stands for that value.
  const char* default_rule = nullptr;
  SettingKind kind = SettingKind::kNumber;
  void (*read)(const Setting&, ObjectReader&, S&, Wording) = nullptr;
  nlohmann::json (*write)(const S&) = nullptr;
  /// Integers: the values allowed when not every one in bounds is ("1, 2, 4,
  /// 8 or 16"), with `allowed` the test. Arrays: what an element's error
  /// adds in parentheses ("0: automatic").
  const char* note = nullptr;
  bool (*allowed)(std::int64_t) = nullptr;
  /// Choices only: the words, quoted for Markdown ("`a`, `b`").
  std::string (*choices)() = nullptr;

  /// The same field with a documented rule for its default.
  Setting withDefault(const char* rule) const {
    Setting f = *this;
    f.default_rule = rule;
    return f;
  }
};

template <typename S>
struct SettingsTable {
  const char* section;  ///< "dancer", "render.camera": the JSON path of the object
  Wording wording;
  std::vector<Setting<S>> fields;
};

/// A field as the docs show it; every value is Markdown.
struct SettingDoc {
  std::string name;  ///< "dancer.leg_length"
  std::string unit;
  std::string range;
  std::string default_value;
  std::string meaning;
};

/// Why the integer `v` is not allowed for `f` in Wording::kWithUnit ("must
/// be 16..8192 pixels", "must be 1, 2, 4, 8 or 16"), or "".
template <typename S>
std::string integerReason(const Setting<S>& f, std::int64_t v) {
  if (f.allowed) return f.allowed(v) ? "" : std::string("must be ") + f.note;
  const std::int64_t lo = f.bounds.hasMin() ? static_cast<std::int64_t>(f.bounds.min) : INT64_MIN;
  const std::int64_t hi = f.bounds.hasMax() ? static_cast<std::int64_t>(f.bounds.max) : INT64_MAX;
  if (v >= lo && v <= hi) return "";
  return "must be " + std::to_string(lo) + ".." + std::to_string(hi) + (*f.unit ? " " : "") + f.unit;
}
/// "[0, 1]", "(1, 170)", "> 0", ">= 0", "any".
std::string boundsText(const Bounds& bounds);
/// Why `v` is out of `bounds` in `wording` ("" when it is inside).
std::string outOfBoundsReason(const Bounds& bounds, double v, Wording wording, const std::string& unit);
/// A resolved value as the docs show it: numbers in %g form, arrays
/// "[1, 1, 1, 4]", strings in backticks.
std::string docValue(const nlohmann::json& value);
/// The rows as a Markdown table (field, unit, range, default, meaning),
/// with a final newline.
std::string settingsMarkdown(const std::vector<SettingDoc>& rows);

namespace settings_detail {

template <typename M>
struct MemberOf;
template <typename C, typename T>
struct MemberOf<T C::*> {
  using Class = C;
  using Type = T;
};

/// A number read with the section's wording. kWithValue reads through
/// ObjectReader's own range checks (so its messages stay the reader's).
inline double readNumber(ObjectReader& r, const char* key, double fallback, const Bounds& b, Wording w,
                         const char* unit) {
  if (w == Wording::kWithValue && !b.open_min && !b.open_max) return r.number(key, fallback, b.min, b.max);
  if (w == Wording::kWithValue && b.open_min && b.min == 0.0 && !b.hasMax()) return r.positive(key, fallback);
  const double v = r.number(key, fallback);
  if (r.has(key))
    if (const std::string why = outOfBoundsReason(b, v, w, unit); !why.empty()) r.fail(key, why);
  return v;
}

inline std::array<double, 3> arr(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

template <typename S>
Setting<S> field(const char* key, const char* unit, Bounds bounds, const char* meaning, SettingKind kind) {
  Setting<S> out;
  out.key = key;
  out.unit = unit;
  out.bounds = bounds;
  out.meaning = meaning;
  out.kind = kind;
  return out;
}

}  // namespace settings_detail

/// A floating-point field.
template <auto M, typename S = typename settings_detail::MemberOf<decltype(M)>::Class>
Setting<S> number(const char* key, const char* unit, Bounds bounds, const char* meaning) {
  Setting<S> out = settings_detail::field<S>(key, unit, bounds, meaning, SettingKind::kNumber);
  out.read = [](const Setting<S>& f, ObjectReader& r, S& s, Wording w) {
    s.*M = settings_detail::readNumber(r, f.key, s.*M, f.bounds, w, f.unit);
  };
  out.write = [](const S& s) { return nlohmann::json(s.*M); };
  return out;
}

/// An integer field (int or std::uint64_t member): read as an integer in
/// `bounds`, then, where `allowed` is given, one of those values.
template <auto M, typename S = typename settings_detail::MemberOf<decltype(M)>::Class>
Setting<S> integer(const char* key, const char* unit, Bounds bounds, const char* meaning,
                   const char* allowed_text = nullptr, bool (*allowed)(std::int64_t) = nullptr) {
  using T = typename settings_detail::MemberOf<decltype(M)>::Type;
  Setting<S> out = settings_detail::field<S>(key, unit, bounds, meaning, SettingKind::kInteger);
  out.note = allowed_text;
  out.allowed = allowed;
  out.read = [](const Setting<S>& f, ObjectReader& r, S& s, Wording w) {
    if (w == Wording::kWithValue) {
      const std::int64_t lo = f.bounds.hasMin() ? static_cast<std::int64_t>(f.bounds.min) : INT64_MIN;
      const std::int64_t hi = f.bounds.hasMax() ? static_cast<std::int64_t>(f.bounds.max) : INT64_MAX;
      s.*M = static_cast<T>(r.integer(f.key, static_cast<std::int64_t>(s.*M), lo, hi));
      return;
    }
    // kWithUnit: any 32-bit integer, then the range in words.
    const std::int64_t v = r.integer(f.key, static_cast<std::int64_t>(s.*M), INT32_MIN, INT32_MAX);
    if (const std::string why = integerReason(f, v); !why.empty()) r.fail(f.key, why);
    s.*M = static_cast<T>(v);
  };
  out.write = [](const S& s) { return nlohmann::json(s.*M); };
  return out;
}

template <auto M, typename S = typename settings_detail::MemberOf<decltype(M)>::Class>
Setting<S> boolean(const char* key, const char* unit, const char* meaning) {
  Setting<S> out = settings_detail::field<S>(key, unit, Bounds{}, meaning, SettingKind::kBoolean);
  out.read = [](const Setting<S>& f, ObjectReader& r, S& s, Wording) { s.*M = r.boolean(f.key, s.*M); };
  out.write = [](const S& s) { return nlohmann::json(s.*M); };
  return out;
}

/// One word of an enum's name table.
template <auto M, const auto& Names, typename S = typename settings_detail::MemberOf<decltype(M)>::Class>
Setting<S> choice(const char* key, const char* meaning) {
  Setting<S> out = settings_detail::field<S>(key, "", Bounds{}, meaning, SettingKind::kChoice);
  out.read = [](const Setting<S>& f, ObjectReader& r, S& s, Wording) { s.*M = r.name(f.key, s.*M, Names); };
  out.write = [](const S& s) { return nlohmann::json(nameOf(Names, s.*M)); };
  out.choices = [] {
    std::string words;
    for (const auto& entry : Names) words += (words.empty() ? "`" : ", `") + std::string(entry.name) + "`";
    return words;
  };
  return out;
}

/// A [min, max] pair kept in two members, each element in `bounds`.
template <auto Min, auto Max, typename S = typename settings_detail::MemberOf<decltype(Min)>::Class>
Setting<S> interval(const char* key, const char* unit, Bounds bounds, const char* meaning) {
  Setting<S> out = settings_detail::field<S>(key, unit, bounds, meaning, SettingKind::kInterval);
  out.read = [](const Setting<S>& f, ObjectReader& r, S& s, Wording) {
    const auto v = r.range(f.key, {s.*Min, s.*Max}, f.bounds.min, f.bounds.max);
    s.*Min = v[0];
    s.*Max = v[1];
  };
  out.write = [](const S& s) { return nlohmann::json::array({s.*Min, s.*Max}); };
  return out;
}

/// A fixed-size array of numbers, each at least bounds.min: an element
/// below it fails at its own pointer with "must be >= min (note)".
template <auto M, typename S = typename settings_detail::MemberOf<decltype(M)>::Class>
Setting<S> numbers(const char* key, const char* unit, Bounds bounds, const char* meaning,
                   const char* note = nullptr) {
  Setting<S> out = settings_detail::field<S>(key, unit, bounds, meaning, SettingKind::kNumbers);
  out.note = note;
  out.read = [](const Setting<S>& f, ObjectReader& r, S& s, Wording) {
    s.*M = r.numbers(f.key, s.*M);
    for (std::size_t i = 0; i < (s.*M).size(); ++i)
      if ((s.*M)[i] < f.bounds.min)
        throw InputError(r.file(), childPointer(r.pointerTo(f.key), i),
                         "must be >= " + formatShort(f.bounds.min) +
                             (f.note ? std::string(" (") + f.note + ")" : std::string()));
  };
  out.write = [](const S& s) { return nlohmann::json(s.*M); };
  return out;
}

/// A point or direction [x, y, z] (glm::dvec3 member), any finite numbers.
template <auto M, typename S = typename settings_detail::MemberOf<decltype(M)>::Class>
Setting<S> point(const char* key, const char* unit, const char* meaning) {
  Setting<S> out = settings_detail::field<S>(key, unit, Bounds{}, meaning, SettingKind::kPoint);
  out.read = [](const Setting<S>& f, ObjectReader& r, S& s, Wording) {
    const auto v = r.numbers<3>(f.key, settings_detail::arr(s.*M));
    s.*M = {v[0], v[1], v[2]};
  };
  out.write = [](const S& s) { return nlohmann::json(settings_detail::arr(s.*M)); };
  return out;
}

/// A linear RGB colour (glm::dvec3 member), every component >= 0.
template <auto M, typename S = typename settings_detail::MemberOf<decltype(M)>::Class>
Setting<S> colour(const char* key, const char* meaning) {
  Setting<S> out = settings_detail::field<S>(key, "linear RGB", atLeast(0.0), meaning, SettingKind::kColour);
  out.read = [](const Setting<S>& f, ObjectReader& r, S& s, Wording) {
    const auto v = r.numbers<3>(f.key, settings_detail::arr(s.*M));
    s.*M = {v[0], v[1], v[2]};
    if (v[0] < 0.0 || v[1] < 0.0 || v[2] < 0.0) r.fail(f.key, "colour components must be >= 0 (linear RGB)");
  };
  out.write = [](const S& s) { return nlohmann::json(settings_detail::arr(s.*M)); };
  return out;
}

/// A string as written (std::string member); what it means (a path to
/// resolve, a default to fill in) is the section's code.
template <auto M, typename S = typename settings_detail::MemberOf<decltype(M)>::Class>
Setting<S> text(const char* key, const char* unit, const char* meaning) {
  Setting<S> out = settings_detail::field<S>(key, unit, Bounds{}, meaning, SettingKind::kText);
  out.read = [](const Setting<S>& f, ObjectReader& r, S& s, Wording) { s.*M = r.string(f.key, s.*M); };
  out.write = [](const S& s) { return nlohmann::json(s.*M); };
  return out;
}

/// Reads every field of `table` that `reader` holds into `s`, in the
/// table's order (the first bad field is the one reported); absent fields
/// keep their value in `s`. Does not call finish(): the section may read
/// sub-objects and check relations first.
template <typename S>
void readSettings(const SettingsTable<S>& table, ObjectReader& reader, S& s) {
  for (const Setting<S>& f : table.fields) f.read(f, reader, s, table.wording);
}

/// Every field of `table` with its value in `s`, added to `out`.
template <typename S>
void settingsToJson(const SettingsTable<S>& table, const S& s, nlohmann::json& out) {
  for (const Setting<S>& f : table.fields) out[f.key] = f.write(s);
}

/// The table as the docs show it; `defaults` gives the default column
/// (a default-constructed S unless the section says otherwise).
template <typename S>
std::vector<SettingDoc> describeSettings(const SettingsTable<S>& table, const S& defaults = S{}) {
  std::vector<SettingDoc> rows;
  for (const Setting<S>& f : table.fields) {
    SettingDoc d;
    d.name = std::string("`") + table.section + "." + f.key + "`";
    d.unit = f.unit;
    d.meaning = f.meaning;
    const std::string value = docValue(f.write(defaults));
    if (f.default_rule) {
      d.default_value = f.default_rule;
      const std::size_t at = d.default_value.find("{}");
      if (at != std::string::npos) d.default_value.replace(at, 2, value);
    } else {
      d.default_value = value;
    }
    const std::string each = f.bounds.hasMin() || f.bounds.hasMax() ? ", each " + boundsText(f.bounds) : "";
    switch (f.kind) {
      case SettingKind::kNumber:
        d.range = boundsText(f.bounds);
        break;
      case SettingKind::kInteger:
        d.range = f.allowed ? f.note : "integer " + boundsText(f.bounds);
        break;
      case SettingKind::kBoolean:
        d.range = "`true`, `false`";
        break;
      case SettingKind::kChoice:
        d.range = f.choices();
        break;
      case SettingKind::kInterval:
        d.range = "[min, max]" + each;
        break;
      case SettingKind::kNumbers:
        d.range = std::to_string(f.write(defaults).size()) + " numbers" + each;
        break;
      case SettingKind::kPoint:
        d.range = "[x, y, z]";
        break;
      case SettingKind::kColour:
        d.range = "[r, g, b]" + each;
        break;
      case SettingKind::kText:
        d.range = "text";
        break;
    }
    rows.push_back(std::move(d));
  }
  return rows;
}

}  // namespace liondance
