#include "verdict.h"

#include <cmath>
#include <cstdio>

#include "liondance/base/format.h"
#include "liondance/base/input_error.h"

namespace liondance::cli {

namespace {

std::string shortNumber(double value) { return formatShort(value); }

}  // namespace

void Thresholds::validate() const {
  auto threshold = [](const char* option, double value) {
    if (!(value >= 0.0))
      throw InputError::option(option, "must be a difference >= 0 (got " + shortNumber(value) + ")");
  };
  auto percent = [](const char* option, double value) {
    if (!(value >= 0.0 && value <= 100.0))
      throw InputError::option(option, "must be a percentage 0..100 (got " + shortNumber(value) + ")");
  };
  threshold("--fail", fail);
  threshold("--warn", warn);
  threshold("--hardfail", hard_fail);
  percent("--failpercent", fail_percent);
  percent("--warnpercent", warn_percent);
}

int exitCodeOf(Verdict verdict) {
  switch (verdict) {
    case Verdict::kPass:
      return 0;
    case Verdict::kWarn:
      return 1;
    case Verdict::kFail:
      return 2;
    case Verdict::kMismatch:
      return 3;
    case Verdict::kUnreadable:
    case Verdict::kMissing:
      return 4;
  }
  return 4;
}

Verdict worse(Verdict a, Verdict b) { return exitCodeOf(b) > exitCodeOf(a) ? b : a; }

Verdict judge(const Metrics& m, const Thresholds& t) {
  const double pixels = static_cast<double>(m.pixels);
  // A NaN difference is never "> hard_fail"; count it as the worst.
  if (static_cast<double>(m.over_fail) > t.fail_percent / 100.0 * pixels || m.max > t.hard_fail ||
      std::isnan(m.max))
    return Verdict::kFail;
  if (static_cast<double>(m.over_warn) > t.warn_percent / 100.0 * pixels) return Verdict::kWarn;
  return Verdict::kPass;
}

}  // namespace liondance::cli
