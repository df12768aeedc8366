// Every input the fuzzers found crashing a reader (tests/fuzz/regressions/
// TARGET/*), replayed through the same reader as the fuzz target: it must now
// be rejected cleanly (an InputError with a message) — or accepted, for an
// input whose name contains ".accepted" (a crash on valid input). Any other
// exception fails the test; under the sanitizer suite so does any memory or
// undefined-behaviour error.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "readers.h"

namespace liondance::fuzz {
namespace {

const std::filesystem::path kRegressions = LIONDANCE_FUZZ_REGRESSIONS_DIR;

struct Target {
  const char* name;
  bool (*read)(const std::string&, std::string&);
};

// Printed by name in ctest's list, not as raw bytes.
void PrintTo(const Target& target, std::ostream* out) { *out << target.name; }

class Regressions : public ::testing::TestWithParam<Target> {};

TEST_P(Regressions, ReplayCleanly) {
  const std::filesystem::path dir = kRegressions / GetParam().name;
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no regressions for " << GetParam().name;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string name = entry.path().filename().string();
    std::string error;
    bool accepted = false;
    try {
      accepted = GetParam().read(bytes, error);
    } catch (const std::exception& e) {
      ADD_FAILURE() << entry.path() << ": escaped with " << e.what();
      continue;
    }
    if (name.find(".accepted") != std::string::npos) {
      EXPECT_TRUE(accepted) << entry.path() << ": " << error;
    } else {
      EXPECT_FALSE(accepted) << entry.path() << " was accepted";
      EXPECT_FALSE(error.empty()) << entry.path();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Fuzz, Regressions,
                         ::testing::Values(Target{"scene", readScene}, Target{"plan", readPlan},
                                           Target{"motion", readMotion}, Target{"model", readModel},
                                           Target{"frame_spec", readFrameSpec}),
                         [](const ::testing::TestParamInfo<Target>& target) {
                           return std::string(target.param.name);
                         });

}  // namespace
}  // namespace liondance::fuzz
