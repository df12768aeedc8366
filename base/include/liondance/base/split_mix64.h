#pragma once
// splitmix64 (Steele, Lea and Flood; Vigna's reference code): a tiny, fully
// specified generator, so a seed gives the same numbers on every platform
// (the std:: distributions are implementation-defined). Pole layouts
// (planner) and the lion's blinks (animator) draw from it.

#include <cstdint>

namespace liondance {

struct SplitMix64 {
  std::uint64_t state;

  /// The next 64 random bits.
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  /// Uniform in [lo, hi): the next 53 bits as a fraction of 2^53.
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0);
  }
};

}  // namespace liondance
