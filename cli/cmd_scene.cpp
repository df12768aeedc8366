// liondance scene [FILE] [--resolved] [--default] [--set POINTER=VALUE]...

#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "liondance/animator/animator.h"
#include "liondance/base/input_error.h"
#include "liondance/base/json.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/planner/scene.h"
#include "scene_input.h"

namespace liondance::cli {

CommandRun addSceneCommand(CLI::App& app) {
  struct Options {
    SceneInput input;
    bool resolved = false;
    bool print_default = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("scene", "Check a scene file, every section of it; print it resolved");
  addSceneInput(*sub, o->input, true, "Scene file (JSON); default: the built-in default scene");
  sub->add_flag("--resolved", o->resolved,
                "Print the scene with generators expanded and every default filled in");
  sub->add_flag("--default", o->print_default,
                "Print the built-in default scene (scenes/default.json) as it is built into the program");
  return [o]() {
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
    const AnimationSettings animation = parseAnimationSettings(scene);
    const RenderSettings render = parseRenderSettings(scene);
    if (o->resolved) {
      nlohmann::json resolved = sceneToJson(scene);
      resolved["animation"] = animationSettingsToJson(animation);
      resolved["render"] = renderSettingsToJson(render);
      writeStandardOutput(formatJson(resolved));
    } else {
      std::printf("%s: valid scene \"%s\" with %zu poles\n", sceneLabel(o->input).c_str(), scene.name.c_str(),
                  scene.poles.size());
    }
    return kExitOk;
  };
}

}  // namespace liondance::cli
