// liondance batch VARIANTS.jsonl OUTDIR [--only ID,...] [--shard I/N|auto]
//
// Many variants of a scene in one process (farm/batch.h: the variants file,
// the shares, the result records). This file is the per-variant stage work:
// the scene with the variant's overrides, the plan (OUTDIR/ID/plan.json)
// and, with "render", the frames (OUTDIR/ID/frames/frame_NNNN.png). A
// variant whose scene, overrides or render values are wrong gets status
// "bad_input" and the batch goes on; a malformed variants file stops it
// before anything runs (exit 2).

#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "dance.h"
#include "flags.h"
#include "liondance/base/atomic_file.h"
#include "liondance/base/image_size.h"
#include "liondance/base/input_error.h"
#include "liondance/base/json.h"
#include "liondance/base/stop_signal.h"
#include "liondance/farm/batch.h"
#include "liondance/farm/frame_spec.h"
#include "liondance/offscreen/render_job.h"
#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"
#include "scene_input.h"

namespace liondance::cli {
namespace {

namespace fs = std::filesystem;

/// Scene documents read once per batch: most variants share a few scenes.
class SceneCache {
 public:
  Scene load(const Variant& v) {
    std::vector<SceneOverride> overrides;
    for (const std::string& text : v.sets) overrides.push_back(parseSceneOverride(text));
    if (v.path.empty()) return loadSceneInput(SceneInput{"", v.sets});
    auto it = documents_.find(v.path);
    if (it == documents_.end()) it = documents_.emplace(v.path, readJsonFile(v.path)).first;
    return parseScene(it->second, v.path, overrides, sceneResolver(v.path));
  }

 private:
  std::map<std::string, nlohmann::json> documents_;
};

/// An error in a setting the variant's "render" gave, named by its field
/// there ("VARIANTS.jsonl:3: /render/size: ..."); others as the command line
/// shows them.
InputError variantField(const InputError& e, const std::string& where) {
  if (e.file().empty() && e.pointer() == "render.size") return InputError(where, "/render/size", e.reason());
  if (e.file().empty() && e.pointer() == "frames") return InputError(where, "/render/frames", e.reason());
  return withFlags(e);
}

/// Renders the selected frames of `motion` into `dir`/frame_NNNN.png (the
/// motion's frame numbers) with one context.
void renderFrames(const Scene& scene, const Motion& motion, const RenderRequest& request, const fs::path& dir,
                  const std::string& where, VariantResult& result) {
  RenderOptions options;
  options.encode_threads = 1;  // the sweep runs one batch per core
  if (!request.size.empty()) {
    const ImageSize size = parseImageSize(request.size, where, "/render/size", "320x180");
    options.render.width = size.width;
    options.render.height = size.height;
  }
  options.output = dir.string();
  options.stop = stopSignal;
  options.frames = request.frames;
  const RenderSettings settings = resolveRenderSettings(scene, options);
  // Checked before the folder is made.
  selectFrames(request.frames, static_cast<int>(motion.frames.size()), options.shard);
  fs::create_directories(dir);
  std::ostringstream log;
  const RenderReport report = renderSequence(scene, settings, &motion, options, &log);
  result.stopped_by = report.stopped_by;
  result.rendered = true;
  result.frames = report.frames;
  result.render_s = report.wall;
  result.fps = report.fps();
  result.backend = report.backend;
}

/// One variant's stages: plan (written), then with "render" animate and render.
void runStages(const Variant& v, const fs::path& dir, SceneCache& scenes, VariantResult& r) {
  try {
    const Scene scene = scenes.load(v);
    DanceRequest request;
    request.motion = v.render.has_value();
    request.planned = [&](const Plan& plan, double plan_ms) {
      r.planned = true;
      r.plan_ms = plan_ms;
      r.status = toString(plan.status);
      r.moves = plan.moves.size();
      for (const Move& m : plan.moves) {
        (m.type == MoveType::kWalk ? r.walks : r.jumps)++;
        r.turns += m.turn ? 1 : 0;
      }
      r.expanded = plan.stats.expanded;
      writeFileAtomically((dir / "plan.json").string(), formatJson(planToJson(plan, false)));
    };
    const Dance dance = planAndAnimate(scene, request);
    if (dance.motion) renderFrames(scene, *dance.motion, *v.render, dir / "frames", v.where, r);
  } catch (const InputError& e) {
    throw variantField(e, v.where);
  }
}

}  // namespace

CommandRun addBatchCommand(CLI::App& app) {
  struct Options {
    std::string variants, output, shard;
    std::vector<std::string> only;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("batch", "Plan (and render) many variants of scenes in one process");
  sub->add_option("variants", o->variants,
                  "Variants, one JSON object a line: {\"id\", \"scene\", \"set\": [...], \"render\": {...}}")
      ->required();
  sub->add_option("outdir", o->output, "Output folder: OUTDIR/ID/plan.json, result.json, frames/")
      ->required();
  sub->add_option("--only", o->only, "Run only these variant ids (comma-separated, repeatable)")
      ->delimiter(',');
  sub->add_option("--shard", o->shard,
                  "Run share I of N (I/N, from 0), or auto: from a Slurm job array or a Kubernetes Indexed "
                  "Job (JOB_COMPLETION_INDEX of LIONDANCE_SHARD_COUNT)");
  sub->footer(
      "Each variant gets OUTDIR/ID/result.json with its status (found, no_path, gave_up, bad_input, "
      "failed) and what was measured (no key for what was not: a no_path variant's moves, say).\n"
      "Exit codes: 0 every variant ran (whatever its status, bad_input included), 2 a malformed variants "
      "file "
      "or option, 3 a write failed or a back end did not start, 143 / 130 stopped by SIGTERM / SIGINT (the "
      "variant in hand gets no result.json).");
  return [o]() {
    const std::vector<Variant> variants = readVariants(o->variants);
    const std::vector<const Variant*> chosen = selectVariants(variants, o->only, o->shard, o->variants);
    SceneCache scenes;
    // SIGTERM / SIGINT: the variant in hand stops between frames, no later one starts.
    installStopHandlers();
    const BatchSummary summary = runBatch(
        variants, chosen, o->output, [&scenes](const Variant& v, const std::string& dir, VariantResult& r) {
          runStages(v, dir, scenes, r);
        });
    if (summary.stopped_by != 0) return 128 + summary.stopped_by;
    return summary.ok ? kExitOk : kExitRuntime;
  };
}

}  // namespace liondance::cli
