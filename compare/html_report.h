#pragma once
// `liondance compare --report DIR`: a self-contained HTML page,
// DIR/index.html, for a person to open after a failed run (file://, no
// network): a summary (the counts per verdict, the thresholds), then one row
// per pair sorted worst first, with the reference, the new frame and the
// heat map side by side, a control that flips or slides between reference
// and new, and the metrics. The images lie next to it (DIR/ref, DIR/new,
// DIR/diff, always PNG); the data (the --json report) is inlined, since a
// page on file:// cannot fetch its own JSON. No timestamps: the same inputs
// give the same page, byte for byte.

#include <string>
#include <vector>

#include "image_compare.h"

namespace liondance::cli {

/// The report folder while it is written: a hidden temporary beside DIR
/// (base/atomic_file.h's name), renamed over DIR when complete, so a
/// reader never sees half a report.
class HtmlReport {
 public:
  /// Creates the temporary folder. Throws std::runtime_error when DIR is
  /// an existing file or a non-empty folder without an index.html (it
  /// replaces only an earlier report), or the folder cannot be made.
  explicit HtmlReport(std::string dir);
  ~HtmlReport();  ///< removes the temporary when commit() was not reached
  HtmlReport(const HtmlReport&) = delete;
  HtmlReport& operator=(const HtmlReport&) = delete;

  /// Where comparePair writes the pair's heat map (a PNG in the temporary).
  std::string diffPathFor(const FramePair& pair) const;

  /// Copies the images (a PNG as it is, anything else converted to PNG),
  /// writes index.html and renames the folder over DIR. Throws
  /// std::runtime_error naming the file that could not be written.
  void commit(const std::string& a, const std::string& b, InputKind kind, const Thresholds& thresholds,
              const std::vector<PairResult>& results);

 private:
  std::string dir_, temporary_;
  bool committed_ = false;
};

/// The file name a pair's images have in the report folder: its name, with
/// ".png" appended unless it already ends so.
std::string reportImageName(const std::string& name);

/// The order of the rows: worst verdict first (missing, unreadable,
/// mismatch, fail, warn, pass), then most pixels over --fail, largest max
/// error, largest mean error; ties keep the compare order (by name).
std::vector<const PairResult*> worstFirst(const std::vector<PairResult>& results);

/// The page itself (index.html's text), for the given rows.
std::string reportHtml(const std::string& a, const std::string& b, InputKind kind,
                       const Thresholds& thresholds, const std::vector<PairResult>& results);

}  // namespace liondance::cli
