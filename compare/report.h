#pragma once
// What `liondance compare` prints and writes: per pair its metrics and a
// one-line verdict, a final summary line, and the --json report
// ("format": "liondance-compare/1").

#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "image_compare.h"

namespace liondance::cli {

/// The worst verdict over all pairs; kMissing when there are none (nothing
/// to compare is an error, not a pass).
Verdict overallVerdict(const std::vector<PairResult>& results);

/// "Comparing ..." with the metrics of a compared pair, then the verdict line
/// ("FAIL  lion_0001.png", or "MISSING  lion_0003.png: <reason>").
void printPair(std::ostream& out, const PairResult& result, const Thresholds& thresholds);

/// "compared 3 pairs: 2 pass, 1 fail: FAIL (exit 2)".
void printSummary(std::ostream& out, const std::vector<PairResult>& results);

/// The machine-readable report. Non-finite numbers (PSNR of identical images,
/// an infinite --hardfail) are null.
nlohmann::json reportJson(const std::string& a, const std::string& b, InputKind kind,
                          const Thresholds& thresholds, const std::vector<PairResult>& results);

}  // namespace liondance::cli
