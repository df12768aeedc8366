// liondance scene [FILE] [--resolved] [--default] [--set POINTER=VALUE]...
// liondance scene --settings [SECTION]...

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "liondance/animator/animator.h"
#include "liondance/base/input_error.h"
#include "liondance/base/json.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/planner/scene.h"
#include "scene_input.h"

namespace liondance::cli {
namespace {

/// The rows of `sections` (every section when empty) as one Markdown table.
std::string settingsListing(std::vector<std::string> sections) {
  // A bare --settings comes through as one empty value.
  sections.erase(std::remove(sections.begin(), sections.end(), std::string()), sections.end());
  static const char* const kSections[] = {"dancer", "moves", "planner", "animation", "render"};
  std::vector<SettingDoc> rows;
  for (const char* name : kSections) {
    if (!sections.empty() && std::find(sections.begin(), sections.end(), name) == sections.end()) continue;
    std::vector<SettingDoc> more = std::string(name) == "animation" ? animationSettingsDocs()
                                   : std::string(name) == "render"  ? renderSettingsDocs()
                                                                    : sceneSettingsDocs(name);
    rows.insert(rows.end(), more.begin(), more.end());
  }
  for (const std::string& name : sections)
    if (std::find(std::begin(kSections), std::end(kSections), name) == std::end(kSections))
      throw InputError::option(
          "--settings", "must name dancer, moves, planner, animation or render (got \"" + name + "\")");
  return settingsMarkdown(rows);
}

}  // namespace

CommandRun addSceneCommand(CLI::App& app) {
  struct Options {
    SceneInput input;
    bool resolved = false;
    bool print_default = false;
    std::vector<std::string> settings;  ///< sections to list; empty with --settings: every one
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("scene", "Check a scene file, every section of it; print it resolved");
  addSceneInput(*sub, o->input, true, "Scene file (JSON); default: the built-in default scene");
  sub->add_flag("--resolved", o->resolved,
                "Print the scene with generators expanded and every default filled in");
  sub->add_flag("--default", o->print_default,
                "Print the built-in default scene (scenes/default.json) as it is built into the program");
  CLI::Option* settings =
      sub->add_option("--settings", o->settings,
                      "List every setting of the named sections (dancer, moves, planner, animation, render; "
                      "default: all) with its unit, range, default and meaning, as the READMEs' tables")
          ->expected(0, -1);
  return [o, settings]() {
    if (settings->count() > 0) {
      if (!o->input.path.empty() || o->resolved || o->print_default || !o->input.sets.empty())
        throw InputError::option("--settings",
                                 "lists the settings alone; give no SCENE, --resolved, --default or --set");
      writeStandardOutput(settingsListing(o->settings));
      return kExitOk;
    }
    if (o->print_default) {
      if (!o->input.path.empty() || o->resolved || !o->input.sets.empty())
        throw InputError::option("--default",
                                 "prints the built-in scene as it is; give no SCENE, --resolved or --set");
      writeStandardOutput(defaultSceneText());
      return kExitOk;
    }
    const Scene scene = loadSceneInput(o->input);
    // Each stage checks its own section, so a bad "render" field is caught
    // here and not only when rendering starts.
    const nlohmann::json resolved = resolvedSceneJson(scene);
    if (o->resolved) {
      writeStandardOutput(formatJson(resolved));
    } else {
      std::printf("%s: valid scene \"%s\" with %zu poles\n", sceneLabel(o->input).c_str(), scene.name.c_str(),
                  scene.poles.size());
    }
    return kExitOk;
  };
}

}  // namespace liondance::cli
