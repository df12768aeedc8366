#include "liondance/farm/batch.h"

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "liondance/base/atomic_file.h"
#include "liondance/base/format_version.h"
#include "liondance/base/input_error.h"
#include "liondance/base/json.h"
#include "liondance/base/stop_signal.h"
#include "liondance/farm/frame_spec.h"

namespace liondance {
namespace {

namespace fs = std::filesystem;

/// Directory names: letters, digits, '.', '_', '-'; not "." or "..".
bool validId(const std::string& id) {
  static const std::regex pattern(R"([A-Za-z0-9._-]{1,100})");
  return std::regex_match(id, pattern) && id != "." && id != "..";
}

/// Runs one variant; false when a write failed or its work failed.
/// `stopped`: a stop signal cut its render short (no result.json is written).
bool runVariant(const Variant& v, const fs::path& out, const VariantWork& work,
                std::map<std::string, int>& counts, bool& stopped, std::FILE* log) {
  const fs::path dir = out / v.id;
  VariantResult r;
  bool ok = true;
  try {
    fs::create_directories(dir);
    // What an earlier run of this variant left is replaced, never mixed in.
    fs::remove(dir / "plan.json");
    fs::remove(dir / "result.json");
    fs::remove_all(dir / "frames");
    work(v, dir.string(), r);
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
    std::fprintf(log, "%s stopped by %s\n", v.id.c_str(), stopSignalName(r.stopped_by));
    return ok;
  }
  ++counts[r.status];
  std::fprintf(log, "%s %s", v.id.c_str(), r.status.c_str());
  if (!r.message.empty())
    std::fprintf(log, ": %s\n", r.message.c_str());
  else
    std::fprintf(log, " moves=%zu expanded=%llu plan_ms=%.2f frames=%d\n", r.moves,
                 static_cast<unsigned long long>(r.expanded), r.plan_ms, r.frames);
  try {
    writeFileAtomically((dir / "result.json").string(), formatJson(variantResultToJson(v, r)));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "liondance: %s: %s\n", v.id.c_str(), e.what());
    ok = false;
  }
  return ok;
}

}  // namespace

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
      if (!by_id.count(id)) throw InputError::setting("only", "no variant \"" + id + "\" in " + file);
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

nlohmann::json variantResultToJson(const Variant& v, const VariantResult& r) {
  nlohmann::json j;
  j["format"] = formatString("result", FormatVersion{1, 1});
  j["id"] = v.id;
  j["scene"] = v.scene;
  j["overrides"] = v.sets;
  j["status"] = r.status;
  if (!r.message.empty()) j["message"] = r.message;
  if (r.planned && r.status == "found") {
    j["moves"] = r.moves;
    j["walks"] = r.walks;
    j["jumps"] = r.jumps;
    j["turns"] = r.turns;
  }
  if (r.planned) {
    j["expanded"] = r.expanded;
    j["plan_ms"] = r.plan_ms;
  }
  if (r.rendered) {
    j["frames"] = r.frames;
    j["render_s"] = r.render_s;
    j["fps"] = r.fps;
  }
  if (!r.backend.empty()) j["backend"] = r.backend;
  return j;
}

BatchSummary runBatch(const std::vector<Variant>& variants, const std::vector<const Variant*>& chosen,
                      const std::string& outdir, const VariantWork& work, std::FILE* out) {
  const fs::path root(outdir);
  std::error_code error;
  fs::create_directories(root, error);
  if (error) throw std::runtime_error("cannot create " + outdir + ": " + error.message());
  BatchSummary summary;
  summary.total = variants.size();
  summary.chosen = chosen.size();
  for (const Variant* v : chosen) {
    if (stopSignal() != 0) break;
    bool stopped = false;
    summary.ok = runVariant(*v, root, work, summary.counts, stopped, out) && summary.ok;
    std::fflush(out);
    if (!stopped) ++summary.done;
  }
  std::string tally;
  for (const auto& [status, n] : summary.counts) tally += ", " + std::to_string(n) + " " + status;
  std::fprintf(out, "batch: %zu of %zu variant(s)%s\n", summary.chosen, summary.total, tally.c_str());
  if (const int signal = stopSignal(); signal != 0 && summary.done < summary.chosen) {
    std::fflush(out);
    std::fprintf(stderr, "liondance: batch: stopped by %s after %zu of %zu variant(s)\n",
                 stopSignalName(signal), summary.done, summary.chosen);
    summary.stopped_by = signal;
  }
  return summary;
}

}  // namespace liondance
