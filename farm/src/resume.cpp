#include "liondance/farm/resume.h"

#include <utility>

#include "liondance/base/atomic_file.h"

namespace liondance {

FrameRun::FrameRun(std::vector<int> frames, bool skip_existing, std::function<void(const Progress&)> report)
    : frames_(std::move(frames)), skip_existing_(skip_existing), report_(std::move(report)) {
  progress_.total = static_cast<int>(frames_.size());
}

std::vector<std::string> FrameRun::clearDeadRuns(const std::string& directory) const {
  return skip_existing_ ? removeStaleTemporaries(directory) : std::vector<std::string>{};
}

void FrameRun::begin() {
  start_ = std::chrono::steady_clock::now();
  if (report_) report_(progress_);
}

bool FrameRun::keep(int f, const std::function<bool(int)>& complete) {
  if (!skip_existing_ || !complete(f)) return false;
  ++progress_.skipped;
  step();
  return true;
}

void FrameRun::drawn() { step(); }

void FrameRun::step() {
  ++progress_.done;
  progress_.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (report_) report_(progress_);
}

}  // namespace liondance
