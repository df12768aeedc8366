#include "scene_input.h"

#include "liondance/animator/animator.h"
#include "liondance/base/input_error.h"
#include "liondance/base/json.h"
#include "liondance/offscreen/render_settings.h"

namespace liondance::cli {

void addSceneInput(CLI::App& sub, SceneInput& input, bool optional, const std::string& help) {
  CLI::Option* scene = sub.add_option("scene", input.path, help);
  if (!optional) scene->required();
  sub.add_option(
         "--set", input.sets,
         "Override a scene field: /json/pointer=value (JSON, or a bare string); repeatable, in order, "
         "checked like the file")
      ->take_last()
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

Scene loadSceneInput(const SceneInput& input) {
  std::vector<SceneOverride> overrides;
  for (const std::string& text : input.sets) overrides.push_back(parseSceneOverride(text));
  // The built-in scene's errors name it as their file; its asset paths (it
  // names none) would be relative to the working directory.
  if (input.path.empty())
    return parseScene(parseJsonText(defaultSceneText(), kDefaultSceneLabel), kDefaultSceneLabel, overrides,
                      sceneResolver(kDefaultSceneLabel));
  return parseScene(readJsonFile(input.path), input.path, overrides, sceneResolver(input.path));
}

nlohmann::json resolvedSceneJson(const Scene& scene) {
  nlohmann::json resolved = sceneToJson(scene);
  resolved["animation"] = animationSettingsToJson(parseAnimationSettings(scene));
  resolved["render"] = renderSettingsToJson(parseRenderSettings(scene));
  return resolved;
}

SceneResolver sceneResolver(const std::string& file) {
  return [file](const nlohmann::json& document) -> nlohmann::json {
    Scene scene;
    try {
      scene = parseScene(document, file);
    } catch (const InputError&) {
      return nullptr;  // the parse of the overridden document names the error
    }
    nlohmann::json resolved = sceneToJson(scene);
    // A wrong section has no defaults to give; the others still do.
    try {
      resolved["animation"] = animationSettingsToJson(parseAnimationSettings(scene));
    } catch (const InputError&) {
      resolved.erase("animation");
    }
    try {
      resolved["render"] = renderSettingsToJson(parseRenderSettings(scene));
    } catch (const InputError&) {
      resolved.erase("render");
    }
    return resolved;
  };
}

std::string sceneLabel(const SceneInput& input) {
  return input.path.empty() ? kDefaultSceneLabel : input.path;
}

}  // namespace liondance::cli
