#include "liondance/farm/resume.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace liondance {
namespace {

TEST(FrameRun, KeepsCompleteFramesOnlyWithSkipExisting) {
  std::vector<Progress> seen;
  FrameRun run({0, 2, 4}, true, [&](const Progress& p) { seen.push_back(p); });
  const std::set<int> complete{2};
  run.begin();
  std::vector<int> drawn;
  for (int f : run.frames()) {
    if (run.keep(f, [&](int g) { return complete.count(g) > 0; })) continue;
    drawn.push_back(f);
    run.drawn();
  }
  EXPECT_EQ(drawn, (std::vector<int>{0, 4}));
  EXPECT_EQ(run.selected(), 3);
  EXPECT_EQ(run.skipped(), 1);
  ASSERT_EQ(seen.size(), 4u);  // the start, then one a frame
  EXPECT_EQ(seen.front().done, 0);
  EXPECT_EQ(seen.back().done, 3);
  EXPECT_EQ(seen.back().total, 3);
  EXPECT_EQ(seen.back().skipped, 1);
}

TEST(FrameRun, WithoutSkipExistingEveryFrameIsDrawn) {
  FrameRun run({1, 2}, false, {});
  run.begin();
  EXPECT_FALSE(run.keep(1, [](int) { return true; }));
  EXPECT_TRUE(run.clearDeadRuns(".").empty());
  EXPECT_EQ(run.skipped(), 0);
}

}  // namespace
}  // namespace liondance
