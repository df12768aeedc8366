#include "readers.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "liondance/animator/animator.h"
#include "liondance/animator/motion_io.h"
#include "liondance/base/input_error.h"
#include "liondance/base/json.h"
#include "liondance/farm/frame_spec.h"
#include "liondance/offscreen/model.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"

namespace liondance::fuzz {

namespace {

// The name errors give the input: a fuzz input has no file.
const std::string kName = "fuzz-input";

/// A reader's output that fails to read back is a bug, not bad input.
[[noreturn]] void roundTripFailed(const char* what, const InputError& e) {
  std::fprintf(stderr, "%s: accepted, but its own output is rejected: %s\n", what, e.what());
  std::abort();
}

template <typename Read>
bool cleanly(std::string& error, Read read) {
  try {
    read();
    return true;
  } catch (const InputError& e) {
    error = e.what();
    return false;
  }
}

const Scene& defaultScene() {
  static const Scene scene = loadScene(std::string(LIONDANCE_SCENES_DIR) + "/default.json");
  return scene;
}

}  // namespace

bool readScene(const std::string& bytes, std::string& error) {
  return cleanly(error, [&] {
    const Scene scene = parseScene(parseJsonText(bytes, kName), kName);
    parseAnimationSettings(scene);
    parseRenderSettings(scene);
    try {
      const Scene again = parseScene(sceneToJson(scene), kName);
      parseAnimationSettings(again);
      parseRenderSettings(again);
    } catch (const InputError& e) {
      roundTripFailed("scene", e);
    }
  });
}

bool readPlan(const std::string& bytes, std::string& error) {
  const Scene& scene = defaultScene();
  return cleanly(error, [&] {
    const Plan plan = planFromJson(parseJsonText(bytes, kName), kName, scene);
    try {
      planFromJson(parseJsonText(formatJson(planToJson(plan, false)), kName), kName, scene);
    } catch (const InputError& e) {
      roundTripFailed("plan", e);
    }
  });
}

bool readMotion(const std::string& bytes, std::string& error) {
  return cleanly(error, [&] {
    const Motion motion = motionFromJson(parseJsonText(bytes, kName), kName);
    try {
      motionFromJson(parseJsonText(motionToText(motion), kName), kName);
    } catch (const InputError& e) {
      roundTripFailed("motion", e);
    }
  });
}

bool readModel(const std::string& bytes, std::string& error) {
  return cleanly(error, [&] { loadModelFromBytes(bytes, kName); });
}

bool readFrameSpec(const std::string& bytes, std::string& error) {
  std::istringstream in(bytes);
  std::string count_line, spec, shard_text, line;
  std::getline(in, count_line);
  std::getline(in, spec);
  std::getline(in, shard_text);
  std::map<std::string, std::string> env;
  while (std::getline(in, line)) {
    const std::size_t eq = line.find('=');
    if (eq != std::string::npos) env[line.substr(0, eq)] = line.substr(eq + 1);
  }
  const long parsed = std::strtol(count_line.c_str(), nullptr, 10);
  const int frame_count = parsed >= 1 && parsed <= 100000 ? static_cast<int>(parsed) : 240;
  const auto getenv = [&env](const char* name) -> const char* {
    const auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  };
  return cleanly(error, [&] {
    const std::vector<int> frames = parseFrameSpec(spec, frame_count);
    for (std::size_t i = 0; i < frames.size(); ++i)
      if (frames[i] < 0 || frames[i] >= frame_count || (i > 0 && frames[i] <= frames[i - 1])) {
        std::fprintf(stderr, "--frames \"%s\" of %d frames: frame %d is out of order or range\n",
                     spec.c_str(), frame_count, frames[i]);
        std::abort();
      }
    const Shard shard = parseShard(shard_text, getenv);
    std::size_t total = 0;
    for (int i = 0; i < std::min(shard.count, 64); ++i) {
      Shard other = shard;
      other.index = i;
      total += shardFrames(frames, other).size();
    }
    if (shard.count <= 64 && total != frames.size()) {
      std::fprintf(stderr, "%d shards hold %zu of %zu frames\n", shard.count, total, frames.size());
      std::abort();
    }
  });
}

}  // namespace liondance::fuzz
