#include "liondance/base/stop_signal.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "liondance/base/atomic_file.h"

namespace liondance {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const char* name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void touch(const fs::path& path) { std::ofstream(path) << "partial"; }

/// Runs `body` in a child process; its exit status (-1 when it did not exit).
template <typename F>
int inChild(F&& body) {
  const pid_t child = ::fork();
  if (child == 0) {
    body();
    ::_exit(99);  // the body should have exited
  }
  int status = 0;
  if (child < 0 || ::waitpid(child, &status, 0) != child || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

TEST(StopSignal, TheFirstIsRecordedTheSecondExitsAndRemovesTheTemporariesInProgress) {
  const fs::path dir = freshDir("stop_signal_second");
  const fs::path registered = dir / ".a.png.tmp-x-1-0.png", other = dir / "b.png";
  const int code = inChild([&] {
    installStopHandlers();
    if (stopSignal() != 0) ::_exit(1);
    touch(registered);
    touch(other);
    const TemporaryRegistration registration(registered.string());
    ::raise(SIGTERM);
    if (stopSignal() != SIGTERM) ::_exit(2);  // recorded; the process goes on
    if (!fs::exists(registered)) ::_exit(3);  // nothing removed yet
    ::raise(SIGINT);                          // the second: out at once
  });
  EXPECT_EQ(code, 128 + SIGINT);
  EXPECT_FALSE(fs::exists(registered)) << "the temporary in progress was left";
  EXPECT_TRUE(fs::exists(other)) << "a file that was not registered was removed";
}

TEST(StopSignal, ExitHandlersExitAtTheFirstSignal) {
  const fs::path dir = freshDir("stop_signal_exit");
  const fs::path registered = dir / ".p.json.tmp-x-1-0.json", finished = dir / ".q.json.tmp-x-1-1.json";
  const int code = inChild([&] {
    installExitHandlers();
    touch(finished);
    { const TemporaryRegistration done(finished.string()); }  // unregistered again: not ours to remove
    touch(registered);
    const TemporaryRegistration registration(registered.string());
    ::raise(SIGTERM);
  });
  EXPECT_EQ(code, 128 + SIGTERM);
  EXPECT_FALSE(fs::exists(registered));
  EXPECT_TRUE(fs::exists(finished));
}

TEST(StopSignal, NamesTheSignals) {
  EXPECT_STREQ(stopSignalName(SIGTERM), "SIGTERM");
  EXPECT_STREQ(stopSignalName(SIGINT), "SIGINT");
}

}  // namespace
}  // namespace liondance
