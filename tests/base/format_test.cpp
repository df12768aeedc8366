#include "liondance/base/format.h"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>

namespace liondance {
namespace {

// formatShort replaced `std::ostringstream << v` in messages: the same text.
TEST(Format, ShortIsTheStreamsText) {
  for (double v : {0.0, -0.0, 0.05, 16.0, 1e6, 1e300, -1e300, 123456789.0, 2.0 / 3.0, 1e-7,
                   std::numeric_limits<double>::infinity()}) {
    std::ostringstream out;
    out << v;
    EXPECT_EQ(formatShort(v), out.str()) << v;
  }
}

TEST(Format, SignificantAndFixed) {
  EXPECT_EQ(formatSignificant(0.95, 4), "0.95");
  EXPECT_EQ(formatSignificant(1.23456, 4), "1.235");
  EXPECT_EQ(formatFixed(0.9, 3), "0.900");
  EXPECT_EQ(formatFixed(-1.23456, 3), "-1.235");
  EXPECT_EQ(formatFixed(1e308, 3).size(), 313u);
}

}  // namespace
}  // namespace liondance
