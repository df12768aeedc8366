// splitmix64 against the published reference outputs (Vigna's splitmix64.c):
// a layout's poles and a lion's blinks depend on every bit of it.
#include "liondance/base/split_mix64.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace liondance {
namespace {

TEST(SplitMix64, MatchesTheReferenceStreamFromSeedZero) {
  SplitMix64 rng{0};
  EXPECT_EQ(rng.next(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(rng.next(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(rng.next(), 0x06C45D188009454Full);
}

TEST(SplitMix64, MatchesTheReferenceStreamFromSeed1234567) {
  SplitMix64 rng{1234567};
  const std::uint64_t expected[] = {6457827717110365317ull, 3203168211198807973ull, 9817491932198370423ull,
                                    4593380528125082431ull, 16408922859458223821ull};
  for (const std::uint64_t e : expected) EXPECT_EQ(rng.next(), e);
}

TEST(SplitMix64, UniformIsTheTop53BitsScaledIntoTheRange) {
  SplitMix64 a{42}, b{42};
  const std::uint64_t bits = a.next();
  EXPECT_EQ(bits, 13679457532755275413ull);
  EXPECT_DOUBLE_EQ(b.uniform(2.0, 5.0), 2.0 + 3.0 * static_cast<double>(bits >> 11) / 9007199254740992.0);
  SplitMix64 c{7};
  for (int i = 0; i < 1000; ++i) {
    const double u = c.uniform(-1.0, 1.0);
    EXPECT_GE(u, -1.0);
    EXPECT_LT(u, 1.0);
  }
}

}  // namespace
}  // namespace liondance
