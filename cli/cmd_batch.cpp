// liondance batch VARIANTS.jsonl OUTDIR [--only ID,...] [--shard I/N|auto]
//
// Many variants of a scene in one process: a sweep's unit of work (starting a
// process per variant costs more than planning most of them). Each line of
// VARIANTS.jsonl is one variant:
//   {"id": "v0007", "scene": "/abs/a.json", "set": ["/planner/weights/3=4"],
//    "render": {"size": "320x180", "frames": "0-60x10"}}
// and gets OUTDIR/ID/plan.json, OUTDIR/ID/frames/frame_NNNN.png (with
// "render") and OUTDIR/ID/result.json. A variant whose scene, overrides or
// render values are wrong gets status "bad_input" and the batch goes on; a
// malformed variants file stops it before anything runs (exit 2).

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "commands.h"
#include "liondance/animator/animator.h"
#include "liondance/base/atomic_file.h"
#include "liondance/base/format_version.h"
#include "liondance/base/frame_spec.h"
#include "liondance/base/image_size.h"
#include "liondance/base/input_error.h"
#include "liondance/base/json.h"
#include "liondance/base/stop_signal.h"
#include "liondance/offscreen/render_job.h"
#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"
#include "scene_input.h"

namespace liondance::cli {
namespace {

namespace fs = std::filesystem;

struct RenderRequest {
  std::string size;    ///< "WxH"; "" : the scene's
  std::string frames;  ///< parseFrameSpec grammar; "" : every frame
};

struct Variant {
  std::string id;
  std::string scene;  ///< as written in the file ("" : the built-in default scene)
  std::string path;   ///< to open: relative paths are relative to the variants file
  std::vector<std::string> sets;
  std::optional<RenderRequest> render;
  std::string where;  ///< "VARIANTS.jsonl:LINE", for errors in the line's own values
};

/// Directory names: letters, digits, '.', '_', '-'; not "." or "..".
bool validId(const std::string& id) {
  static const std::regex pattern(R"([A-Za-z0-9._-]{1,100})");
  return std::regex_match(id, pattern) && id != "." && id != "..";
}

std::vector<Variant> readVariants(const std::string& file) {
  // A directory or an unreadable file is named as such (readInputFile).
  std::istringstream in(readInputFile(file));
  const fs::path base = fs::path(file).parent_path();
  std::vector<Variant> variants;
  std::set<std::string> ids;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string label = file + ":" + std::to_string(line);
    const nlohmann::json value = parseJsonText(text, label);
    ObjectReader r(value, label, "");
    Variant v;
    v.where = label;
    r.required("id");
    v.id = r.string("id", "");
    if (!validId(v.id)) r.fail("id", "must be 1..100 letters, digits, '.', '_' or '-' (a directory name)");
    if (!ids.insert(v.id).second) r.fail("id", "\"" + v.id + "\" is used by an earlier line");
    v.scene = r.string("scene", "");
    if (!v.scene.empty()) v.path = fs::path(v.scene).is_absolute() ? v.scene : (base / v.scene).string();
    if (const nlohmann::json* sets = r.raw("set")) {
      if (!sets->is_array()) r.fail("set", "must be an array of \"/json/pointer=value\" strings");
      for (std::size_t i = 0; i < sets->size(); ++i) {
        if (!(*sets)[i].is_string()) throw InputError(label, childPointer("/set", i), "must be a string");
        v.sets.push_back((*sets)[i].get<std::string>());
      }
    }
    if (const nlohmann::json* render = r.raw("render")) {
      ObjectReader rr(*render, label, "/render");
      v.render = RenderRequest{rr.string("size", ""), rr.string("frames", "")};
      rr.finish();
    }
    r.finish();
    variants.push_back(std::move(v));
  }
  return variants;
}

/// The variants this process runs, in file order: those --only names (all
/// without it), then this shard's share of them (round robin).
std::vector<const Variant*> selectVariants(const std::vector<Variant>& variants,
                                           const std::vector<std::string>& only,
                                           const std::string& shard_text, const std::string& file) {
  std::vector<const Variant*> chosen;
  if (only.empty()) {
    for (const Variant& v : variants) chosen.push_back(&v);
  } else {
    std::map<std::string, const Variant*> by_id;
    for (const Variant& v : variants) by_id[v.id] = &v;
    std::set<std::string> wanted;
    for (const std::string& id : only) {
      if (id.empty()) continue;
      if (!by_id.count(id)) throw InputError::option("--only", "no variant \"" + id + "\" in " + file);
      wanted.insert(id);
    }
    for (const Variant& v : variants)
      if (wanted.count(v.id)) chosen.push_back(&v);
  }
  if (shard_text.empty()) return chosen;
  const Shard shard = parseShard(shard_text, [](const char* name) { return std::getenv(name); });
  std::vector<int> positions(chosen.size());
  for (std::size_t i = 0; i < positions.size(); ++i) positions[i] = static_cast<int>(i);
  std::vector<const Variant*> share;
  for (int i : shardFrames(positions, shard)) share.push_back(chosen[static_cast<std::size_t>(i)]);
  return share;
}

/// Scene documents read once per batch: most variants share a few scenes.
class SceneCache {
 public:
  Scene load(const Variant& v) {
    std::vector<SceneOverride> overrides;
    for (const std::string& text : v.sets) overrides.push_back(parseSceneOverride(text));
    if (v.path.empty()) return loadSceneInput(SceneInput{"", v.sets});
    auto it = documents_.find(v.path);
    if (it == documents_.end()) it = documents_.emplace(v.path, readJsonFile(v.path)).first;
    return parseScene(it->second, v.path, overrides);
  }

 private:
  std::map<std::string, nlohmann::json> documents_;
};

struct Result {
  std::string status = "bad_input";
  std::string message;
  std::size_t moves = 0, walks = 0, jumps = 0, turns = 0;
  std::uint64_t expanded = 0;
  double plan_ms = 0.0;
  int frames = 0;
  double render_s = 0.0, fps = 0.0;
  std::string backend;
  int stopped_by = 0;  ///< the signal that stopped its render
};

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

/// Renders the selected frames of `motion` into `dir`/frame_NNNN.png (the
/// motion's frame numbers) with one context.
void renderFrames(const Scene& scene, const Motion& motion, const RenderRequest& request, const fs::path& dir,
                  const std::string& where, Result& result) {
  RenderOptions options;
  options.encode_threads = 1;  // the sweep runs one batch per core
  if (!request.size.empty()) {
    const ImageSize size = parseImageSize(request.size, where, "/render/size", "320x180");
    options.render.width = size.width;
    options.render.height = size.height;
    // Checked here so that the message names the variant's field, not --size.
    RenderSettings settings = parseRenderSettings(scene);
    try {
      applyRenderOverrides(options.render, settings);
    } catch (const InputError& e) {
      throw InputError(where, "/render/size", e.reason());
    }
  }
  if (!request.frames.empty()) {
    // Checked here too, so that the message names the variant's field.
    parseFrameSpec(request.frames, static_cast<int>(motion.frames.size()), where + ": /render/frames");
    options.frames = request.frames;
  }
  fs::create_directories(dir);
  options.output = dir.string();
  options.stop = stopSignal;
  std::ostringstream log;
  const RenderReport report = renderSequence(scene, &motion, options, &log);
  result.stopped_by = report.stopped_by;
  result.frames = report.frames;
  result.render_s = report.wall;
  result.fps = report.fps();
  result.backend = report.backend;
}

nlohmann::json resultToJson(const Variant& v, const Result& r) {
  nlohmann::json j;
  j["format"] = formatString("result", FormatVersion{1, 0});
  j["id"] = v.id;
  j["scene"] = v.scene;
  j["overrides"] = v.sets;
  j["status"] = r.status;
  if (!r.message.empty()) j["message"] = r.message;
  j["moves"] = r.moves;
  j["walks"] = r.walks;
  j["jumps"] = r.jumps;
  j["turns"] = r.turns;
  j["expanded"] = r.expanded;
  j["plan_ms"] = r.plan_ms;
  j["frames"] = r.frames;
  j["render_s"] = r.render_s;
  j["fps"] = r.fps;
  if (!r.backend.empty()) j["backend"] = r.backend;
  return j;
}

/// Runs one variant; false when a write failed or a back end did not start.
/// `stopped`: a stop signal cut its render short (no result.json is written).
bool runVariant(const Variant& v, const fs::path& out, SceneCache& scenes, std::map<std::string, int>& counts,
                bool& stopped) {
  const fs::path dir = out / v.id;
  Result r;
  bool ok = true;
  try {
    fs::create_directories(dir);
    // What an earlier run of this variant left is replaced, never mixed in.
    fs::remove(dir / "plan.json");
    fs::remove(dir / "result.json");
    fs::remove_all(dir / "frames");
    const Scene scene = scenes.load(v);
    const auto start = std::chrono::steady_clock::now();
    const Plan plan = planScene(scene);
    r.plan_ms = millisecondsSince(start);
    r.status = toString(plan.status);
    r.moves = plan.moves.size();
    for (const Move& m : plan.moves) {
      (m.type == MoveType::kWalk ? r.walks : r.jumps)++;
      r.turns += m.turn ? 1 : 0;
    }
    r.expanded = plan.stats.expanded;
    writeFileAtomically((dir / "plan.json").string(), formatJson(planToJson(plan, false)));
    if (v.render && plan.status == SearchStatus::kFound) {
      const Motion motion = animate(scene, plan, parseAnimationSettings(scene));
      renderFrames(scene, motion, *v.render, dir / "frames", v.where, r);
    }
  } catch (const InputError& e) {
    r.status = "bad_input";
    r.message = e.what();
  } catch (const std::exception& e) {
    r.status = "failed";
    r.message = e.what();
    ok = false;
  }
  stopped = r.stopped_by != 0;
  if (stopped) {
    // No result.json: the variant is not done.
    std::printf("%s stopped by %s\n", v.id.c_str(), stopSignalName(r.stopped_by));
    return ok;
  }
  ++counts[r.status];
  std::printf("%s %s", v.id.c_str(), r.status.c_str());
  if (!r.message.empty())
    std::printf(": %s\n", r.message.c_str());
  else
    std::printf(" moves=%zu expanded=%llu plan_ms=%.2f frames=%d\n", r.moves,
                static_cast<unsigned long long>(r.expanded), r.plan_ms, r.frames);
  try {
    writeFileAtomically((dir / "result.json").string(), formatJson(resultToJson(v, r)));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "liondance: %s: %s\n", v.id.c_str(), e.what());
    ok = false;
  }
  return ok;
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
      "failed).\n"
      "Exit codes: 0 every variant ran (whatever its status, bad_input included), 2 a malformed variants "
      "file "
      "or option, 3 a write failed or a back end did not start, 143 / 130 stopped by SIGTERM / SIGINT (the "
      "variant in hand gets no result.json).");
  return [o]() {
    const std::vector<Variant> variants = readVariants(o->variants);
    const std::vector<const Variant*> chosen = selectVariants(variants, o->only, o->shard, o->variants);
    const fs::path out(o->output);
    std::error_code error;
    fs::create_directories(out, error);
    if (error) throw std::runtime_error("cannot create " + o->output + ": " + error.message());
    SceneCache scenes;
    std::map<std::string, int> counts;
    // SIGTERM / SIGINT: the variant in hand stops between frames, no later one starts.
    installStopHandlers();
    bool ok = true;
    std::size_t done = 0;
    for (const Variant* v : chosen) {
      if (stopSignal() != 0) break;
      bool stopped = false;
      ok = runVariant(*v, out, scenes, counts, stopped) && ok;
      std::fflush(stdout);
      if (!stopped) ++done;
    }
    std::string tally;
    for (const auto& [status, n] : counts) tally += ", " + std::to_string(n) + " " + status;
    std::printf("batch: %zu of %zu variant(s)%s\n", chosen.size(), variants.size(), tally.c_str());
    if (const int signal = stopSignal(); signal != 0 && done < chosen.size()) {
      std::fflush(stdout);
      std::fprintf(stderr, "liondance: batch: stopped by %s after %zu of %zu variant(s)\n",
                   stopSignalName(signal), done, chosen.size());
      return 128 + signal;
    }
    return ok ? kExitOk : kExitRuntime;
  };
}

}  // namespace liondance::cli
