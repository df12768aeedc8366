#include "liondance/farm/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace liondance {
namespace {

/// What a report prints for `steps`.
std::string printed(bool terminal, const std::vector<Progress>& steps) {
  std::FILE* f = std::tmpfile();
  ProgressReport report(terminal, 5.0, "render", f);
  for (const Progress& p : steps) report(p);
  std::rewind(f);
  char buffer[1024] = {};
  const std::string text(buffer, std::fread(buffer, 1, sizeof buffer - 1, f));
  std::fclose(f);
  return text;
}

TEST(FormatDuration, SecondsMinutesHours) {
  EXPECT_EQ(formatDuration(0.4), "0s");
  EXPECT_EQ(formatDuration(59.4), "59s");
  EXPECT_EQ(formatDuration(187), "3m07s");
  EXPECT_EQ(formatDuration(3900), "1h05m");
}

TEST(ProgressReport, PlainLinesAreSpacedAndSayWhatWasKept) {
  // The start prints nothing, the first frame prints, then nothing within
  // 5 s, and the last always.
  EXPECT_EQ(
      printed(false, {{0, 10, 0, 0.0}, {2, 10, 1, 1.0}, {3, 10, 1, 2.0}, {10, 10, 1, 3.0}}),
      "liondance: render: 2/10 frames (20%), 1.0 fps, 1s elapsed, ETA 8s, 1 kept from an earlier run\n"
      "liondance: render: 10/10 frames (100%), 3.0 fps, 3s elapsed, ETA 0s, 1 kept from an earlier run\n");
}

TEST(ProgressReport, TerminalBarEndsItsLineAtTheEnd) {
  EXPECT_EQ(printed(true, {{4, 4, 0, 2.0}}),
            "\r[##############################] 4/4 frames  2.0 fps  ETA 0s \n");
}

}  // namespace
}  // namespace liondance
