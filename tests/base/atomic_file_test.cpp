#include "liondance/base/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace liondance {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const char* name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(AtomicFile, WritesTheWholeContentsAndLeavesNoTemporary) {
  const fs::path dir = freshDir("atomic_file_whole");
  writeFileAtomically((dir / "a.txt").string(), "hello\n");
  std::ifstream in(dir / "a.txt");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "hello\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(AtomicFile, TheTemporaryKeepsTheExtensionBesideTheTarget) {
  const std::string t = temporaryPathFor("out/a.png");
  EXPECT_EQ(t.rfind("out/.a.png.tmp-", 0), 0u) << t;
  EXPECT_EQ(t.substr(t.size() - 4), ".png");
}

TEST(AtomicFile, AnUnwritableTargetNamesItAndLeavesNothing) {
  const fs::path dir = freshDir("atomic_file_missing");
  const std::string target = (dir / "no" / "such" / "a.txt").string();
  try {
    writeFileAtomically(target, "x");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(target), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0);
}

}  // namespace
}  // namespace liondance
