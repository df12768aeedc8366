// liondance scene FILE [--resolved]

#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "liondance/animator/animator.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/base/json.h"
#include "liondance/planner/scene.h"

namespace liondance::cli {

CommandRun addSceneCommand(CLI::App& app) {
  struct Options {
    std::string scene;
    bool resolved = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("scene", "Check a scene file, every section of it; print it resolved");
  sub->add_option("scene", o->scene, "Scene file (JSON)")->required();
  sub->add_flag("--resolved", o->resolved,
                "Print the scene with generators expanded and every default filled in");
  return [o]() {
    const Scene scene = loadScene(o->scene);
    // Each stage checks its own section, so a bad "render" field is caught
    // here and not only when rendering starts.
    const AnimationSettings animation = parseAnimationSettings(scene);
    const RenderSettings render = parseRenderSettings(scene);
    if (o->resolved) {
      nlohmann::json resolved = sceneToJson(scene);
      resolved["animation"] = animationSettingsToJson(animation);
      resolved["render"] = renderSettingsToJson(render);
      std::fputs(formatJson(resolved).c_str(), stdout);
    } else {
      std::printf("%s: valid scene \"%s\" with %zu poles\n", o->scene.c_str(), scene.name.c_str(),
                  scene.poles.size());
    }
    return kExitOk;
  };
}

}  // namespace liondance::cli
