#pragma once
// One run over a list of frames that a later run can resume: with
// skip-existing, frames an earlier run finished are kept and the
// temporaries of runs that are gone are removed; the run counts what it
// drew and kept and reports its progress. The drawing is the caller's.

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "liondance/farm/progress.h"

namespace liondance {

class FrameRun {
 public:
  /// `frames`: this run's (selectFrames); `report`: called once before the
  /// first frame and after each (empty: no report).
  FrameRun(std::vector<int> frames, bool skip_existing, std::function<void(const Progress&)> report);

  /// With skip-existing, removes from `directory` the temporaries of runs
  /// that are gone (base/atomic_file.h) and returns them; else nothing.
  std::vector<std::string> clearDeadRuns(const std::string& directory) const;

  const std::vector<int>& frames() const { return frames_; }

  /// Starts the clock and reports 0 of the frames done.
  void begin();
  /// With skip-existing, whether frame `f` is kept: `complete(f)` (its files
  /// exist and are whole); a kept frame is done and reported.
  bool keep(int f, const std::function<bool(int)>& complete);
  /// A frame drawn: done and reported.
  void drawn();

  int selected() const { return static_cast<int>(frames_.size()); }
  int skipped() const { return progress_.skipped; }

 private:
  void step();

  std::vector<int> frames_;
  bool skip_existing_;
  std::function<void(const Progress&)> report_;
  Progress progress_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace liondance
