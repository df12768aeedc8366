#include "liondance/farm/frame_spec.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "liondance/base/input_error.h"

namespace liondance {
namespace {

std::string errorOf(const std::string& spec, int frames = 240) {
  try {
    parseFrameSpec(spec, frames);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::vector<int> range(int a, int b, int step = 1) {
  std::vector<int> out;
  for (int f = a; f <= b; f += step) out.push_back(f);
  return out;
}

TEST(FrameSpecValidity, BadSpecsNameTheSpecAndTheReason) {
  EXPECT_EQ(errorOf("5-1x0"), "frames: \"5-1x0\": the step must be at least 1");
  EXPECT_EQ(errorOf("5-1"), "frames: \"5-1\": the range runs backwards (5 > 1)");
  EXPECT_NE(errorOf("a-b").find("frames: \"a-b\": must be frame numbers"), std::string::npos);
  EXPECT_EQ(errorOf("0-240"), "frames: \"0-240\": frame 240 is past the last frame (239)");
  EXPECT_EQ(errorOf("0-10,300"), "frames: \"0-10,300\" (at \"300\"): frame 300 is past the last frame (239)");
  EXPECT_NE(errorOf("0-10:2").find("OpenCue's interleave A-B:N is not supported"), std::string::npos);
  EXPECT_NE(errorOf("").find("is empty"), std::string::npos);
  EXPECT_NE(errorOf("1,,2").find("empty item"), std::string::npos);
  EXPECT_NE(errorOf("3:1").find("before the first"), std::string::npos);
  EXPECT_NE(errorOf("-3").find("must be frame numbers"), std::string::npos);
  EXPECT_NE(errorOf("1-5y2").find("unexpected \"y2\""), std::string::npos);
  EXPECT_NE(errorOf("1-5x").find("a step (A-BxSTEP) must be a number"), std::string::npos);
  EXPECT_NE(errorOf("1234567890").find("must be frame numbers"), std::string::npos);
}

TEST(FrameSpec, TheGrammarOfRenderFarms) {
  EXPECT_EQ(parseFrameSpec("0-239", 240), range(0, 239));
  EXPECT_EQ(parseFrameSpec("0-239x2", 240), range(0, 239, 2));
  EXPECT_EQ(parseFrameSpec("0,5,9", 240), (std::vector<int>{0, 5, 9}));
  std::vector<int> both = range(0, 10);
  for (int f : range(20, 30, 5)) both.push_back(f);
  EXPECT_EQ(parseFrameSpec("0-10,20-30x5", 240), both);
  EXPECT_EQ(parseFrameSpec("7", 240), (std::vector<int>{7}));
}

TEST(FrameSpec, OverlapsAreSortedAndCountedOnce) {
  EXPECT_EQ(parseFrameSpec("9,0-10,5-15", 240), range(0, 15));
}

TEST(FrameSpec, TheColonFormClampsToTheLastFrame) {
  EXPECT_EQ(parseFrameSpec("230:999", 240), range(230, 239));
  EXPECT_EQ(parseFrameSpec("3:3", 240), (std::vector<int>{3}));
}

TEST(ShardValidity, BadShardsSayWhy) {
  auto none = [](const char*) -> const char* { return nullptr; };
  auto error = [&](const std::string& text) {
    try {
      parseShard(text, none);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("4/4").find("shard 4 does not exist among 4"), std::string::npos);
  EXPECT_NE(error("0/0").find("count must be 1..100000"), std::string::npos);
  EXPECT_NE(error("1").find("must be I/N"), std::string::npos);
  EXPECT_NE(error("a/2").find("I must be a whole number"), std::string::npos);
  EXPECT_NE(error("auto").find("neither a Slurm job array"), std::string::npos);
}

TEST(Shard, EveryFrameExactlyOnceOverNShards) {
  const std::vector<int> selected = parseFrameSpec("0-100,150-299x3", 300);
  for (int n : {1, 2, 3, 7, 16, 64, 500}) {
    std::multiset<int> seen;
    std::size_t largest = 0, smallest = selected.size();
    for (int i = 0; i < n; ++i) {
      const std::vector<int> mine = shardFrames(selected, Shard{i, n, ""});
      seen.insert(mine.begin(), mine.end());
      largest = std::max(largest, mine.size());
      smallest = std::min(smallest, mine.size());
    }
    EXPECT_EQ(seen, std::multiset<int>(selected.begin(), selected.end())) << n << " shards";
    EXPECT_LE(largest - smallest, 1u) << "shards differ by at most one frame";
  }
}

TEST(Shard, AutoReadsSlurmArrays) {
  std::map<std::string, std::string> env{{"SLURM_ARRAY_TASK_ID", "12"},
                                         {"SLURM_ARRAY_TASK_MIN", "10"},
                                         {"SLURM_ARRAY_TASK_MAX", "13"},
                                         {"SLURM_ARRAY_TASK_COUNT", "4"},
                                         {"SLURM_ARRAY_TASK_STEP", "1"}};
  auto get = [&](const char* name) -> const char* {
    auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  };
  Shard s = parseShard("auto", get);
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 4);
  EXPECT_NE(s.source.find("Slurm"), std::string::npos);
  env["SLURM_ARRAY_TASK_STEP"] = "2";
  EXPECT_THROW(parseShard("auto", get), InputError);
  env["SLURM_ARRAY_TASK_STEP"] = "1";
  env["SLURM_ARRAY_TASK_MAX"] = "20";  // ids 10..20 for 4 tasks: gaps
  try {
    parseShard("auto", get);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has gaps"), std::string::npos) << e.what();
  }
}

TEST(Shard, AutoReadsKubernetesIndexedJobs) {
  std::map<std::string, std::string> env{{"JOB_COMPLETION_INDEX", "3"}};
  auto get = [&](const char* name) -> const char* {
    auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  };
  try {
    parseShard("auto", get);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("LIONDANCE_SHARD_COUNT is not"), std::string::npos) << e.what();
  }
  env["LIONDANCE_SHARD_COUNT"] = "5";
  const Shard s = parseShard("auto", get);
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 5);
  EXPECT_NE(s.source.find("Kubernetes"), std::string::npos);
}

}  // namespace
}  // namespace liondance
