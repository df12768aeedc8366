// liondance plan [SCENE] [--set POINTER=VALUE]... [--search best_first|fewest_moves] [-o plan.json]
//                [--svg top.svg] [--timings]

#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "liondance/base/atomic_file.h"
#include "liondance/base/json.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"
#include "liondance/planner/svg.h"
#include "scene_input.h"

namespace liondance::cli {
namespace {

std::string configurationText(const Configuration& q) {
  std::string s = "[";
  for (int i = 0; i < 4; ++i) s += (i ? ", " : "") + std::to_string(q[static_cast<std::size_t>(i)]);
  return s + "]";
}

void printSummary(const Scene& scene, const Plan& plan) {
  std::printf("scene %s: %zu poles\n", scene.name.c_str(), scene.poles.size());
  std::printf("status: %s\n", toString(plan.status));
  std::printf("start %s -> goal %s\n", configurationText(plan.start).c_str(),
              configurationText(plan.goal).c_str());
  std::size_t walks = 0, jumps = 0, turns = 0;
  for (std::size_t k = 0; k < plan.moves.size(); ++k) {
    const Move& m = plan.moves[k];
    (m.type == MoveType::kWalk ? walks : jumps)++;
    turns += m.turn ? 1 : 0;
    std::printf(
        "  %3zu %s -> %s  %s%s%s  facing %+.1f deg%s\n", k, configurationText(plan.configurations[k]).c_str(),
        configurationText(plan.configurations[k + 1]).c_str(), m.type == MoveType::kWalk ? "walk " : "jump",
        m.type == MoveType::kWalk ? toString(m.order) : "", m.type == MoveType::kWalk ? "" : "     ",
        m.facing_change_deg, m.turn ? "  TURN" : "");
  }
  std::printf("moves: %zu (%zu walks, %zu jumps, %zu turns)\n", plan.moves.size(), walks, jumps, turns);
  std::printf("search: %s", nameOf(kSearchKindNames, plan.search.kind));
  if (plan.search.kind == SearchKind::kFewestMoves && plan.search.epsilon > 1.0)
    std::printf(" (at most %.3g x the fewest moves)", plan.search.epsilon);
  std::printf(", %llu expanded, %llu generated, %.3f ms\n",
              static_cast<unsigned long long>(plan.stats.expanded),
              static_cast<unsigned long long>(plan.stats.generated), plan.stats.seconds * 1e3);
}

}  // namespace

CommandRun addPlanCommand(CLI::App& app) {
  struct Options {
    SceneInput input;
    std::string output, svg, search;
    bool timings = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("plan", "Plan a legal footstep path for the lion's four feet");
  addSceneInput(*sub, o->input, true, "Scene file (JSON); default: the built-in default scene");
  sub->add_option("--search", o->search,
                  "Which search plans: best_first (the chapter's, default) or fewest_moves (A*: the fewest "
                  "moves); the same as --set /planner/search=NAME, given last")
      ->check(CLI::IsMember({"best_first", "fewest_moves"}));
  sub->add_option("-o,--output", o->output, "Write the plan (liondance-plan/1.2 JSON) here");
  sub->add_option("--svg", o->svg, "Write a top view of the poles, potentials and footholds (SVG)");
  sub->add_flag("--timings", o->timings, "Record the search's wall time in the plan (makes the file vary)");
  sub->footer("Exit codes: 0 found, 1 no path or gave up (the plan is still written), 2 bad input.");
  return [o]() {
    SceneInput input = o->input;
    if (!o->search.empty()) input.sets.push_back("/planner/search=" + o->search);
    const Scene scene = loadSceneInput(input);
    const Plan plan = planScene(scene);
    if (!o->output.empty()) writeFileAtomically(o->output, formatJson(planToJson(plan, o->timings)));
    if (!o->svg.empty()) writeFileAtomically(o->svg, drawTopView(scene, plan));
    if (o->output.empty()) printSummary(scene, plan);
    if (plan.status != SearchStatus::kFound)
      std::fprintf(stderr, "liondance: %s: %s after %llu expansions\n", sceneLabel(o->input).c_str(),
                   toString(plan.status), static_cast<unsigned long long>(plan.stats.expanded));
    return plan.status == SearchStatus::kFound ? kExitOk : kExitNegative;
  };
}

}  // namespace liondance::cli
