// Output naming: directories, Blender-style patterns, formats.

#include "output_paths.h"

#include <gtest/gtest.h>

#include "liondance/base/input_error.h"

namespace liondance {
namespace {

TEST(OutputPathsValidity, RejectsWhatCannotNameASequence) {
  for (const char* bad : {"", "out/still.png", "out/lion_####.jpg", "out/##/lion_##.png"})
    EXPECT_THROW(OutputNaming{bad}, InputError) << bad;
  EXPECT_THROW(parseFormats("tiff", "--format"), InputError);
}

TEST(OutputPaths, NamesFrames) {
  struct Case {
    const char* output;
    int frame;
    ImageFormat format;
    const char* path;
  };
  const Case cases[] = {
      {"out", 7, ImageFormat::kPng, "out/frame_0007.png"},
      {"out/", 7, ImageFormat::kExr, "out/frame_0007.exr"},
      {"out/lion_####.png", 12, ImageFormat::kPng, "out/lion_0012.png"},
      {"out/lion_####.png", 12, ImageFormat::kExr, "out/lion_0012.exr"},
      {"out/lion_##", 123, ImageFormat::kPng, "out/lion_123.png"},
      {"lion_######_beauty.exr", 5, ImageFormat::kPng, "lion_000005_beauty.png"},
      {"a.b/x_#", 3, ImageFormat::kPng, "a.b/x_3.png"},
  };
  for (const Case& c : cases) EXPECT_EQ(OutputNaming(c.output).path(c.frame, c.format), c.path) << c.output;
  EXPECT_EQ(OutputNaming("out/lion_####.png").directory(), "out");
  EXPECT_EQ(OutputNaming("lion_####.png").directory(), "");
  EXPECT_EQ(parseFormats("both", "--format"),
            (std::vector<ImageFormat>{ImageFormat::kPng, ImageFormat::kExr}));
}

}  // namespace
}  // namespace liondance
