#include "scene_input.h"

#include "liondance/base/json.h"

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
    return parseScene(parseJsonText(defaultSceneText(), kDefaultSceneLabel), kDefaultSceneLabel, overrides);
  return parseScene(readJsonFile(input.path), input.path, overrides);
}

std::string sceneLabel(const SceneInput& input) {
  return input.path.empty() ? kDefaultSceneLabel : input.path;
}

}  // namespace liondance::cli
