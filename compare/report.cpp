#include "report.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "liondance/base/format.h"

namespace liondance::cli {
namespace {

std::string number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return formatShort(value);
}

std::string pixelsOver(std::uint64_t count, double percent, const char* option, double threshold) {
  return std::to_string(count) + (count == 1 ? " pixel (" : " pixels (") + number(percent) + "%) over " +
         option + " " + number(threshold);
}

std::string upper(const char* text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

nlohmann::json finite(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
}

const char* kindName(InputKind kind) {
  switch (kind) {
    case InputKind::kImages:
      return "images";
    case InputKind::kFolders:
      return "folders";
    case InputKind::kPatterns:
      return "patterns";
  }
  return "images";
}

}  // namespace

Verdict overallVerdict(const std::vector<PairResult>& results) {
  if (results.empty()) return Verdict::kMissing;
  Verdict verdict = Verdict::kPass;
  for (const PairResult& r : results) verdict = worse(verdict, r.verdict);
  return verdict;
}

void printPair(std::ostream& out, const PairResult& r, const Thresholds& t) {
  out << "Comparing \"" << r.pair.a << "\" and \"" << r.pair.b << "\"\n";
  if (r.metrics) {
    const Metrics& m = *r.metrics;
    out << "  mean error = " << number(m.mean) << "\n"
        << "  RMS error  = " << number(m.rms) << "\n"
        << "  PSNR       = " << number(m.psnr) << " dB\n"
        << "  max error  = " << number(m.max);
    if (m.max != 0.0) out << " at (" << m.max_x << ", " << m.max_y << ", " << m.max_channel << ")";
    out << "\n"
        << "  " << pixelsOver(m.over_warn, m.percentOverWarn(), "--warn", t.warn) << "\n"
        << "  " << pixelsOver(m.over_fail, m.percentOverFail(), "--fail", t.fail) << "\n";
    if (!r.diff.empty()) out << "  diff: " << r.diff << "\n";
  }
  out << upper(nameOf(kVerdictNames, r.verdict)) << "  " << r.pair.name;
  if (!r.reason.empty()) out << ": " << r.reason;
  out << "\n";
}

void printSummary(std::ostream& out, const std::vector<PairResult>& results) {
  const Verdict overall = overallVerdict(results);
  out << "compared " << results.size() << (results.size() == 1 ? " pair" : " pairs");
  const char* separator = ": ";
  for (const auto& entry : kVerdictNames) {
    std::size_t count = 0;
    for (const PairResult& r : results) count += r.verdict == entry.value ? 1 : 0;
    if (count == 0) continue;
    out << separator << count << " " << entry.name;
    separator = ", ";
  }
  out << ": " << upper(nameOf(kVerdictNames, overall)) << " (exit " << exitCodeOf(overall) << ")\n";
}

nlohmann::json reportJson(const std::string& a, const std::string& b, InputKind kind, const Thresholds& t,
                          const std::vector<PairResult>& results) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const PairResult& r : results) {
    nlohmann::json pair = {{"name", r.pair.name},
                           {"a", r.pair.a},
                           {"b", r.pair.b},
                           {"verdict", nameOf(kVerdictNames, r.verdict)},
                           {"exit_code", exitCodeOf(r.verdict)}};
    if (!r.reason.empty()) pair["reason"] = r.reason;
    if (!r.diff.empty()) pair["diff"] = r.diff;
    if (r.metrics) {
      const Metrics& m = *r.metrics;
      nlohmann::json max_at;
      if (m.max != 0.0) max_at = {{"x", m.max_x}, {"y", m.max_y}, {"channel", m.max_channel}};
      pair["metrics"] = {{"width", m.width},
                         {"height", m.height},
                         {"channels", m.channels},
                         {"pixels", m.pixels},
                         {"mean_error", finite(m.mean)},
                         {"rms_error", finite(m.rms)},
                         {"psnr_db", finite(m.psnr)},
                         {"max_error", finite(m.max)},
                         {"max_at", max_at},
                         {"pixels_over_warn", m.over_warn},
                         {"percent_over_warn", m.percentOverWarn()},
                         {"pixels_over_fail", m.over_fail},
                         {"percent_over_fail", m.percentOverFail()}};
    }
    pairs.push_back(pair);
  }
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& entry : kVerdictNames) {
    std::size_t count = 0;
    for (const PairResult& r : results) count += r.verdict == entry.value ? 1 : 0;
    counts[entry.name] = count;
  }
  const Verdict overall = overallVerdict(results);
  return {{"format", "liondance-compare/1"},
          {"a", a},
          {"b", b},
          {"inputs", kindName(kind)},
          {"thresholds",
           {{"fail", t.fail},
            {"failpercent", t.fail_percent},
            {"warn", t.warn},
            {"warnpercent", t.warn_percent},
            {"hardfail", finite(t.hard_fail)}}},
          {"pairs", pairs},
          {"counts", counts},
          {"verdict", nameOf(kVerdictNames, overall)},
          {"exit_code", exitCodeOf(overall)}};
}

}  // namespace liondance::cli
