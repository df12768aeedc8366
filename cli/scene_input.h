#pragma once
// The scene every subcommand starts from: a file, or the built-in default
// scene (scenes/default.json, compiled into the program so the two never
// drift), with --set overrides applied and checked exactly like the file.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "liondance/planner/scene.h"

namespace liondance::cli {

struct SceneInput {
  std::string path;               ///< "" : the built-in default scene
  std::vector<std::string> sets;  ///< --set POINTER=VALUE, in order
};

/// Registers the positional SCENE (required unless `optional`) and --set.
void addSceneInput(CLI::App& sub, SceneInput& input, bool optional, const std::string& help);

/// Reads the scene, applies the overrides, validates. InputError otherwise.
Scene loadSceneInput(const SceneInput& input);

/// The scene as `liondance scene --resolved` writes it: every section
/// (animation and render too) with its defaults filled in. InputError for a
/// section that is wrong.
nlohmann::json resolvedSceneJson(const Scene& scene);
/// The defaults overrides fill in (SceneResolver): `file`'s document, parsed
/// and resolved section by section (a section that does not parse gives none).
SceneResolver sceneResolver(const std::string& file);

/// What errors and messages call the scene: its path, or the built-in's name.
std::string sceneLabel(const SceneInput& input);

/// The text of scenes/default.json as built into the program.
const std::string& defaultSceneText();
/// The file name errors give for the built-in scene.
constexpr const char* kDefaultSceneLabel = "(built-in) default.json";

}  // namespace liondance::cli
