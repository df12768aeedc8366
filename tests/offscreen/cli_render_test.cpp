// `liondance render` as a user runs it: exit codes, messages, files.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>

#include "test_support.h"

namespace liondance {
namespace {

struct CliRun {
  int code = -1;
  std::string output;  ///< stdout and stderr together
};

CliRun liondance(const std::string& arguments) {
  const std::string command = std::string(LIONDANCE_CLI) + " " + arguments + " 2>&1";
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

TEST(CliRenderValidity, BadInputIsExitTwo) {
  const auto dir = test::scratchDir();
  const std::string scene = test::writeTinySceneFile(dir);
  const std::string out = " -o " + (dir / "out").string();
  struct Case {
    const char* arguments;
    const char* message;
  };
  const Case cases[] = {
      {" --size 10x10", "--size"},
      {" --size big", "WIDTHxHEIGHT"},
      {" --samples 3", "--samples"},
      {" --format gif", "--format"},
      {" --backend vulkan", "--backend"},
      {" --png-compression 12", "--png-compression"},
      {" --exr-compression lzw", "--exr-compression"},
      {" --frames 3:1", "--frames"},
      {" --backend osmesa --device 0", "--device"},
  };
  for (const Case& c : cases) {
    const CliRun run = liondance("render " + scene + " --still" + out + c.arguments);
    EXPECT_EQ(run.code, 2) << c.arguments << "\n" << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << run.output;
  }
  const std::string bad_field = test::writeTinySceneFile(dir, R"({"camera": {"fov": 30}})");
  const CliRun run = liondance("render " + bad_field + " --still" + out);
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_NE(run.output.find("/render/camera/fov"), std::string::npos) << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "frame_0000.png"));
}

TEST(CliRenderValidity, MissingEglDeviceIsExitThree) {
  const auto dir = test::scratchDir();
  const CliRun run = liondance("render " + test::writeTinySceneFile(dir) +
                               " --still --backend egl --device 99 -o " + dir.string());
  EXPECT_EQ(run.code, 3) << run.output;
  EXPECT_NE(run.output.find("EGL device 99 does not exist"), std::string::npos) << run.output;
}

/// A command's stdout and stderr; `ok` false when it did not exit 0.
std::string commandOutput(const std::string& command, bool* ok) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string out;
  if (!pipe) {
    *ok = false;
    return out;
  }
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  *ok = pclose(pipe) == 0;
  return out;
}

TEST(CliRender, BinaryLinksNeitherGlNorABackEnd) {
  // libGL or libOpenGL ahead of libOSMesa turns every GL call into a no-op;
  // the back ends' libraries are opened at run time instead.
  bool ok = false;
  const std::string out = commandOutput("readelf -d " + std::string(LIONDANCE_CLI), &ok);
  if (!ok) GTEST_SKIP() << "readelf is not available";
  ASSERT_NE(out.find("NEEDED"), std::string::npos) << out;
  for (const char* library : {"[libGL.so", "[libOpenGL.so", "[libOSMesa.so", "[libEGL.so", "[libGLX.so"})
    EXPECT_EQ(out.find(library), std::string::npos) << library << " is linked:\n" << out;
}

TEST(CliRender, BinaryIsLean) {
  // Every library the program loads, directly or not (ldd): PNG and EXR come
  // from libpng and OpenEXR, not OpenImageIO, which brought ~260 (OpenCV,
  // ffmpeg, libGL among them) into every run, even a 0.3 ms plan.
  bool ok = false;
  const std::string out = commandOutput("ldd " + std::string(LIONDANCE_CLI), &ok);
  if (!ok) GTEST_SKIP() << "ldd is not available";
  for (const char* library :
       {"libOpenImageIO", "libopencv", "libavcodec", "libGL.so", "libOpenGL.so", "libGLX"})
    EXPECT_EQ(out.find(library), std::string::npos) << library << " is loaded:\n" << out;
  const auto lines = std::count(out.begin(), out.end(), '\n');
  EXPECT_LE(lines, 20) << out;  // 12 on Debian 12: libpng, OpenEXR + Imath, zlib, the C/C++ runtime
}

TEST(CliRender, StillOnEachBackendSaysWhichAndRerunsIdentically) {
  const auto dir = test::scratchDir();
  const std::string scene = test::writeTinySceneFile(dir, R"({"width": 160, "height": 90})");
  for (const char* backend : {"osmesa", "egl"}) {
    const std::filesystem::path a = dir / (std::string(backend) + "_a"),
                                b = dir / (std::string(backend) + "_b");
    const std::string common = "render " + scene + " --still --format both --backend " + backend;
    const CliRun first = liondance(common + " -o " + a.string());
    ASSERT_EQ(first.code, 0) << first.output;
    EXPECT_NE(
        first.output.find(backend == std::string("osmesa") ? "backend: osmesa (llvmpipe" : "backend: egl-"),
        std::string::npos)
        << first.output;
    ASSERT_EQ(liondance(common + " -o " + b.string()).code, 0);
    for (const char* file : {"frame_0000.png", "frame_0000.exr"})
      EXPECT_EQ(test::readBytes(a / file), test::readBytes(b / file)) << backend << " " << file;
  }
  EXPECT_TRUE(test::leftoverTemporaries(dir).empty());
}

TEST(CliRender, PlansAndAnimatesWhenNoMotionIsGiven) {
  const auto dir = test::scratchDir();
  const std::string scene = std::string(LIONDANCE_SCENES_DIR) + "/default.json";
  const CliRun run =
      liondance("render " + scene + " --size 160x90 --frames 0:1 -o " + (dir / "lion_####.png").string());
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "lion_0000.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "lion_0001.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "lion_0002.png"));
  EXPECT_NE(run.output.find("rendered 2 frame(s) 160x90"), std::string::npos) << run.output;
}

TEST(CliRender, UnwritableOutputIsExitThreeAndLeavesNoPartialFile) {
  const auto dir = test::scratchDir();
  std::filesystem::create_directories(dir / "out" / "frame_0000.png" / "blocker");
  const CliRun run = liondance("render " + test::writeTinySceneFile(dir) + " --still --size 160x90 -o " +
                               (dir / "out").string());
  EXPECT_EQ(run.code, 3) << run.output;
  EXPECT_TRUE(test::leftoverTemporaries(dir).empty());
}

}  // namespace
}  // namespace liondance
