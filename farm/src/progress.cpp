#include "liondance/farm/progress.h"

#include <cmath>

namespace liondance {

std::string formatDuration(double seconds) {
  const long s = std::lround(seconds);
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, s / 60 % 60);
  else if (s >= 60)
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%lds", s);
  return buffer;
}

void ProgressReport::operator()(const Progress& p) {
  const double fps = p.elapsed > 0.0 ? (p.done - p.skipped) / p.elapsed : 0.0;
  const double eta = fps > 0.0 ? (p.total - p.done) / fps : 0.0;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = p.total > 0 ? kWidth * p.done / p.total : kWidth;
    std::fprintf(out_, "\r[%s%s] %d/%d frames  %.1f fps  ETA %s ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), p.done, p.total, fps,
                 formatDuration(eta).c_str());
    if (p.done == p.total) std::fputc('\n', out_);
    std::fflush(out_);
    return;
  }
  const bool last = p.done == p.total;
  if (p.done == 0 || (!last && p.elapsed < next_)) return;
  next_ = p.elapsed + every_;
  std::fprintf(out_, "liondance: %s: %d/%d frames (%d%%), %.1f fps, %s elapsed, ETA %s%s\n", label_.c_str(),
               p.done, p.total, p.total > 0 ? 100 * p.done / p.total : 100, fps,
               formatDuration(p.elapsed).c_str(), formatDuration(eta).c_str(),
               p.skipped ? (", " + std::to_string(p.skipped) + " kept from an earlier run").c_str() : "");
  std::fflush(out_);
}

}  // namespace liondance
