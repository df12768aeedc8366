// liondance animate [SCENE] [--set POINTER=VALUE]... [--plan plan.json] -o motion.json [--glb lion.glb]
//                   [--assets-root DIR]...

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "commands.h"
#include "dance.h"
#include "liondance/animator/animator.h"
#include "liondance/animator/gltf_export.h"
#include "liondance/animator/motion_io.h"
#include "liondance/base/input_error.h"
#include "liondance/offscreen/model.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/offscreen/scene_view.h"
#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"
#include "scene_input.h"

namespace liondance::cli {

namespace {

/// The meshes `render` would draw for `scene` (its render.assets, confined as
/// render confines them, else the shipped ones), for the export.
ExportLook loadExportLook(const Scene& scene, const std::vector<std::string>& assets_roots) {
  for (const std::string& root : assets_roots) {
    std::error_code error;
    if (!std::filesystem::is_directory(root, error))
      throw InputError::option("--assets-root", "\"" + root + "\" is not a folder");
  }
  const RenderSettings settings = parseRenderSettings(scene);
  confineSceneAssets(scene, settings, assets_roots);
  ExportLook look;
  look.head = loadModel(settings.assets.lion_head);
  look.pole = loadModel(settings.assets.pole);
  look.bone = loadModel(settings.assets.bone);
  look.fur = lionFurColor(settings.assets);
  look.ground = loadModel(settings.assets.ground);
  for (const glm::dmat4& m : floorTiles(scene, settings))  // translate · scale
    look.ground_tiles.push_back({glm::dvec2(m[3]), glm::dvec2(m[0][0], m[1][1])});
  look.green = greenLook();  // the green (採青), drawn when the motion has one
  return look;
}

}  // namespace

CommandRun addAnimateCommand(CLI::App& app) {
  struct Options {
    SceneInput input;
    std::string plan, output, glb;
    std::vector<std::string> assets_roots;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("animate", "Animate a plan: timed poses of both dancers and the lion");
  addSceneInput(
      *sub, o->input, true,
      "Scene file (JSON); its \"animation\" section sets the timing; default: the built-in default scene");
  sub->add_option("--plan", o->plan,
                  "Plan to animate (liondance-plan/1.0 to 1.2); without it the scene is planned first");
  sub->add_option("-o,--output", o->output, "Write the motion (liondance-motion/1 JSON) here")->required();
  auto* glb_option = sub->add_option(
      "--glb", o->glb,
      "Also write the motion as an animated glTF 2.0 binary, with the meshes render draws (the "
      "scene's render.assets)");
  sub->add_option("--assets-root", o->assets_roots,
                  "With --glb: a folder, besides the scene's own, that may hold the meshes its render.assets "
                  "names (repeatable, as for render)")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->needs(glb_option);
  sub->footer("Exit codes: 0 animated, 1 the scene has no path (nothing written), 2 bad input, 3 I/O error.");
  return [o]() {
    const Scene scene = loadSceneInput(o->input);
    // Settings first (planAndAnimate): a typo in the animation section fails
    // before a long search; the export's meshes next: a bad asset fails
    // before anything is written.
    std::optional<ExportLook> look;
    DanceRequest request;
    if (!o->plan.empty()) request.plan = [&] { return loadPlan(o->plan, scene); };
    request.checked = [&] {
      if (!o->glb.empty()) look = loadExportLook(scene, o->assets_roots);
    };
    const Dance dance = planAndAnimate(scene, request);
    const Plan& plan = dance.plan;
    if (!dance.motion) {
      std::fprintf(stderr, "liondance: %s: no path to animate (%s)\n",
                   (o->plan.empty() ? sceneLabel(o->input) : o->plan).c_str(), toString(plan.status));
      return kExitNegative;
    }
    const Motion& motion = *dance.motion;
    saveMotion(o->output, motion);
    if (look) exportGlb(o->glb, scene, motion, *look);
    std::printf("animated %s: %zu moves, %zu frames at %g fps (%.2f s) -> %s%s%s\n", scene.name.c_str(),
                plan.moves.size(), motion.frames.size(), motion.fps, motion.frames.back().time,
                o->output.c_str(), o->glb.empty() ? "" : ", ", o->glb.c_str());
    return kExitOk;
  };
}

}  // namespace liondance::cli
