// liondance scene --resolved FILE

#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "liondance/planner/json_fields.h"
#include "liondance/planner/scene.h"

namespace liondance::cli {

CommandRun addSceneCommand(CLI::App& app) {
  struct Options {
    std::string scene;
    bool resolved = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("scene", "Check a scene file; print it resolved");
  sub->add_option("scene", o->scene, "Scene file (JSON)")->required();
  sub->add_flag("--resolved", o->resolved,
                "Print the scene with generators expanded and every default filled in");
  return [o]() {
    const Scene scene = loadScene(o->scene);
    if (o->resolved)
      std::fputs(formatJson(sceneToJson(scene)).c_str(), stdout);
    else
      std::printf("%s: valid scene \"%s\" with %zu poles\n", o->scene.c_str(), scene.name.c_str(),
                  scene.poles.size());
    return kExitOk;
  };
}

}  // namespace liondance::cli
