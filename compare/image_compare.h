#pragma once
// Reading and comparing one pair of images (OpenImageIO), and the diff heat
// map. The only files of liondance that include OpenImageIO's headers are
// image_compare.cpp; the main program never links it (see README.md,
// "Comparing frames").

#include <optional>
#include <string>

#include "frame_pairs.h"
#include "verdict.h"

namespace liondance::cli {

struct PairResult {
  FramePair pair;
  Verdict verdict = Verdict::kPass;
  std::string reason;              ///< why it could not be compared (missing, unreadable, mismatch)
  std::optional<Metrics> metrics;  ///< when it could
  std::string diff;                ///< the heat map written, if any
};

/// Reads both images whole (a truncated or damaged file is unreadable, not
/// half compared), compares them with ImageBufAlgo::compare and judges the
/// result. When `diff_path` is not empty and the sizes match, writes the heat
/// map there through a temporary file; a failed write throws
/// std::runtime_error naming `diff_path`.
PairResult comparePair(const FramePair& pair, const Thresholds& thresholds, const std::string& diff_path);

}  // namespace liondance::cli
