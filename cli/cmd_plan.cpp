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
  if (scene.routine) {
    std::printf("routine: %zu of %zu steps planned, %.0f bpm\n", plan.steps.size(),
                scene.routine->steps.size(), scene.routine->tempo_bpm);
    for (const PlanStep& p : plan.steps)
      std::printf("  step %2d %-8s configuration %d, moves %d..%d (%d)\n", p.step,
                  nameOf(kStepKindNames, p.kind), p.configuration, p.first_move, p.first_move + p.move_count,
                  p.move_count);
  }
  std::printf("search: %s", nameOf(kSearchKindNames, plan.search.kind));
  if (plan.search.kind == SearchKind::kFewestMoves && plan.search.epsilon > 1.0)
    std::printf(" (at most %.3g x the fewest moves)", plan.search.epsilon);
  std::printf(", %llu expanded, %llu generated, %.3f ms\n",
              static_cast<unsigned long long>(plan.stats.expanded),
              static_cast<unsigned long long>(plan.stats.generated), plan.stats.seconds * 1e3);
}

std::string regionText(const GoalRegion& goal) {
  if (goal.head_only)
    return "head on [" + std::to_string(goal.configuration[kHeadLeft]) + ", " +
           std::to_string(goal.configuration[kHeadRight]) + "]";
  return "to " + configurationText(goal.configuration);
}

// Why the travel failed (README "Why a travel fails"), after the status line.
void printFailure(const Scene& scene, const PlanFailure& f) {
  static const char* feet[4] = {"HL", "HR", "TL", "TR"};
  if (f.goal.configuration[kHeadLeft] == kNoPole) {  // nothing to search
    std::fprintf(stderr, "  %s (green): %s\n", f.pointer.c_str(), f.note.c_str());
    return;
  }
  const bool green = scene.routine && f.step >= 0 &&
                     scene.routine->steps[static_cast<std::size_t>(f.step)].kind == StepKind::kGreen;
  const std::string what =
      green ? "green, towards the nearest approach, " + regionText(f.goal) : "travel " + regionText(f.goal);
  std::fprintf(stderr,
               "  %s (%s): from %s the closest configuration reached is %s, %.0f%% of the way (%llu "
               "configurations reachable)\n",
               f.pointer.c_str(), what.c_str(), configurationText(f.from).c_str(),
               configurationText(f.closest).c_str(), 100.0 * f.progress,
               static_cast<unsigned long long>(f.reachable));
  if (!f.unlinked.empty()) {
    std::string list;
    for (Foot foot : f.unlinked) list += std::string(list.empty() ? "" : ", ") + feet[foot];
    std::fprintf(stderr, "  not linked to its goal pole by any steps or jumps: %s\n", list.c_str());
  }
  std::string counts;
  for (const auto& entry : kRejectionNames) {
    const auto n = f.rejected[static_cast<std::size_t>(entry.value)];
    if (n == 0) continue;
    std::string name = entry.name;
    for (char& c : name)
      if (c == '_') c = ' ';
    counts += (counts.empty() ? "" : ", ") + name + " " + std::to_string(n);
  }
  std::fprintf(stderr, "  its candidate moves: %llu legal (to configurations no closer); rejected: %s\n",
               static_cast<unsigned long long>(f.legal), counts.empty() ? "none" : counts.c_str());
  if (!f.note.empty()) std::fprintf(stderr, "  %s\n", f.note.c_str());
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
  sub->add_option("-o,--output", o->output,
                  "Write the plan (liondance-plan/1.2 JSON; 1.3 for a routine or a plan with no path) here");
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
    if (plan.failure) printFailure(scene, *plan.failure);
    return plan.status == SearchStatus::kFound ? kExitOk : kExitNegative;
  };
}

}  // namespace liondance::cli
