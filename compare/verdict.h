#pragma once
// The judgement of one pair of images, with idiff's thresholds and meanings
// (OpenImageIO's image comparison tool), and the exit code it maps to.

#include <array>
#include <cstdint>
#include <limits>
#include <string>

#include "liondance/base/enum_names.h"

namespace liondance::cli {

/// Differences are absolute, per channel, in the images' own values (PNG
/// 0..1 after dividing by 255, EXR as stored). A pixel is "over" a threshold
/// when any of its channels differs by more than it.
struct Thresholds {
  double fail = 1e-6;         ///< --fail: a pixel fails when a channel differs by more
  double fail_percent = 0.0;  ///< --failpercent: % of pixels allowed to fail, 0..100
  double warn = 1e-6;         ///< --warn: a pixel warns when a channel differs by more
  double warn_percent = 0.0;  ///< --warnpercent: % of pixels allowed to warn, 0..100
  double hard_fail = std::numeric_limits<double>::infinity();  ///< --hardfail: no channel may differ by more

  /// Throws InputError naming the option: thresholds >= 0, percents in 0..100.
  void validate() const;
};

/// What one pair's comparison found. The first three are judged from the
/// pixels; the last three mean the pixels could not be compared.
enum class Verdict { kPass, kWarn, kFail, kMismatch, kUnreadable, kMissing };

inline constexpr std::array<EnumName<Verdict>, 6> kVerdictNames{{{Verdict::kPass, "pass"},
                                                                 {Verdict::kWarn, "warn"},
                                                                 {Verdict::kFail, "fail"},
                                                                 {Verdict::kMismatch, "mismatch"},
                                                                 {Verdict::kUnreadable, "unreadable"},
                                                                 {Verdict::kMissing, "missing"}}};

/// 0 pass, 1 warn, 2 fail, 3 different sizes or channel counts, 4 a file
/// missing (on one side only), truncated or unreadable.
int exitCodeOf(Verdict verdict);

/// The one whose exit code is larger (4 > 3 > 2 > 1 > 0); `a` on a tie.
Verdict worse(Verdict a, Verdict b);

/// The numbers ImageBufAlgo::compare gives for one pair of equal-sized images.
struct Metrics {
  int width = 0, height = 0, channels = 0;
  double mean = 0.0;  ///< mean absolute difference over all channels of all pixels
  double rms = 0.0;   ///< root mean square difference, same
  double psnr = std::numeric_limits<double>::infinity();  ///< 20 log10(1 / rms), dB; inf when identical
  double max = 0.0;                                       ///< largest channel difference
  int max_x = 0, max_y = 0;                               ///< where (pixels, origin top left)
  std::string max_channel;                                ///< and in which channel ("R", or "3" unnamed)
  std::uint64_t pixels = 0;                               ///< width * height
  std::uint64_t over_warn = 0;                            ///< pixels with a channel over --warn
  std::uint64_t over_fail = 0;                            ///< pixels with a channel over --fail

  double percentOverWarn() const {
    return pixels ? 100.0 * static_cast<double>(over_warn) / static_cast<double>(pixels) : 0.0;
  }
  double percentOverFail() const {
    return pixels ? 100.0 * static_cast<double>(over_fail) / static_cast<double>(pixels) : 0.0;
  }
};

/// idiff's rule: FAIL when more than fail_percent % of the pixels are over
/// --fail, or any channel differs by more than --hardfail; otherwise WARN
/// when more than warn_percent % are over --warn; otherwise PASS.
Verdict judge(const Metrics& metrics, const Thresholds& thresholds);

}  // namespace liondance::cli
