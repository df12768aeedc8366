#include "flags.h"

#include <cctype>
#include <cstring>

namespace liondance::cli {
namespace {

bool nameCharacter(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '-';
}

/// `text` with each whole-word `from` replaced by `to`.
std::string replaceWord(const std::string& text, const std::string& from, const std::string& to) {
  std::string out;
  std::size_t begin = 0;
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + 1)) {
    const std::size_t end = at + from.size();
    if ((at > 0 && nameCharacter(text[at - 1])) || (end < text.size() && nameCharacter(text[end]))) continue;
    out += text.substr(begin, at - begin) + to;
    begin = end;
  }
  return out + text.substr(begin);
}

}  // namespace

const std::vector<SettingFlag>& settingFlags() {
  static const std::vector<SettingFlag> table{
      {"overrides", "--set"},   // planner: parseSceneOverride, applySceneOverrides
      {"frames", "--frames"},   // farm: parseFrameSpec
      {"shard", "--shard"},     // farm: parseShard, selectVariants; RenderOptions::shard
      {"only", "--only"},       // farm: selectVariants
      {"output", "--output"},   // offscreen: OutputNaming
      {"formats", "--format"},  // RenderOptions::formats
      {"png_compression", "--png-compression"},
      {"encode_threads", "--threads"},
      {"assets_roots", "--assets-root"},  // RenderOptions::assets_roots, confineSceneAssets
      {"render.size", "--size"},          // applyRenderOverrides: width, height
      {"render.samples", "--samples"},
  };
  return table;
}

InputError withFlags(const InputError& error) {
  std::string pointer = error.pointer();
  std::string reason = error.reason();
  for (const SettingFlag& entry : settingFlags()) {
    if (error.file().empty() && pointer == entry.setting) pointer = entry.flag;
    if (std::strpbrk(entry.setting, "_.")) reason = replaceWord(reason, entry.setting, entry.flag);
  }
  return InputError(error.file(), pointer, reason);
}

}  // namespace liondance::cli
