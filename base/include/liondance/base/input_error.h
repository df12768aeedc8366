#pragma once
// Errors in user input (scene, plan and motion files, command-line values).
// Every message names the file, the field as a JSON pointer, and what is wrong;
// the command-line program turns an InputError into exit code 2.

#include <stdexcept>
#include <string>

namespace liondance {

class InputError : public std::runtime_error {
 public:
  /// `file`: the path as the user gave it; `pointer`: RFC 6901 JSON pointer of
  /// the offending field ("" for the whole document); `reason`: what is wrong.
  InputError(std::string file, std::string pointer, std::string reason);

  const std::string& file() const { return file_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::string pointer_;
  std::string reason_;
};

}  // namespace liondance
