#include "liondance/farm/batch.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "liondance/base/input_error.h"
#include "liondance/base/json.h"

namespace liondance {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("liondance_farm_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string writeVariants(const fs::path& dir, const std::string& text) {
  const fs::path file = dir / "variants.jsonl";
  std::ofstream(file) << text;
  return file.string();
}

TEST(Batch, ReadsVariantsRelativeToTheirFile) {
  const fs::path dir = scratch("read");
  const std::string file =
      writeVariants(dir,
                    "{\"id\": \"a\", \"scene\": \"s.json\", \"set\": [\"/x=1\"]}\n\n"
                    "{\"id\": \"b\", \"render\": {\"size\": \"320x180\", \"frames\": \"0-10x5\"}}\n");
  const std::vector<Variant> v = readVariants(file);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].path, (dir / "s.json").string());
  EXPECT_EQ(v[0].sets, std::vector<std::string>{"/x=1"});
  EXPECT_FALSE(v[0].render);
  EXPECT_EQ(v[1].where, file + ":3");
  ASSERT_TRUE(v[1].render);
  EXPECT_EQ(v[1].render->frames, "0-10x5");
}

TEST(Batch, RefusesBadIdsAndUnknownKeys) {
  const fs::path dir = scratch("bad");
  EXPECT_THROW(readVariants(writeVariants(dir, "{\"id\": \"..\"}\n")), InputError);
  EXPECT_THROW(readVariants(writeVariants(dir, "{\"id\": \"a\"}\n{\"id\": \"a\"}\n")), InputError);
  EXPECT_THROW(readVariants(writeVariants(dir, "{\"id\": \"a\", \"colour\": 1}\n")), InputError);
}

TEST(Batch, SelectsByIdThenShard) {
  const fs::path dir = scratch("select");
  const std::string file = writeVariants(dir, "{\"id\": \"a\"}\n{\"id\": \"b\"}\n{\"id\": \"c\"}\n");
  const std::vector<Variant> v = readVariants(file);
  EXPECT_EQ(selectVariants(v, {"c", "a"}, "", file).size(), 2u);
  const auto share = selectVariants(v, {}, "1/2", file);
  ASSERT_EQ(share.size(), 1u);
  EXPECT_EQ(share[0]->id, "b");
  try {
    selectVariants(v, {"z"}, "", file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.pointer(), "only");  // a setting; the command line names its flag
  }
}

TEST(Batch, RecordsEachResultAndTallies) {
  const fs::path dir = scratch("run");
  const std::string file =
      writeVariants(dir, "{\"id\": \"good\"}\n{\"id\": \"bad\"}\n{\"id\": \"broken\"}\n{\"id\": \"none\"}\n");
  const std::vector<Variant> v = readVariants(file);
  std::vector<const Variant*> all;
  for (const Variant& x : v) all.push_back(&x);
  std::FILE* log = std::tmpfile();
  const BatchSummary s = runBatch(
      v, all, (dir / "out").string(),
      [](const Variant& x, const std::string&, VariantResult& r) {
        if (x.id == "bad") throw InputError("f.json", "/poles", "is empty");
        if (x.id == "broken") throw std::runtime_error("disk full");
        r.status = x.id == "none" ? "no_path" : "found";
        r.planned = true;
        r.moves = 3;
        r.expanded = 7;
      },
      log);
  std::fclose(log);
  EXPECT_FALSE(s.ok);  // a failed variant
  EXPECT_EQ(s.done, 4u);
  EXPECT_EQ(s.counts.at("found"), 1);
  EXPECT_EQ(s.counts.at("bad_input"), 1);
  EXPECT_EQ(s.counts.at("failed"), 1);
  const nlohmann::json good = readJsonFile((dir / "out" / "good" / "result.json").string());
  EXPECT_EQ(good["status"], "found");
  EXPECT_EQ(good["moves"], 3);
  const nlohmann::json bad = readJsonFile((dir / "out" / "bad" / "result.json").string());
  EXPECT_EQ(bad["message"], "f.json: /poles: is empty");
  EXPECT_EQ(good["format"], "liondance-result/1.1");
  // Only what was measured: no zeros for what a variant never reached.
  EXPECT_FALSE(good.contains("frames"));
  EXPECT_FALSE(good.contains("fps"));
  for (const char* key :
       {"moves", "walks", "jumps", "turns", "expanded", "plan_ms", "frames", "render_s", "fps"})
    EXPECT_FALSE(bad.contains(key)) << key;
  const nlohmann::json none = readJsonFile((dir / "out" / "none" / "result.json").string());
  EXPECT_EQ(none["status"], "no_path");
  EXPECT_EQ(none["expanded"], 7);
  EXPECT_TRUE(none.contains("plan_ms"));
  for (const char* key : {"moves", "walks", "jumps", "turns", "frames", "render_s", "fps"})
    EXPECT_FALSE(none.contains(key)) << key;
}

}  // namespace
}  // namespace liondance
