#pragma once
// A configuration (SPEC §2, eq. 4.4): the poles under the four feet.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace liondance {

using PoleIndex = std::int32_t;
constexpr PoleIndex kNoPole = -1;

/// Feet in the fixed order of every configuration.
enum Foot : int { kHeadLeft = 0, kHeadRight = 1, kTailLeft = 2, kTailRight = 3 };
enum class Dancer : int { kHead = 0, kTail = 1 };

/// Pole indices in the order [HL, HR, TL, TR].
using Configuration = std::array<PoleIndex, 4>;

struct ConfigurationHash {
  std::size_t operator()(const Configuration& q) const noexcept {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (PoleIndex i : q) {
      h ^= static_cast<std::uint32_t>(i);
      h *= 0xFF51AFD7ED558CCDull;
      h ^= h >> 33;
    }
    return static_cast<std::size_t>(h);
  }
};

}  // namespace liondance
