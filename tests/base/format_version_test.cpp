#include "liondance/base/format_version.h"

#include <gtest/gtest.h>

namespace liondance {
namespace {

const std::vector<FormatVersion> kKnown{{1, 0}, {1, 1}};

std::string errorOf(const std::string& text) {
  try {
    parseFormat(text, "motion", kKnown, "m.json", "/format");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FormatVersion, WritesMinorZeroAsTheMajorAlone) {
  EXPECT_EQ(formatString("plan", {1, 0}), "liondance-plan/1");
  EXPECT_EQ(formatString("plan", {1, 1}), "liondance-plan/1.1");
  EXPECT_EQ((FormatVersion{2, 3}).text(), "2.3");
}

TEST(FormatVersion, ReadsEveryKnownVersionAndTheShortForm) {
  EXPECT_EQ(parseFormat("liondance-motion/1", "motion", kKnown, "m", ""), (FormatVersion{1, 0}));
  EXPECT_EQ(parseFormat("liondance-motion/1.0", "motion", kKnown, "m", ""), (FormatVersion{1, 0}));
  EXPECT_EQ(parseFormat("liondance-motion/1.1", "motion", kKnown, "m", ""), (FormatVersion{1, 1}));
}

TEST(FormatVersion, RefusesANewerVersionNamingBoth) {
  EXPECT_EQ(errorOf("liondance-motion/1.2"),
            "m.json: /format: version 1.2 is newer than this program reads (1.1): upgrade liondance to read "
            "\"liondance-motion/1.2\"");
  EXPECT_EQ(errorOf("liondance-motion/2"),
            "m.json: /format: version 2.0 is newer than this program reads (1.1): upgrade liondance to read "
            "\"liondance-motion/2\"");
}

TEST(FormatVersion, RefusesOtherKindsAndMalformedVersions) {
  EXPECT_EQ(errorOf("liondance-plan/1"),
            "m.json: /format: must be \"liondance-motion/1.1\" (a liondance motion file), not \"liondance-plan/1\"");
  for (const char* bad : {"liondance-motion/", "liondance-motion/1.", "liondance-motion/01", "liondance-motion/1.x",
                          "liondance-motion/-1", "liondance-motion/1.0.0"})
    EXPECT_NE(errorOf(bad).find("has no <major>.<minor> version"), std::string::npos) << bad;
  EXPECT_NE(errorOf("liondance-motion/0.9").find("is not one this program reads (it reads versions 1.0 to 1.1)"),
            std::string::npos);
}

}  // namespace
}  // namespace liondance
