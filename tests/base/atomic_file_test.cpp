#include "liondance/base/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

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

TEST(AtomicFile, TheTemporaryKeepsTheExtensionAndNamesItsOwner) {
  const std::string t = temporaryPathFor("out/a.png");
  EXPECT_EQ(t.rfind("out/.a.png.tmp-" + hostName() + "-" + std::to_string(::getpid()) + "-", 0), 0u) << t;
  EXPECT_EQ(t.substr(t.size() - 4), ".png");
  TemporaryOwner owner;
  ASSERT_TRUE(parseTemporaryName(t.substr(4), owner)) << t;
  EXPECT_EQ(owner.host, hostName());
  EXPECT_EQ(owner.pid, ::getpid());
  EXPECT_EQ(owner.target, "a.png");
  EXPECT_TRUE(parseTemporaryName(".frame_0001.exr.tmp-node-7.cluster-123-0.exr", owner));
  EXPECT_EQ(owner.host, "node-7.cluster");
  EXPECT_EQ(owner.pid, 123);
  for (const char* other : {"frame_0001.png", ".hidden", ".a.png.tmp-host-x-1.png", ".a.tmp-1.png"})
    EXPECT_FALSE(parseTemporaryName(other, owner)) << other;
}

TEST(AtomicFile, OnlyTheTemporariesOfRunsThatAreGoneAreRemoved) {
  const fs::path dir = freshDir("atomic_file_stale");
  // A process that has exited: a child that is reaped before its pid is used.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);
  const std::string dead = ".f.png.tmp-" + hostName() + "-" + std::to_string(child) + "-0.png";
  const std::string live = ".g.png.tmp-" + hostName() + "-" + std::to_string(::getppid()) + "-0.png";
  const std::string mine = ".h.png.tmp-" + hostName() + "-" + std::to_string(::getpid()) + "-0.png";
  const std::string elsewhere = ".i.png.tmp-some-other-host-" + std::to_string(child) + "-0.png";
  for (const std::string& name : {dead, live, mine, elsewhere, std::string("frame_0000.png")})
    std::ofstream(dir / name) << "x";
  const std::vector<std::string> removed = removeStaleTemporaries(dir.string());
  ASSERT_EQ(removed.size(), 1u);
  EXPECT_EQ(fs::path(removed[0]).filename().string(), dead);
  for (const std::string& name : {live, mine, elsewhere, std::string("frame_0000.png")})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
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
