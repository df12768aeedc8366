// libFuzzer target: liondance::fuzz::readFrameSpec (readers.h) on every input.
#include <cstddef>
#include <cstdint>
#include <string>

#include "readers.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string error;
  liondance::fuzz::readFrameSpec(std::string(reinterpret_cast<const char*>(data), size), error);
  return 0;
}
