#include "liondance/base/input_error.h"

#include <utility>

namespace liondance {
namespace {

/// "file: /pointer: reason"; a setting or option has no file: "render.size: reason".
std::string formatMessage(const std::string& file, const std::string& pointer, const std::string& reason) {
  std::string out;
  if (!file.empty()) out += file + ": ";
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

InputError InputError::setting(std::string name, std::string reason) {
  return InputError("", std::move(name), std::move(reason));
}

InputError InputError::option(std::string name, std::string reason) {
  return InputError("", std::move(name), std::move(reason));
}

}  // namespace liondance
