#pragma once
// The batch driver: many variants of scenes in one process, a sweep's unit
// of work (starting a process per variant costs more than planning most of
// them). Each line of VARIANTS.jsonl is one variant:
//   {"id": "v0007", "scene": "/abs/a.json", "set": ["/planner/weights/3=4"],
//    "render": {"size": "320x180", "frames": "0-60x10"}}
// and gets OUTDIR/ID/ with what the caller's work writes there (plan.json,
// frames/) and OUTDIR/ID/result.json, written atomically. The farm reads
// the file, picks the variants (by id, by shard), prepares each folder,
// records each result and tallies them; the stages' work is a callback.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace liondance {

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

/// Reads a variants file. InputError naming the file and line for a
/// malformed line, a bad or repeated id, an unknown key.
std::vector<Variant> readVariants(const std::string& file);

/// The variants this process runs, in file order: those `only` names (all
/// when it is empty; InputError naming the setting "only" for an unknown
/// id), then the share of them that shard `shard_text` takes ("I/N" or
/// "auto", frame_spec.h; "" : all), round robin.
std::vector<const Variant*> selectVariants(const std::vector<Variant>& variants,
                                           const std::vector<std::string>& only,
                                           const std::string& shard_text, const std::string& file);

/// What one variant gave: result.json's fields. Only what was measured is
/// written: expanded and plan_ms once it was planned, the move counts for a
/// found plan, frames, render_s and fps once it was rendered.
struct VariantResult {
  std::string status = "bad_input";  ///< found, no_path, gave_up, bad_input, failed
  std::string message;
  bool planned = false;   ///< the planner ran: expanded, plan_ms (moves when found)
  bool rendered = false;  ///< frames were drawn: frames, render_s, fps
  std::size_t moves = 0, walks = 0, jumps = 0, turns = 0;
  std::uint64_t expanded = 0;
  double plan_ms = 0.0;
  int frames = 0;
  double render_s = 0.0, fps = 0.0;
  std::string backend;
  int stopped_by = 0;  ///< the signal that stopped its render
};

/// result.json (liondance-result/1.1: 1.1 leaves out what was not measured,
/// where 1.0 wrote zeros).
nlohmann::json variantResultToJson(const Variant& variant, const VariantResult& result);

/// The stage work of one variant in its folder `dir` (made, and emptied of
/// an earlier run's plan.json, result.json and frames/), filling `result`.
/// An InputError makes the variant bad_input, another exception failed
/// (the batch goes on either way; their message is the result's).
using VariantWork =
    std::function<void(const Variant& variant, const std::string& dir, VariantResult& result)>;

struct BatchSummary {
  std::size_t total = 0;              ///< variants in the file
  std::size_t chosen = 0;             ///< of them, this process's
  std::size_t done = 0;               ///< of them, run to their result.json
  bool ok = true;                     ///< false: a write failed, or a variant failed
  int stopped_by = 0;                 ///< the signal that stopped the batch before the end, 0 if none
  std::map<std::string, int> counts;  ///< variants by status
};

/// Runs `work` for each of `chosen` in `outdir` (made; std::runtime_error
/// if it cannot be), one line per variant on `out`, and a tally line
/// ("batch: 3 of 4 variant(s), 2 found, 1 no_path"). Between variants and
/// inside them the stop signal is polled (base/stop_signal.h, installed by
/// the caller): the variant in hand gets no result.json, no later one
/// starts, and stderr says how far it got.
BatchSummary runBatch(const std::vector<Variant>& variants, const std::vector<const Variant*>& chosen,
                      const std::string& outdir, const VariantWork& work, std::FILE* out = stdout);

}  // namespace liondance
