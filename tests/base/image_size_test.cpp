#include "liondance/base/image_size.h"

#include <gtest/gtest.h>

#include "liondance/base/input_error.h"

namespace liondance {
namespace {

std::string errorOf(const std::string& text, const std::string& file = "") {
  try {
    parseImageSize(text, file, file.empty() ? "--size" : "/render/size", "320x180");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ImageSizeValidity, NotWidthByHeight) {
  EXPECT_EQ(errorOf("big"), "--size: must be WIDTHxHEIGHT in pixels (e.g. 320x180), not \"big\"");
  EXPECT_EQ(errorOf("640x", "batch.jsonl:3"),
            "batch.jsonl:3: /render/size: must be WIDTHxHEIGHT in pixels (e.g. 320x180), not \"640x\"");
  EXPECT_NE(errorOf("123456x10"), "");
  EXPECT_NE(errorOf("-5x10"), "");
  EXPECT_NE(errorOf(" 5x10"), "");
}

TEST(ImageSize, ReadsBothSides) {
  const ImageSize s = parseImageSize("1280x720", "", "--size");
  EXPECT_EQ(s.width, 1280);
  EXPECT_EQ(s.height, 720);
  // The range is the render table's to check, not the reader's.
  EXPECT_EQ(parseImageSize("0x99999", "", "--size").height, 99999);
}

}  // namespace
}  // namespace liondance
