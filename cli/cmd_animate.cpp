// liondance animate [SCENE] [--set POINTER=VALUE]... [--plan plan.json] -o motion.json [--glb lion.glb]

#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "liondance/animator/animator.h"
#include "liondance/animator/gltf_export.h"
#include "liondance/animator/motion_io.h"
#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"
#include "scene_input.h"

namespace liondance::cli {

CommandRun addAnimateCommand(CLI::App& app) {
  struct Options {
    SceneInput input;
    std::string plan, output, glb;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("animate", "Animate a plan: timed poses of both dancers and the lion");
  addSceneInput(
      *sub, o->input, true,
      "Scene file (JSON); its \"animation\" section sets the timing; default: the built-in default scene");
  sub->add_option("--plan", o->plan,
                  "Plan to animate (liondance-plan/1.0 to 1.2); without it the scene is planned first");
  sub->add_option("-o,--output", o->output, "Write the motion (liondance-motion/1 JSON) here")->required();
  sub->add_option("--glb", o->glb, "Also write the motion as an animated glTF 2.0 binary");
  sub->footer("Exit codes: 0 animated, 1 the scene has no path (nothing written), 2 bad input, 3 I/O error.");
  return [o]() {
    const Scene scene = loadSceneInput(o->input);
    // Settings first: a typo in the animation section fails before a long search.
    const AnimationSettings settings = parseAnimationSettings(scene);
    const Plan plan = o->plan.empty() ? planScene(scene) : loadPlan(o->plan, scene);
    if (plan.status != SearchStatus::kFound) {
      std::fprintf(stderr, "liondance: %s: no path to animate (%s)\n",
                   (o->plan.empty() ? sceneLabel(o->input) : o->plan).c_str(), toString(plan.status));
      return kExitNegative;
    }
    const Motion motion = animate(scene, plan, settings);
    saveMotion(o->output, motion);
    if (!o->glb.empty()) exportGlb(o->glb, scene, motion);
    std::printf("animated %s: %zu moves, %zu frames at %g fps (%.2f s) -> %s%s%s\n", scene.name.c_str(),
                plan.moves.size(), motion.frames.size(), motion.fps, motion.frames.back().time,
                o->output.c_str(), o->glb.empty() ? "" : ", ", o->glb.c_str());
    return kExitOk;
  };
}

}  // namespace liondance::cli
