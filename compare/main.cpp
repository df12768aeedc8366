// liondance-compare A B: compares rendered frames, two images, two folders or
// two frame patterns, with idiff's thresholds. The helper behind
// `liondance compare`, which execs it: a separate program so that only it
// loads OpenImageIO and the ~260 libraries that come with it.
//
// Exit codes (compare's own; the worst pair wins, 4 > 3 > 2 > 1 > 0):
// 0 pass, 1 warn, 2 fail, 3 different sizes or channel counts, 4 a file
// missing on one side, truncated or unreadable, 5 a usage error, 6 a --diff
// or --json output, the --report page (or the report on stdout) that could
// not be written.

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "frame_pairs.h"
#include "html_report.h"
#include "image_compare.h"
#include "liondance/base/atomic_file.h"
#include "liondance/base/input_error.h"
#include "liondance/base/json.h"
#include "liondance/base/stop_signal.h"
#include "liondance/base/version.h"
#include "report.h"

namespace {

constexpr int kExitUsage = 5;
constexpr int kExitWrite = 6;

bool endsWithImageExtension(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  return extension == ".png" || extension == ".exr" || extension == ".PNG" || extension == ".EXR";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace liondance;
  using namespace liondance::cli;
  // "liondance compare" when run through the main program, which sets argv[0] so.
  const std::string program =
      argc > 0 && std::string(argv[0]) == "liondance compare"
          ? std::string(argv[0])
          : std::filesystem::path(argc > 0 ? argv[0] : "liondance-compare").filename().string();
  // SIGTERM / SIGINT remove the temporary of a write in progress.
  installExitHandlers();
  CLI::App app{
      "Compare rendered frames: two images, two folders (every *.png and *.exr, matched by name) "
      "or two frame patterns (out/lion_####.png, every frame number in either)",
      program};
  app.set_version_flag("--version", std::string("liondance ") + kVersion);
  std::string a, b, diff, json, report_dir;
  Thresholds thresholds;
  app.add_option("A", a, "Image, folder or frame pattern (the reference)")->required();
  app.add_option("B", b, "Image, folder or frame pattern of the same kind")->required();
  app.add_option("--fail", thresholds.fail, "A pixel fails when a channel differs by more (default 1e-6)");
  app.add_option("--failpercent", thresholds.fail_percent,
                 "FAIL when more than this % of the pixels fail (default 0)");
  app.add_option("--warn", thresholds.warn, "A pixel warns when a channel differs by more (default 1e-6)");
  app.add_option("--warnpercent", thresholds.warn_percent,
                 "WARN when more than this % of the pixels warn (default 0)");
  app.add_option("--hardfail", thresholds.hard_fail, "FAIL when any channel differs by more (default inf)");
  app.add_option("--diff", diff,
                 "Heat map of the differences: OUT.png for two images, a folder for folders and patterns "
                 "(one per frame, named as the frame)");
  app.add_option("--json", json, "Write a machine-readable report (liondance-compare/1)");
  app.add_option("--report", report_dir,
                 "Write an HTML page, DIR/index.html, with the images beside it: the pairs worst first, "
                 "reference, new and heat map side by side (open it in a browser; no network)");
  app.footer(
      "Exit codes: 0 pass, 1 warn, 2 fail, 3 different sizes or channel counts, 4 a file missing, "
      "truncated or unreadable (the worst pair wins), 5 usage error, 6 an output (--diff, --json, --report) "
      "could not be written.\n"
      "Differences are absolute per channel (PNG values 0..1).");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitUsage;
  }

  std::vector<PairResult> results;
  FramePairs frames;
  try {
    thresholds.validate();
    frames = matchFrames(a, b);
    if (!diff.empty() && frames.kind == InputKind::kImages && !endsWithImageExtension(diff))
      throw InputError::option("--diff",
                               "for two images, must be a file ending in .png or .exr, not \"" + diff + "\"");
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", program.c_str(), e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program.c_str(), e.what());
    return exitCodeOf(Verdict::kUnreadable);
  }

  try {
    std::unique_ptr<HtmlReport> report;
    if (!report_dir.empty()) report = std::make_unique<HtmlReport>(report_dir);
    if (!diff.empty() && frames.kind != InputKind::kImages) {
      std::error_code error;
      std::filesystem::create_directories(diff, error);
      if (error || !std::filesystem::is_directory(diff))
        throw std::runtime_error("cannot create the --diff folder " + diff + ": " +
                                 (error ? error.message() : std::string("a file is in the way")));
    }
    for (const FramePair& pair : frames.pairs) {
      const std::string diff_path = diff.empty() ? std::string()
                                    : frames.kind == InputKind::kImages
                                        ? diff
                                        : (std::filesystem::path(diff) / pair.name).string();
      results.push_back(comparePair(pair, thresholds, diff_path, report ? report->diffPathFor(pair) : ""));
      printPair(std::cout, results.back(), thresholds);
    }
    if (frames.pairs.empty())
      std::cout << (frames.kind == InputKind::kPatterns ? "no files match " + a + " or " + b
                                                        : "no *.png or *.exr in " + a + " or " + b)
                << "\n";
    printSummary(std::cout, results);
    if (!json.empty())
      writeFileAtomically(json, formatJson(reportJson(a, b, frames.kind, thresholds, results)));
    if (report) {
      report->commit(a, b, frames.kind, thresholds, results);
      std::cout << "report: " << report_dir << "/index.html\n";
    }
    // The report itself: a full disk or a closed pipe is a failed write too.
    errno = 0;
    if (!std::cout.flush() || std::fflush(stdout) != 0 || std::ferror(stdout)) {
      const int error = errno;
      throw std::runtime_error(std::string("cannot write standard output: ") +
                               (error != 0 ? std::strerror(error) : "write error"));
    }
  } catch (const std::exception& e) {
    std::cout.flush();
    std::fprintf(stderr, "%s: error: %s\n", program.c_str(), e.what());
    return kExitWrite;
  }
  return exitCodeOf(overallVerdict(results));
}
