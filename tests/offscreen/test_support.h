#pragma once
// Shared pieces of the offscreen tests: a tiny scene with known geometry,
// a scratch directory, and the back ends to run every rendering test on.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "context.h"
#include "liondance/animator/motion.h"
#include "liondance/planner/scene.h"

namespace liondance::test {

/// Two poles: A at (0, 0), 1.5 m high, plate radius 0.4; B at (2, 1),
/// 1.0 m high, radius 0.3. The render section asks for 160x90, 4 samples,
/// a fixed camera at (0, -6, 4) looking at (0, 0, 1), light straight down.
Scene tinyScene();

/// Three frames of a made-up lion (stick dancers, head, cloth) sliding along
/// +x over the tiny scene's pole A: independent of the planner and animator.
Motion slidingLion();

/// The demo: scenes/travel.json, and its motion as the program makes it
/// (planned and animated once per test process).
Scene demoScene();
const Motion& demoMotion();

/// A four-pole scene file in `dir` (start = goal, facing +y) with `render_json`
/// as its render section; for command-line tests with --still.
std::string writeTinySceneFile(const std::filesystem::path& dir, const std::string& render_json = "{}");

/// A fresh empty directory under the test temp dir, named after the test.
std::filesystem::path scratchDir();

/// Every file's bytes.
std::string readBytes(const std::filesystem::path& path);

/// Names of temporary files (".tmp-") left under `dir`.
std::vector<std::string> leftoverTemporaries(const std::filesystem::path& dir);

/// The CPU back ends: always present where the project's packages are.
inline const std::vector<Backend>& cpuBackends() {
  static const std::vector<Backend> all = {Backend::kOsmesa, Backend::kEgl};
  return all;
}

/// Test name suffix for a back end parameter.
inline std::string backendName(const ::testing::TestParamInfo<Backend>& param) {
  return toString(param.param);
}

}  // namespace liondance::test
