#include "liondance/base/settings_table.h"

namespace liondance {

std::string boundsText(const Bounds& b) {
  if (b.hasMin() && b.hasMax())
    return std::string(b.open_min ? "(" : "[") + formatShort(b.min) + ", " + formatShort(b.max) +
           (b.open_max ? ")" : "]");
  if (b.hasMin()) return (b.open_min ? "> " : ">= ") + formatShort(b.min);
  if (b.hasMax()) return (b.open_max ? "< " : "<= ") + formatShort(b.max);
  return "any";
}

std::string outOfBoundsReason(const Bounds& b, double v, Wording wording, const std::string& unit) {
  if (b.contains(v)) return "";
  if (wording == Wording::kWithValue) {
    const std::string range = boundsText(b);
    return "must be " + (b.hasMin() && b.hasMax() ? "in " + range : range) + " (got " + formatShort(v) + ")";
  }
  if (!b.hasMax()) return std::string("must be ") + (b.open_min ? "> " : ">= ") + formatShort(b.min);
  return "must be in " + boundsText(b) + (unit.empty() ? "" : " " + unit);
}

std::string docValue(const nlohmann::json& value) {
  if (value.is_number_float()) return formatShort(value.get<double>());
  if (value.is_string())
    return value.get<std::string>().empty() ? "none" : "`" + value.get<std::string>() + "`";
  if (value.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < value.size(); ++i) out += (i ? ", " : "") + docValue(value[i]);
    return out + "]";
  }
  return value.dump();
}

std::string settingsMarkdown(const std::vector<SettingDoc>& rows) {
  std::string out = "| field | unit | range | default | meaning |\n|---|---|---|---|---|\n";
  for (const SettingDoc& d : rows)
    out += "| " + d.name + " | " + d.unit + " | " + d.range + " | " + d.default_value + " | " + d.meaning +
           " |\n";
  return out;
}

}  // namespace liondance
