#pragma once
// Frame selections in the render-farm grammar (OpenCue, Deadline), and the
// deterministic share of them one shard renders.
//
//   spec  := item ("," item)*
//   item  := N | A "-" B | A "-" B "x" STEP | A ":" B
//
// Indices are the motion's, from 0. "A-B" and "A-BxS" run from A to B
// inclusive (every S-th frame); A ≤ B, S ≥ 1, B must exist. "A:B" is the
// older form: B is clamped to the last frame. The result is sorted with
// duplicates removed, so "0-10,5-15" selects 0..15 once each. OpenCue's
// interleave "A-B:N" is not supported and says so.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace liondance {

/// Parses `spec` against a motion of `frame_count` frames (≥ 1). Throws
/// InputError naming the setting `setting` ("frames"; the command line maps
/// it to its flag), the spec and the reason.
std::vector<int> parseFrameSpec(const std::string& spec, int frame_count,
                                const std::string& setting = "frames");

/// One of `count` shards: index in [0, count).
struct Shard {
  int index = 0;
  int count = 1;
  std::string source;  ///< where it came from: "" when given as I/N, "Slurm job array: …", …
};

/// Parses "I/N" (0 ≤ I < N ≤ 100000); "auto" reads the environment through
/// `getenv` (a parameter so tests can give their own): a Slurm job array
/// (SLURM_ARRAY_TASK_ID − SLURM_ARRAY_TASK_MIN of SLURM_ARRAY_TASK_COUNT; an
/// array with a step or with gaps is refused) or a Kubernetes Indexed Job
/// (JOB_COMPLETION_INDEX of LIONDANCE_SHARD_COUNT, which the Job's spec must
/// set). Throws InputError naming the setting `setting` otherwise.
Shard parseShard(const std::string& text, const std::function<const char*(const char*)>& getenv,
                 const std::string& setting = "shard");

/// The frames of `selected` that `shard` renders: every count-th one from
/// position index (round robin, so each shard gets early and late frames and
/// similar work). The shards together hold every selected frame exactly once.
std::vector<int> shardFrames(const std::vector<int>& selected, const Shard& shard);

/// The frames one run draws: those `spec` selects among `frame_count` (every
/// frame when `spec` is ""), then `shard`'s share of them.
std::vector<int> selectFrames(const std::string& spec, int frame_count, const Shard& shard);

}  // namespace liondance
