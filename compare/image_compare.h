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
  int unreadable_side = 0;         ///< unreadable: 1 when A could not be read, 2 when B (A was)
};

/// Reads both images whole (a truncated or damaged file is unreadable, not
/// half compared), compares them with ImageBufAlgo::compare and judges the
/// result. When `diff_path` is not empty and the sizes match, writes the heat
/// map there through a temporary file; a failed write throws
/// std::runtime_error naming `diff_path`. `report_diff_path`, when not
/// empty, is a second heat map, always PNG (the --report page's).
PairResult comparePair(const FramePair& pair, const Thresholds& thresholds, const std::string& diff_path,
                       const std::string& report_diff_path = std::string());

/// Writes `source` (any image OpenImageIO reads, an EXR's linear values
/// converted to sRGB) as an 8-bit PNG of at most 4 channels at `target`,
/// for a browser (a file of the --report folder: checked, not fsync'ed);
/// throws std::runtime_error naming the file that failed.
void writePreviewPng(const std::string& source, const std::string& target);

}  // namespace liondance::cli
