#include "liondance/base/input_error.h"

#include <utility>

namespace liondance {
namespace {

std::string formatMessage(const std::string& file, const std::string& pointer, const std::string& reason) {
  std::string out = file.empty() ? std::string("<input>") : file;
  out += ": ";
  if (!pointer.empty()) out += pointer + ": ";
  out += reason;
  return out;
}

}  // namespace

InputError::InputError(std::string file, std::string pointer, std::string reason)
    : std::runtime_error(formatMessage(file, pointer, reason)),
      file_(std::move(file)),
      pointer_(std::move(pointer)),
      reason_(std::move(reason)) {}

}  // namespace liondance
