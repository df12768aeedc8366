#pragma once
// How far a run over many frames has got, and the report of it on stderr.

#include <cstdio>
#include <string>
#include <utility>

namespace liondance {

/// How far a run has got.
struct Progress {
  int done = 0;          ///< frames drawn or kept so far
  int total = 0;         ///< frames this run will draw or keep
  int skipped = 0;       ///< of `done`, kept from an earlier run (resume.h)
  double elapsed = 0.0;  ///< s since the first frame began
};

/// "42s", "3m07s", "1h05m": a duration as progress lines print it.
std::string formatDuration(double seconds);

/// Progress on `out` (stderr): a bar redrawn in place on a terminal;
/// otherwise one plain line every `every` seconds (CI logs stay readable),
/// and the last, prefixed "liondance: `label`: ".
class ProgressReport {
 public:
  ProgressReport(bool terminal, double every, std::string label = "render", std::FILE* out = stderr)
      : terminal_(terminal), every_(every), label_(std::move(label)), out_(out) {}

  void operator()(const Progress& p);

 private:
  bool terminal_;
  double every_;
  std::string label_;
  std::FILE* out_;
  double next_ = 0.0;
};

}  // namespace liondance
